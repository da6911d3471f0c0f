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
  //! How far inliers that are not the wall (read all on one side of it) pulled the offset (m; inlierPull,
  //! WallPull.h), not in covariance: the detector adds it where the wall showed dropouts (HoleDetector.cpp).
  double inlierPull = 0;

  /*!
    The fit's uncertainty. A small change of the plane is written with three parameters theta = (t1, t2, d): the
    normal turns to n + t1 e1 + t2 e2 and the plane through the inliers' centroid m moves by d along n, so that a
    point q of the plane is displaced along n by
    \f[ h(q) = d - t_1\, e_1^\top (q - m) - t_2\, e_2^\top (q - m). \f]
    covariance is that of theta (least squares on the inliers, WallPlane.cpp).
  */
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY(); //!< in-plane, e1 x e2 = n
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  //! The row vector of h(q) against theta: h = heightJacobian(q) theta.
  Eigen::RowVector3d heightJacobian(const Eigen::Vector3d &q) const
  {
    return {-e1.dot(q - centroid), -e2.dot(q - centroid), 1.0};
  }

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
