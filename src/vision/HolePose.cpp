// SPDX-License-Identifier: GPL-2.0-or-later
#include "HolePose.h"

#include <Eigen/Geometry>

#include "AxisBasis.h"

namespace p2pvs
{

vpHomogeneousMatrix holeFrame(const Eigen::Vector3d &centre, const Eigen::Vector3d &axisIntoWall)
{
  const Eigen::Vector3d z = axisIntoWall.normalized();
  const auto [x, y] = basisAcross(z);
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
