// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpTranslationVector.h>

namespace p2pvs
{

//! Why a detection has no hole; None when it has one.
enum class HoleDetectionFailure {
  None,               //!< found
  BadInput,           //!< empty, wrong size, not organized, unusable intrinsics
  TooFewPoints,       //!< too few valid depth points to look for a wall
  NoPlane,            //!< no wall plane among the valid points
  NoHoleSizedOpening, //!< a wall, but no opening in it of the expected diameter
  Ambiguous,          //!< several openings fit and nothing says which one is meant
  NotInGate,          //!< with priors: openings were found, none in the target's gate (HolePriors)
};

//! A short lower-case name for logs and JSON ("no plane", ...).
const char *toString(HoleDetectionFailure failure);

//! Which edge of the mouth the rim circle was fitted on (HoleDetectorParams::chamferWidth).
enum class RimEdge {
  Single,       //!< no chamfer declared: the mouth's one edge
  Bore,         //!< a chamfer declared; the rim is the bore's edge, its inner one
  OuterChamfer, //!< a chamfer declared; the rim is the chamfer's outer edge on the wall
};

//! "single", "bore" or "outer_chamfer".
const char *toString(RimEdge edge);

//! A rectangle of image pixels: columns u0 .. u0 + width - 1, rows v0 .. v0 + height - 1.
struct PixelWindow {
  int u0 = 0, v0 = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
};

/*!
  One opening that passed every check of the rim, as the gates of HolePriors judged it
  (docs/detector.md#the-right-hole). Filled only when the detector is given priors.
*/
struct HoleOpening {
  vpTranslationVector centre; //!< the rim circle's centre on the wall (camera frame, m)
  double diameter = 0;        //!< the rim circle's free diameter (m), before any radius prior
  double diameterSigma = 0;   //!< its std, the fit's and the pixel grid's (m)
  bool inTargetGate = false;  //!< fits the target's gate, in diameter and in position
  int otherGates = 0;         //!< how many other declared holes' gates it fits
  vpTranslationVector normal; //!< the wall's normal there (camera frame, unit), for drawing its circle
};

//! The hole pose in the camera frame (docs/frames.md#the-frames), or why there is none. Never holds a NaN pose.
struct HoleDetection {
  bool found = false;
  HoleDetectionFailure failure = HoleDetectionFailure::None;
  std::string reason; //!< human-readable detail; empty when found

  vpHomogeneousMatrix cMh;   //!< origin at the centre of the mouth, z_h into the wall; identity when not found
  double radius = 0;         //!< fitted mouth radius (m); with a declared chamfer the bore's, whichever edge was fitted
  bool axisFromBore = false; //!< z_h from a cylinder fit on the bore rather than the wall normal
  //! A cylinder fitted the bore: its axis is z_h, or it lies within boreMinTiltDeg of the wall's normal, which is
  //! kept. False when the fit was not tried or found no cylinder (z_h is then the wall's normal for want of one).
  bool boreFitted = false;
  std::string boreNote; //!< why the bore's cylinder was not used, when it was tried
  //! The origin of cMh was taken with the bore cylinder's axis (HoleDetectorParams::tiltedMouth): the rim put back
  //! on the mouth along it, or where it meets the wall; not the rim circle's centre on the wall.
  bool mouthFromBore = false;
  //! The bore's axis (and mouth) came from the mouth's shape, a cut of the bore's declared profile by the part's
  //! surface, where the cylinder found too little of the bore's side (a bore declared at an angle to the wall by the
  //! priors; docs/detector.md#the-axis-from-the-mouth). boreFitted and axisFromBore are then set as for a cylinder.
  bool axisFromMouth = false;
  vpTranslationVector rimCentre;  //!< the rim circle's centre on the wall (camera frame, m), whatever the origin
  RimEdge edge = RimEdge::Single; //!< the edge the rim circle was fitted on

  /*!
    6x6 covariance of (mouth centre, axis z_h), both in the camera frame (m and unitless), from the depth noise
    model and the fits (the wall plane, the rim's circle, the bore's cylinder); 0x0 when not found. The axis block
    has rank 2: a unit vector only moves orthogonally to itself. When the bore was fitted and no cylinder found,
    the axis is the wall's normal with the spread of the cone the cylinder was searched in: such a frame measures
    the mouth, not the axis. The rotation about z_h is not measured and has no entry.
  */
  vpMatrix covariance;

  // Quality figures.
  int planeInliers = 0;  //!< wall inliers among the points the plane was fitted on
  double planeRms = 0;   //!< RMS distance of those inliers to the plane (m)
  int rimPoints = 0;     //!< rim points of the chosen opening
  int circleInliers = 0; //!< rim points within tolerance of the fitted circle
  double circleRms = 0;  //!< RMS radial residual of the circle inliers (m)
  int candidates = 0;    //!< openings that passed every check
  double ms = 0;         //!< wall-clock time of the detection, window and full frame together

  // The search window (HoleDetectorParams::searchWindowDiameters).
  PixelWindow window;       //!< the window searched first, in pixels of the full image; empty when none was
  bool fromWindow = false;  //!< this result is the window's; false: the full frame's (no window, or fallback)
  std::string windowReason; //!< why the window held no hole, when the full frame was searched after it

  //! With priors (HoleDetectorParams::priors): every opening found and how the gates judged it; empty without.
  std::vector<HoleOpening> openings;
};

} // namespace p2pvs
