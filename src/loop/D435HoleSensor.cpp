// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/D435HoleSensor.h>

#include <algorithm>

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
  if (const std::optional<Hole> h = servoHole(scene)) {
    p.expectedDiameter = h->diameter;
    // The declared chamfer tells the detector which of the mouth's two edges it fitted (0: none declared).
    p.chamferWidth = h->chamfer.width;
  }
  return declaredBy(d435, p);
}

HoleDetectorParams declaredBy(const D435Config &d435, HoleDetectorParams p)
{
  p.noise.subpixel = d435.settings.subpixel;
  p.noise.baseline = d435.settings.baseline;
  p.noise.fx = d435.camera.intrinsics.get_px();
  // The matcher's fattening of near surfaces over far ones, which the detector undoes at the rim.
  if (d435.settings.edgeSmearing) {
    p.fattening.radiusPixels = d435.settings.smearRadius;
    p.fattening.jump = d435.settings.smearJump;
  }
  p.flyingPixels = d435.settings.flyingFraction > 0;
  p.flyingFraction = d435.settings.flyingFraction;
  p.flyingJump = d435.settings.flyingJump;
  if (d435.settings.angleNoise != AngleNoise::None)
    p.grazingLimit = d435.settings.grazingLimit;
  p.noise.disparityStep = d435.settings.disparityStep; // 0 unless the camera's disparity is stepped
  return p;
}

D435HoleSensor::D435HoleSensor(const Scene &scene, const D435Config &d435, double fps,
                               const HoleDetectorParams &detector, int boreCheckEvery)
    : m_camera(d435.camera), m_d435(scene, d435.camera, d435.settings), m_detector(detector), m_period(1.0 / fps),
      m_boreCheckEvery(std::max(1, boreCheckEvery))
{
  m_intrinsics = intrinsicsOf(m_camera);
  m_last.found = false;
  m_last.stamp = -1;
  m_last.reason = "no frame yet";
}

CaptureRequest D435HoleSensor::windowRequest(const PixelWindow &w, NoiseFrame frame)
{
  CaptureRequest request;
  request.window = ImageWindow{static_cast<unsigned int>(w.u0), static_cast<unsigned int>(w.v0),
                               static_cast<unsigned int>(w.width), static_cast<unsigned int>(w.height)};
  request.frame = frame;
  return request;
}

HoleMeasurement D435HoleSensor::measure(const vpHomogeneousMatrix &wMc, double t)
{
  if (t + 1e-9 < m_nextFrame)
    return m_last;
  m_nextFrame += m_period;
  ++m_frames;
  if (m_moving)
    m_d435.renderer().setExtras(m_moving(t));
  // With a second hole in view, the one the servo is after is the one nearest the last measurement.
  HoleDetectorParams params = m_detector.params();
  params.expectedPosition.reset();
  if (m_last.found)
    params.expectedPosition = vpColVector((wMc.inverse() * m_last.wMc * m_last.cMh).getTranslationVector());
  if (m_priors)
    params.priors = holePriorsAt(*m_priors, m_believedWMc ? m_believedWMc() : wMc);
  m_lastPriors = params.priors;
  const bool boreWanted = params.fitBoreAxis;
  const bool fitBore = boreWanted && !(m_boreNormal && m_framesSinceBoreCheck + 1 < m_boreCheckEvery);
  params.fitBoreAxis = fitBore;
  m_detector.setParams(params);
  // Only the detector's search window is rendered and modelled; where the window holds no hole the detector asks
  // for the whole image, which is this frame again (the same pose, extras and noise).
  const std::optional<PixelWindow> window =
      m_coverage == D435Coverage::SearchWindow ? m_detector.searchWindow(m_intrinsics) : std::nullopt;
  bool wholeFrame = !window;
  auto wholeFrameAgain = [&]() -> const std::vector<std::uint16_t> & {
    wholeFrame = true;
    m_d435.capture(wMc, CaptureRequest{std::nullopt, NoiseFrame::Same, false}, m_capture);
    return m_capture.depth.mm;
  };
  if (window) {
    m_d435.capture(wMc, windowRequest(*window), m_capture);
    m_detection = m_detector.detect(m_capture.depth.mm, wholeFrameAgain, m_intrinsics);
  } else {
    m_d435.capture(wMc, m_capture, false);
    m_detection = m_detector.detect(m_capture.depth.mm, m_intrinsics);
  }
  if (m_refineWholeFrame && wholeFrame && m_detection.found && m_coverage == D435Coverage::SearchWindow) {
    // The same frame again, in the window round what the whole frame found.
    params.expectedPosition = vpColVector(m_detection.cMh.getTranslationVector());
    m_detector.setParams(params);
    if (const std::optional<PixelWindow> around = m_detector.searchWindow(m_intrinsics)) {
      const HoleDetection whole = m_detection;
      m_d435.capture(wMc, windowRequest(*around, NoiseFrame::Same), m_capture);
      m_detection = m_detector.detect(m_capture.depth.mm, wholeFrameAgain, m_intrinsics);
      if (!m_detection.found)
        m_detection = whole;
    }
  }
  params.fitBoreAxis = boreWanted;
  m_detector.setParams(params);
  if (m_detection.found && boreWanted) {
    if (fitBore) {
      ++m_boreChecks;
      // Only a cylinder that was found tells whether the hole is normal to the wall; a fit that found none (too
      // few of the bore's points in view, noise) leaves the last verdict as it was.
      if (m_detection.boreFitted)
        m_boreNormal = !m_detection.axisFromBore;
      m_framesSinceBoreCheck = 0;
    } else {
      ++m_framesSinceBoreCheck;
    }
  }
  m_last.found = m_detection.found;
  m_last.cMh = m_detection.cMh;
  m_last.covariance = m_detection.covariance;
  m_last.reason = m_detection.reason;
  m_last.stamp = t;
  m_last.wMc = wMc;
  return m_last;
}

} // namespace p2pvs
