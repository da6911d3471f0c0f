// SPDX-License-Identifier: GPL-2.0-or-later
// Differential IK: exact where the Jacobian is regular, uniform scaling under speed, acceleration and position
// limits, bounded through singularities, and a safe stop on nonsense input.
#include <cmath>

#include <gtest/gtest.h>

#include <p2pvs/sim/DifferentialIk.h>
#include <p2pvs/sim/Kr120Model.h>

#include "Kr120TestSupport.h"

namespace p2pvs
{
namespace
{

constexpr double deg = M_PI / 180;
constexpr double tau = 0.004;

vpColVector twist(double vx, double vy, double vz, double wx, double wy, double wz)
{
  vpColVector v(6);
  v[0] = vx, v[1] = vy, v[2] = vz, v[3] = wx, v[4] = wy, v[5] = wz;
  return v;
}

vpColVector jacobianTimes(const vpMatrix &J, const JointVector &qdot)
{
  vpColVector q(6);
  for (int i = 0; i < 6; ++i)
    q[i] = qdot[i];
  return J * q;
}

// |a - s b| for the best s: zero exactly when a is parallel to b.
double offDirection(const vpColVector &a, const vpColVector &b)
{
  const double s = vpColVector::dotProd(a, b) / vpColVector::dotProd(b, b);
  return (a - s * b).frobeniusNorm();
}

class DiffIk : public ::testing::Test
{
protected:
  Kr120Params params = test::kr120Params();
  Kr120Model model{params, test::paperCMt()};
  // The home pose is regular; a previous speed equal to the answer keeps the acceleration limit out of the way.
  DiffIkStep steadyStep(const JointVector &q, const vpColVector &V)
  {
    const vpMatrix J = model.toolJacobian(q);
    DiffIkStep first = differentialIkStep(J, V, q, JointVector{}, tau, params.joints, params.diffIk);
    for (int k = 0; k < 200; ++k)
      first = differentialIkStep(J, V, q, first.qdot, tau, params.joints, params.diffIk);
    return first;
  }
};

TEST_F(DiffIk, RegularPoseExecutesTheTwistExactly)
{
  const vpColVector V = twist(0.03, -0.02, 0.04, 0.2, -0.1, 0.3);
  const DiffIkStep s = steadyStep(params.home, V);
  EXPECT_TRUE(s.ok) << s.reason;
  EXPECT_GT(s.sigmaMin, params.diffIk.singularThreshold);
  const vpColVector executed = jacobianTimes(model.toolJacobian(params.home), s.qdot);
  EXPECT_LT((executed - V).frobeniusNorm(), 1e-12);
  EXPECT_NEAR(s.commandScale, 1.0, 1e-12);
}

TEST_F(DiffIk, SpeedLimitScalesTheWholeCorrection)
{
  // 3 m/s cannot be done: the tool must still move along the commanded direction, slower.
  const vpColVector V = twist(1.5, -1.0, 2.0, 0, 0, 0);
  const DiffIkStep s = steadyStep(params.home, V);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.reason.find("speed limit"), std::string::npos) << s.reason;
  EXPECT_LT(s.commandScale, 1.0);
  double worst = 0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(std::abs(s.qdot[i]), params.joints[i].vMax * (1 + 1e-12));
    worst = std::max(worst, std::abs(s.qdot[i]) / params.joints[i].vMax);
  }
  EXPECT_NEAR(worst, 1.0, 1e-9); // the binding joint runs at its limit
  const vpColVector executed = jacobianTimes(model.toolJacobian(params.home), s.qdot);
  EXPECT_LT(offDirection(executed, V), 1e-12 * V.frobeniusNorm());
}

TEST_F(DiffIk, AccelerationLimitFromRestKeepsTheDirection)
{
  const vpColVector V = twist(0.05, 0, 0, 0, 0, 40 * deg);
  const vpMatrix J = model.toolJacobian(params.home);
  const DiffIkStep s = differentialIkStep(J, V, params.home, JointVector{}, tau, params.joints, params.diffIk);
  EXPECT_NE(s.reason.find("acceleration limit"), std::string::npos) << s.reason;
  for (int i = 0; i < 6; ++i)
    EXPECT_LE(std::abs(s.qdot[i]), params.joints[i].aMax * tau * (1 + 1e-12));
  EXPECT_LT(offDirection(jacobianTimes(J, s.qdot), V), 1e-12);
  EXPECT_GT(s.commandScale, 0);
  EXPECT_LT(s.commandScale, 1);
}

TEST_F(DiffIk, BrakesBeforeAPositionLimit)
{
  // A5 at half its braking distance from the upper limit, moving up at full speed: it brakes as hard as it may.
  JointVector q = params.home;
  const Kr120Joint &a5 = params.joints[4];
  const double stop = a5.qMax - params.diffIk.limitMargin;
  q[4] = stop - 0.5 * a5.vMax * a5.vMax / (2 * a5.aMax);
  JointVector prev{};
  prev[4] = a5.vMax;
  const vpMatrix J = model.toolJacobian(q);
  // Ask for what A5 alone would do.
  JointVector unit{};
  unit[4] = a5.vMax;
  const vpColVector V = jacobianTimes(J, unit);
  const DiffIkStep s = differentialIkStep(J, V, q, prev, tau, params.joints, params.diffIk);
  EXPECT_FALSE(s.ok);
  EXPECT_LT(s.qdot[4], a5.vMax);
  EXPECT_GE(s.qdot[4], a5.vMax - a5.aMax * tau * (1 + 1e-9)); // braking no harder than allowed
  // From a start that can still stop in time, driving it to the limit cycle by cycle never crosses the margin.
  q[4] = stop - 1.2 * (a5.vMax * tau + a5.vMax * a5.vMax / (2 * a5.aMax));
  JointVector qdot = prev;
  for (int k = 0; k < 2000; ++k) {
    const DiffIkStep step = differentialIkStep(model.toolJacobian(q), V, q, qdot, tau, params.joints, params.diffIk);
    for (int i = 0; i < 6; ++i) {
      EXPECT_LE(std::abs(step.qdot[i] - qdot[i]), params.joints[i].aMax * tau * (1 + 1e-9));
      qdot[i] = step.qdot[i];
      q[i] += qdot[i] * tau;
    }
    ASSERT_LE(q[4], stop + 1e-9) << "cycle " << k;
  }
  EXPECT_NEAR(qdot[4], 0, 1e-9);
}

TEST_F(DiffIk, BoundedThroughTheWristSingularity)
{
  // A5 = 0 lines up A4 and A6: the tool Jacobian loses rank. The answer must stay finite and within speed limits.
  JointVector q = params.home;
  q[4] = 0;
  const vpMatrix J = model.toolJacobian(q);
  const vpColVector V = twist(0.0, 0.05, 0.0, 0, 40 * deg, 0);
  const DiffIkStep s = steadyStep(q, V);
  EXPECT_LT(s.sigmaMin, 1e-9);
  EXPECT_NE(s.reason.find("singularity"), std::string::npos) << s.reason;
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(std::isfinite(s.qdot[i]));
    EXPECT_LE(std::abs(s.qdot[i]), params.joints[i].vMax * (1 + 1e-12));
  }
  EXPECT_LE(s.commandScale, 1.0 + 1e-12);
}

TEST_F(DiffIk, NonsenseInputStopsAtTheAccelerationLimit)
{
  JointVector prev{};
  prev[0] = 0.5;
  const vpMatrix J = model.toolJacobian(params.home);
  for (const vpColVector &V : {twist(NAN, 0, 0, 0, 0, 0), twist(0, INFINITY, 0, 0, 0, 0), vpColVector(3, 0.0)}) {
    const DiffIkStep s = differentialIkStep(J, V, params.home, prev, tau, params.joints, params.diffIk);
    EXPECT_FALSE(s.ok);
    EXPECT_NEAR(s.qdot[0], 0.5 - params.joints[0].aMax * tau, 1e-12);
    for (int i = 1; i < 6; ++i)
      EXPECT_EQ(s.qdot[i], 0.0);
  }
  const DiffIkStep s =
      differentialIkStep(J, twist(0.01, 0, 0, 0, 0, 0), params.home, prev, NAN, params.joints, params.diffIk);
  EXPECT_FALSE(s.ok);
  for (double v : s.qdot)
    EXPECT_TRUE(std::isfinite(v));
}

TEST(BrakingSpeed, StopsWithinTheDistance)
{
  // One more cycle at v, then constant deceleration a: v tau + v^2 / (2 a) must equal the distance.
  for (double d : {1e-4, 0.01, 0.3, 2.0}) {
    const double a = 2.5, t = 0.004;
    const double v = brakingSpeed(d, a, t);
    EXPECT_NEAR(v * t + v * v / (2 * a), d, 1e-12);
  }
  EXPECT_EQ(brakingSpeed(-0.1, 2.5, 0.004), 0.0);
  EXPECT_EQ(brakingSpeed(0.0, 2.5, 0.004), 0.0);
}

} // namespace
} // namespace p2pvs
