// SPDX-License-Identifier: GPL-2.0-or-later
#include "HolePose.h"

#include <Eigen/Geometry>

namespace p2pvs
{

vpHomogeneousMatrix holeFrame(const Eigen::Vector3d &centre, const Eigen::Vector3d &axisIntoWall)
{
  const Eigen::Vector3d z = axisIntoWall.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
  if (x.norm() < 1e-3)
    x = Eigen::Vector3d::UnitY() - z.y() * z;
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  vpHomogeneousMatrix M;
  for (int r = 0; r < 3; ++r) {
    M[r][0] = x(r);
    M[r][1] = y(r);
    M[r][2] = z(r);
    M[r][3] = centre(r);
  }
  return M;
}

} // namespace p2pvs
