// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <functional>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/sim/Robot.h>

namespace p2pvs
{

//! Where the controller believes the tool is: its own forward kinematics of its own joint readings.
using BelievedPose = std::function<vpHomogeneousMatrix()>;

/*!
  The tool twist (t frame, m/s and rad/s) of a Cartesian move from the believed tool pose wMt towards wMt*: the
  twist of the tool's displacement \f$ {}^t\mathbf{M}_{t^*} = {}^w\mathbf{M}_t^{-1}\,{}^w\mathbf{M}_{t^*} \f$ times
  `gain` (1/s), scaled down as a whole so that |v| <= vMax and |w| <= wMax.
*/
vpColVector cartesianTwistTo(const vpHomogeneousMatrix &wMt, const vpHomogeneousMatrix &wMtGoal, double gain,
                             double vMax, double wMax);

//! How a feed-forward move ended.
struct FeedForwardResult {
  bool reached = false; //!< the believed pose came within the tolerances
  double time = 0;      //!< s of simulated time it took
  int cycles = 0;       //!< control cycles it took
};

/*!
  Moves `robot` blind, by what the controller believes (no vision), until its believed tool pose is within
  `positionTolerance` (m) and `angleTolerance` (rad) of wMt*, or `timeout` (s) has passed. The robot's true pose then
  differs from wMt* by whatever its controller's kinematic model gets wrong. `onCycle` sees each cycle's twist.
*/
FeedForwardResult feedForwardMove(Robot &robot, const BelievedPose &believed, const vpHomogeneousMatrix &wMtGoal,
                                  double tau, double vMax, double wMax, double timeout, double positionTolerance = 1e-5,
                                  double angleTolerance = 1e-5,
                                  const std::function<void(const vpColVector &)> &onCycle = {});

} // namespace p2pvs
