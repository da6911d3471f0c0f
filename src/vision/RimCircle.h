// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "RimExtraction.h"
#include "VisionTypes.h"
#include <p2pvs/vision/CameraIntrinsics.h>
#include <p2pvs/vision/HoleDetectorParams.h>

namespace p2pvs
{

//! A rim that passed as the mouth of a hole of the expected size.
struct RimCircle {
  Eigen::Vector3d centre; //!< on the wall plane, camera frame
  double radius = 0;
  double footprint = 0; //!< size of a pixel on the wall at the hole (m)
  int points = 0;
  int inliers = 0;
  double rms = 0;
  //! Covariance of centre within the wall plane (camera frame, m^2, rank 2): the circle fit's and the grid's
  //! (HoleDetectorParams::rimSystematicPixels), for a plane taken as exact (its share is added by
  //! detectionCovariance).
  Eigen::Matrix3d centreCovariance = Eigen::Matrix3d::Zero();
  //! Variance of radius (m^2): the fit's, with the prior's information when it was weighed against one, plus the
  //! pixel grid's share (the same systematic term as the centre's).
  double radiusVariance = 0;
  //! How far the consensus circle's radius is off the expected one beyond twice its spread (m): a rim eroded or
  //! grown on one side (fattening where the other side is in the stereo shadow) moves the centre about as much.
  double radiusExcess = 0;
  //! The refined radius was weighed against the expected one (radiusPrior, and the consensus circle agreed with it).
  bool radiusPinned = false;
  float umin = 0, umax = 0, vmin = 0, vmax = 0; //!< image box of the rim
};

//! The checks fitRimCircle() makes on a rim, in the order it makes them: a rim that fails a later one got further
//! towards being a hole's mouth.
enum class RimCheck {
  Shape,    //!< the rim's spread is that of a hole of the expected size, neither a long line nor a speck
  Circle,   //!< a circle of the expected radius range fits through the rim
  Radius,   //!< the refined circle's radius is still within range
  Length,   //!< enough of the circumference lies on the circle (minRimFraction)
  Coverage, //!< the points on the circle go all round (minCoverageSectors of 16 sectors)
  Inside,   //!< the opening lies inside the circle: a hole, not an island
};

//! What fitRimCircle() made of one rim: the circle when every check passed, else the check that failed and why.
struct RimFit {
  std::optional<RimCircle> circle;   //!< set when the rim passed every check
  RimCheck failed = RimCheck::Shape; //!< the check the rim failed (only meaningful when circle is unset)
  std::string why;                   //!< what that check found, for the detection's reason
};

/*!
  Circle (SACMODEL_CIRCLE2D, in wall-plane coordinates) through one rim cluster, radius limited to the expected
  one within tolerance; accepted when enough of the circumference is on it, all round (angular sectors), with
  the opening on the inside. A rejected rim's RimFit says which check it failed, so the caller can report the most
  hole-like rim. A hole drilled at an angle has an elliptic mouth; within 15 degrees its axes differ by under 4%,
  and its centre is still where the axis meets the wall.

  With radiusPrior, the refinement also weighs the radius against the expected one (HoleDetectorParams::
  expectedDiameter, known to diameterSigma), when the rim's own radius is within three standard deviations of it:
  for a mouth seen from aside, where the points measured in depth cover only the seen half, the radius and the
  centre along the view's tilt are one trade-off, and the rim's errors (see diameterSigma) pull both.
*/
RimFit fitRimCircle(const std::vector<RimPoint> &rim, const std::vector<int> &cluster, const WallPlane &plane,
                    const CameraIntrinsics &K, const HoleDetectorParams &params, bool radiusPrior = false);

} // namespace p2pvs
