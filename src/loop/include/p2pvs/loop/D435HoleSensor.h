// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <p2pvs/sim/HoleSensor.h>
#include <p2pvs/sim/SimulatedD435.h>
#include <p2pvs/vision/HoleDetector.h>

#include <p2pvs/loop/D435Coverage.h>
#include <p2pvs/loop/PartPriors.h>
#include <p2pvs/loop/RunSpec.h>

namespace p2pvs
{

/*!
  The full chain of the design card: at the camera's frame rate, an OSMesa render of the scene at the camera's true
  pose of that instant, the D435 model, and the PCL hole detector. Between frames the last measurement is returned
  with its stamp, for the loop to hold and correct by the robot's motion.

  With a prediction from the last frame, only the detector's search window is rendered and modelled (plus the
  margins the D435 model needs): the depth there is the whole frame's, and where the window holds no hole the
  whole frame is rendered and searched, so the measurements are those of whole frames.

  The bore's cylinder fit (HoleDetectorParams::fitBoreAxis) is most of a frame's detection, and the bore's tilt
  against the wall is a property of the hole that does not change during a run: while the last cylinder found lies
  along the wall's normal (the normal kept as the axis), each fit is followed by boreCheckEvery - 1 frames that
  skip it and take the wall's normal, as that fit would have. Until a cylinder is found, and while the last one
  found was tilted, the bore is fitted at every frame.
*/
class D435HoleSensor : public HoleSensor
{
public:
  /*!
    Renders `scene` through the D435 model of `d435` at `fps` frames per second, and searches each frame with
    `detector`. `boreCheckEvery` below 1 is taken as 1 (fit the bore at every frame).
  */
  D435HoleSensor(const Scene &scene, const D435Config &d435, double fps, const HoleDetectorParams &detector,
                 int boreCheckEvery = 1);

  /*!
    At the time t (s) of a frame, renders and searches it with the camera at `wMc`, looking first near the last hole
    found; between frames returns the last measurement, with its stamp.
  */
  HoleMeasurement measure(const vpHomogeneousMatrix &wMc, double t) override;
  //! "d435".
  std::string name() const override { return "d435"; }

  //! Primitives that move with time (an occluder, the robot's links), set before each frame is rendered.
  void setMovingPrimitives(std::function<std::vector<Primitive>(double t)> at) { m_moving = std::move(at); }

  /*!
    When set, a detection made on the whole frame (the first frame, with no prediction, or a frame whose window held
    no hole) is made again on the same frame (the same noise) in the search window round the mouth it found, and
    that one is returned when it finds the hole. The whole frame's wall plane is fitted over a patch of wall tens of
    centimetres wide: a small error of its normal (the depth noise lies along the rays, not across the plane), times
    that lever arm to the hole, puts the mouth a few tenths of a millimetre off along the wall's normal, several
    times the plane fit's own covariance says; the window's plane is centred on the hole. Off by default: the
    measurements are then those of the previous releases, bit for bit (measurement.filter none); the fused filter
    turns it on, since it weighs each detection by its covariance.
  */
  void setRefineWholeFrame(bool refine) { m_refineWholeFrame = refine; }

  /*!
    Tells the detector the part's holes as priors at every frame (HoleDetectorParams::priors), predicted from the
    part's believed pose and the camera's believed pose: `believedWMc()` when set, else the pose measure() is given.
    The detector then returns the target or fails (ambiguous, not in gate), never another hole.
  */
  void setPriors(PartPriorSource source, std::function<vpHomogeneousMatrix()> believedWMc = {})
  {
    m_priors = std::move(source);
    m_believedWMc = std::move(believedWMc);
  }

  //! D435Coverage::SearchWindow by default; WholeImage when the depth is wanted for more than the detector.
  void setCoverage(D435Coverage coverage) { m_coverage = coverage; }
  //! The last frame rendered (depth, and what the D435 model made of it): with D435Coverage::SearchWindow,
  //! possibly its search window alone (depth.window).
  const D435Capture &lastCapture() const { return m_capture; }
  //! What the detector found in the last frame.
  const HoleDetection &lastDetection() const { return m_detection; }
  //! The priors the detector was told at the last frame; empty without setPriors.
  const std::optional<HolePriors> &lastPriors() const { return m_lastPriors; }
  //! The rendered camera's model (intrinsics, image size).
  const CameraModel &camera() const { return m_camera; }
  //! Frames rendered and searched so far.
  int frames() const { return m_frames; }
  //! Frames whose detection fitted the bore's cylinder.
  int boreChecks() const { return m_boreChecks; }

private:
  static CaptureRequest windowRequest(const PixelWindow &w, NoiseFrame frame = NoiseFrame::Next);

  CameraModel m_camera;
  SimulatedD435 m_d435;
  HoleDetector m_detector;
  CameraIntrinsics m_intrinsics;
  double m_period;
  double m_nextFrame = 0;
  int m_frames = 0;
  int m_boreCheckEvery;
  int m_boreChecks = 0;
  int m_framesSinceBoreCheck = 0;
  bool m_boreNormal = false; //!< the last cylinder found on the bore lies along the wall's normal
  D435Capture m_capture;
  HoleDetection m_detection;
  HoleMeasurement m_last;
  std::function<std::vector<Primitive>(double)> m_moving;
  D435Coverage m_coverage = D435Coverage::SearchWindow;
  bool m_refineWholeFrame = false;
  std::optional<PartPriorSource> m_priors;
  std::optional<HolePriors> m_lastPriors;
  std::function<vpHomogeneousMatrix()> m_believedWMc;
};

//! The detector's view of a rendered camera's pinhole model.
CameraIntrinsics intrinsicsOf(const CameraModel &camera);

//! p with what the rendered camera declares to the detector: its depth noise's stereo terms, its fattening, flying
//! pixels, incidence term's grazing limit and disparity step (every other field as given).
HoleDetectorParams declaredBy(const D435Config &d435, HoleDetectorParams p);

//! Detector settings for a scene: the expected diameter is that of the scene's first hole.
HoleDetectorParams detectorParamsFor(const Scene &scene, const D435Config &d435);

} // namespace p2pvs
