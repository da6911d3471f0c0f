// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "RimCircle.h"
#include "VisionTypes.h"

namespace p2pvs
{

struct BoreAxis {
  Eigen::Vector3d axis; //!< unit, into the wall
  double radius = 0;
  int points = 0;
  int inliers = 0;
  //! Where the axis meets the wall plane (camera frame, m): the centre of the mouth of a bore at any tilt.
  Eigen::Vector3d mouth = Eigen::Vector3d::Zero();
  //! Covariance of axis (camera frame, rank 2, orthogonal to it): the cylinder fit's, from its inliers' residuals.
  Eigen::Matrix3d axisCovariance = Eigen::Matrix3d::Zero();
  //! The same fit's covariance of the axis's position at mouth, orthogonal to the axis (rank 2), for a wall plane
  //! taken as exact, and its cross-covariance with the axis (position rows, axis columns).
  Eigen::Matrix3d mouthCovariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d mouthAxisCovariance = Eigen::Matrix3d::Zero();
};

/*!
  Cylinder (SACMODEL_CYLINDER with normals) through the bore points seen through the mouth: the axis of a hole
  not drilled along the wall normal. Searched within boreMaxTiltDeg of the wall normal. Empty, with why, when too
  little of the bore is seen or no cylinder of the mouth's radius fits.
*/
std::optional<BoreAxis> fitBoreAxis(const Cloud &cloud, const std::vector<PixelClass> &labels,
                                    const CameraIntrinsics &K, const WallPlane &plane, const RimCircle &mouth,
                                    const HoleDetectorParams &params, std::string &why);

} // namespace p2pvs
