// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <Eigen/Core>
#include <visp3/core/vpHomogeneousMatrix.h>

namespace p2pvs
{

/*!
  cMh from the mouth's centre and the axis into the wall. The rotation about the axis is free in the task;
  x_h is the camera's x projected on the plane normal to the axis (its y when x is nearly the axis), so the same
  view always gives the same frame.
*/
vpHomogeneousMatrix holeFrame(const Eigen::Vector3d &centre, const Eigen::Vector3d &axisIntoWall);

} // namespace p2pvs
