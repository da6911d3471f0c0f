// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/sim/Kr120Model.h>

namespace p2pvs
{

//! The frame an inverse-kinematics target is given for.
enum class Kr120Frame { flange, camera, tool };

struct Kr120IkResult {
  bool ok = false;
  JointVector q{};          //!< solution (or the best attempt when !ok), inside the joint limits
  double positionError = 0; //!< m, of the tool frame
  double angleError = 0;    //!< rad, of the tool frame
  int iterations = 0;       //!< over all starts
  std::string reason;       //!< empty when ok
};

/*!
  Iterative inverse kinematics (Levenberg-Marquardt on Simbody's tool Jacobian, joints clamped inside their
  limits by the diff-IK margin). Starts from the seed, then from seeded random configurations; among the
  solutions found it returns the one nearest the seed. A wrist centre beyond the arm's reach is reported as
  outside the workspace without iterating.
*/
Kr120IkResult solveIk(const Kr120Model &model, const vpHomogeneousMatrix &wMx, Kr120Frame frame,
                      const JointVector &seed);

} // namespace p2pvs
