// SPDX-License-Identifier: GPL-2.0-or-later
#include "D435HoleSensor.h"

namespace p2pvs
{

CameraIntrinsics intrinsicsOf(const CameraModel &camera)
{
  const vpCameraParameters &k = camera.intrinsics;
  return {
      k.get_px(), k.get_py(), k.get_u0(), k.get_v0(), static_cast<int>(camera.width), static_cast<int>(camera.height)};
}

HoleDetectorParams detectorParamsFor(const Scene &scene, const D435Config &d435)
{
  HoleDetectorParams p;
  if (!scene.holes.empty())
    p.expectedDiameter = scene.holes.front().diameter;
  p.noise.subpixel = d435.settings.subpixel;
  p.noise.baseline = d435.settings.baseline;
  p.noise.fx = d435.camera.intrinsics.get_px();
  return p;
}

D435HoleSensor::D435HoleSensor(const Scene &scene, const D435Config &d435, double fps,
                               const HoleDetectorParams &detector)
    : m_camera(d435.camera), m_d435(scene, d435.camera, d435.settings), m_detector(detector), m_period(1.0 / fps)
{
  m_intrinsics = intrinsicsOf(m_camera);
  m_last.found = false;
  m_last.stamp = -1;
  m_last.reason = "no frame yet";
}

HoleMeasurement D435HoleSensor::measure(const vpHomogeneousMatrix &wMc, double t)
{
  if (t + 1e-9 < m_nextFrame)
    return m_last;
  m_nextFrame += m_period;
  ++m_frames;
  if (m_moving)
    m_d435.renderer().setExtras(m_moving(t));
  m_d435.capture(wMc, m_capture, false);
  // With a second hole in view, the one the servo is after is the one nearest the last measurement.
  HoleDetectorParams params = m_detector.params();
  params.expectedPosition.reset();
  if (m_last.found)
    params.expectedPosition = vpColVector((wMc.inverse() * m_last.wMc * m_last.cMh).getTranslationVector());
  m_detector.setParams(params);
  m_detection = m_detector.detect(m_capture.depth.mm, m_intrinsics);
  m_last.found = m_detection.found;
  m_last.cMh = m_detection.cMh;
  m_last.reason = m_detection.reason;
  m_last.stamp = t;
  m_last.wMc = wMc;
  return m_last;
}

} // namespace p2pvs
