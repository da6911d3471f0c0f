// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Bounds on the joint servo's lag, derived from its gains: see the comment atop test_kr120_tracking.cpp.

#include <cmath>
#include <utility>

#include <p2pvs/sim/Kr120Robot.h>

namespace p2pvs::test
{

constexpr double kIntraCycle = 1.01; // J and the speeds drift within one 4 ms cycle: 1 % covers it

inline double norm3(const vpColVector &v, int from)
{
  return std::sqrt(v[from] * v[from] + v[from + 1] * v[from + 1] + v[from + 2] * v[from + 2]);
}

struct ServoBounds {
  JointVector error, speed; // per joint
};

inline ServoBounds servoBounds(const Kr120Params &p, double tau)
{
  const double w = p.servo.naturalFrequency, e = std::exp(1.0);
  ServoBounds b;
  for (int i = 0; i < 6; ++i) {
    b.error[i] = p.joints[i].aMax * (1 / (w * w) + tau / (e * w));
    b.speed[i] = p.joints[i].aMax * (2 / (e * w) + tau * (1 + std::exp(-2.0)));
  }
  return b;
}

// Bound on how much the measured tool speeds (v, w) can exceed the command's, at the robot's current state.
inline std::pair<double, double> twistExcessBound(const Kr120Robot &robot, const ServoBounds &b)
{
  const Kr120Model &model = robot.model();
  const vpMatrix J = model.toolJacobian(robot.jointAngles());
  const vpMatrix Jref = model.toolJacobian(robot.referenceAngles());
  vpColVector lag(6, 0.0), qdotRef(6);
  for (int i = 0; i < 6; ++i)
    qdotRef[i] = robot.lastDiffIk().qdot[i];
  for (int r = 0; r < 6; ++r)
    for (int j = 0; j < 6; ++j)
      lag[r] += std::abs(J[r][j]) * b.speed[j];
  const vpColVector mismatch = (J - Jref) * qdotRef;
  return {kIntraCycle * (norm3(lag, 0) + norm3(mismatch, 0)), kIntraCycle * (norm3(lag, 3) + norm3(mismatch, 3))};
}

} // namespace p2pvs::test
