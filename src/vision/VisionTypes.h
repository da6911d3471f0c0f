// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <Eigen/Core>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace p2pvs
{

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

//! The wall: n.p + offset = 0, n pointing away from the camera, so signedDistance > 0 is behind the wall surface.
struct WallPlane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double offset = 0;
  double zFar = 0; //!< a far depth of the wall in view (90th percentile), where thresholds are set
  int inliers = 0;
  double rms = 0;

  double signedDistance(const Eigen::Vector3d &p) const { return n.dot(p) + offset; }
  //! Where the ray through the camera centre along r meets the wall; false when it runs parallel or away.
  bool intersect(const Eigen::Vector3d &r, Eigen::Vector3d &p) const
  {
    const double nr = n.dot(r);
    if (nr < 1e-6)
      return false;
    p = r * (-offset / nr);
    return true;
  }
};

} // namespace p2pvs
