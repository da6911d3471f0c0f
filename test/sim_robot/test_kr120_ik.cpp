// SPDX-License-Identifier: GPL-2.0-or-later
// Inverse kinematics: round trips on random reachable poses, and honest failures.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>

#include <p2pvs/sim/Kr120Ik.h>
#include <p2pvs/sim/Kr120Robot.h>

#include "Kr120TestSupport.h"

namespace p2pvs
{
namespace
{

constexpr double deg = M_PI / 180;

class Ik : public ::testing::Test
{
protected:
  Kr120Params params = test::kr120Params();
  Kr120Model model{params, test::paperCMt()};
};

TEST_F(Ik, RoundTripsOnRandomReachablePoses)
{
  // Reachable by construction: the FK of random joint angles inside the limits (less the margin).
  std::mt19937 rng(3);
  int solved = 0;
  const int n = 40;
  for (int k = 0; k < n; ++k) {
    JointVector q;
    for (int i = 0; i < 6; ++i) {
      const double m = params.diffIk.limitMargin;
      q[i] = std::uniform_real_distribution<double>(params.joints[i].qMin + m, params.joints[i].qMax - m)(rng);
    }
    const vpHomogeneousMatrix target = model.wMt(q);
    const Kr120IkResult r = solveIk(model, target, Kr120Frame::tool, params.home);
    ASSERT_TRUE(r.ok) << "pose " << k << ": " << r.reason;
    ++solved;
    const vpHomogeneousMatrix reached = model.wMt(r.q);
    const vpHomogeneousMatrix d = reached.inverse() * target;
    EXPECT_LT(d.getTranslationVector().frobeniusNorm(), 1e-5);                // 0.01 mm
    EXPECT_LT(vpThetaUVector(d.getRotationMatrix()).getTheta(), 0.001 * deg); // 0.001 deg
    EXPECT_TRUE(model.withinLimits(r.q));
  }
  EXPECT_EQ(solved, n);
}

TEST_F(Ik, SeedBranchIsKept)
{
  // A pose near the home configuration comes back as that configuration, not another branch of the arm.
  JointVector q = params.home;
  q[0] += 5 * deg;
  q[4] -= 10 * deg;
  const Kr120IkResult r = solveIk(model, model.wMt(q), Kr120Frame::tool, params.home);
  ASSERT_TRUE(r.ok) << r.reason;
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(r.q[i], q[i], 1e-6);
}

TEST_F(Ik, CameraAndFlangeTargets)
{
  JointVector q = params.home;
  q[1] += 10 * deg;
  q[3] += 20 * deg;
  for (Kr120Frame frame : {Kr120Frame::camera, Kr120Frame::flange}) {
    const vpHomogeneousMatrix target = frame == Kr120Frame::camera ? model.wMc(q) : model.wMf(q);
    const Kr120IkResult r = solveIk(model, target, frame, params.home);
    ASSERT_TRUE(r.ok) << r.reason;
    const vpHomogeneousMatrix reached = frame == Kr120Frame::camera ? model.wMc(r.q) : model.wMf(r.q);
    EXPECT_LT((reached.inverse() * target).getTranslationVector().frobeniusNorm(), 1e-5);
  }
}

TEST_F(Ik, OutsideTheWorkspaceIsReportedNotIterated)
{
  const vpHomogeneousMatrix farAway(4.0, 0, 1.0, 0, M_PI / 2, 0);
  const Kr120IkResult r = solveIk(model, farAway, Kr120Frame::tool, params.home);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("outside the workspace"), std::string::npos) << r.reason;
  EXPECT_TRUE(model.withinLimits(r.q));
  EXPECT_EQ(Kr120Robot::atPose(params, test::paperCMt(), farAway, Kr120Frame::tool), nullptr);
}

TEST_F(Ik, WithinReachButBeyondTheLimitsIsReported)
{
  // Right under the base, looking up: the wrist centre is within reach of the shoulder but A2/A3's limits forbid
  // folding the arm down there.
  const vpHomogeneousMatrix belowBase(0.0, 0, -0.6, 0, -M_PI / 2, 0);
  Kr120IkResult r = solveIk(model, belowBase, Kr120Frame::tool, params.home);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("no IK solution"), std::string::npos) << r.reason;
  for (double v : r.q)
    EXPECT_TRUE(std::isfinite(v));
}

} // namespace
} // namespace p2pvs
