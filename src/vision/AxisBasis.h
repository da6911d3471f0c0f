// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <utility>

#include <Eigen/Dense>

namespace p2pvs
{

/*!
  Two unit vectors orthogonal to the unit vector a and to each other, \f$ (f_1, f_2 = a \times f_1) \f$: \f$ f_1 \f$ is
  the camera's x made orthogonal to a, or its y where a is within 1e-3 of x, so that the basis, and the parameters
  written in it, stay alike from frame to frame.
*/
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> basisAcross(const Eigen::Vector3d &a)
{
  Eigen::Vector3d f1 = Eigen::Vector3d::UnitX() - a.x() * a;
  if (f1.norm() < 1e-3)
    f1 = Eigen::Vector3d::UnitY() - a.y() * a;
  f1.normalize();
  return {f1, a.cross(f1)};
}

} // namespace p2pvs
