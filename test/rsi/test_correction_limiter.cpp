// SPDX-License-Identifier: GPL-2.0-or-later
// CorrectionLimiter: a twist becomes one cycle's RKorr within v_max tau and w_max tau, never a non-finite number,
// under the cap on the summed corrections.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <p2pvs/rsi/CorrectionLimiter.h>

namespace p2pvs::rsi
{
namespace
{

constexpr double kTau = 0.004;

CorrectionLimits limits()
{
  CorrectionLimits l;
  l.maxTranslationVelocity = 0.05; // 0.2 mm per cycle
  l.maxRotationVelocity = 0.5;     // 0.1146 deg per cycle
  l.maxCumulativeTranslation = 0.001;
  l.maxCumulativeRotation = 1.0;
  return l;
}

TEST(CorrectionLimiter, ATwistWithinTheLimitsIsItsDisplacementOverTheCycle)
{
  CorrectionLimiter limiter(limits());
  const double v[6] = {0.01, -0.02, 0.03, 0, 0, 0};
  const LimitedCorrection c = limiter.next(v, kTau);
  EXPECT_EQ(c.outcome, CorrectionOutcome::Sent);
  // A pure translation: v tau, in mm.
  EXPECT_NEAR(c.rkorr.x, 0.04, 1e-12);
  EXPECT_NEAR(c.rkorr.y, -0.08, 1e-12);
  EXPECT_NEAR(c.rkorr.z, 0.12, 1e-12);
  EXPECT_NEAR(c.rkorr.a, 0, 1e-12);
  // A rotation about the tool's z: A = w tau in degrees.
  const double w[6] = {0, 0, 0, 0, 0, 0.25};
  const LimitedCorrection r = limiter.next(w, kTau);
  EXPECT_NEAR(r.rkorr.a, 0.25 * kTau * 180 / M_PI, 1e-12);
  EXPECT_NEAR(r.rkorr.b, 0, 1e-12);
  EXPECT_NEAR(r.rkorr.c, 0, 1e-12);
}

TEST(CorrectionLimiter, ATwistOverALimitIsScaledAsAWhole)
{
  CorrectionLimiter limiter(limits());
  const double v[6] = {0.3, 0.4, 0, 0, 0, 0.1}; // |v| = 0.5 m/s: ten times v_max
  const LimitedCorrection c = limiter.next(v, kTau);
  EXPECT_EQ(c.outcome, CorrectionOutcome::Scaled);
  const double t = std::hypot(c.rkorr.x, c.rkorr.y, c.rkorr.z);
  EXPECT_LE(t, 0.05 * kTau * 1000);
  EXPECT_GT(t, 0.05 * kTau * 1000 * 0.999);
  // The direction is kept: the same scale on x, y and the rotation.
  EXPECT_NEAR(c.rkorr.x / c.rkorr.y, 0.75, 1e-3);
  EXPECT_NEAR(c.rkorr.a, 0.1 * (0.05 / 0.5) * kTau * 180 / M_PI, 1e-4);
  EXPECT_EQ(limiter.scaled(), 1u);
}

TEST(CorrectionLimiter, ANonFiniteTwistSendsZero)
{
  CorrectionLimiter limiter(limits());
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    const double v[6] = {0.01, 0, 0, 0, bad, 0};
    const LimitedCorrection c = limiter.next(v, kTau);
    EXPECT_EQ(c.outcome, CorrectionOutcome::NonFinite);
    EXPECT_EQ(c.rkorr.x, 0);
    EXPECT_EQ(c.rkorr.b, 0);
  }
  EXPECT_EQ(limiter.nonFinite(), 2u);
  EXPECT_EQ(limiter.cumulative().translationNorm(), 0);
}

TEST(CorrectionLimiter, TheCumulativeCapRefusesTheStepThatWouldPassIt)
{
  CorrectionLimiter limiter(limits()); // 1 mm cap, 0.2 mm per cycle at v_max
  const double v[6] = {0.05, 0, 0, 0, 0, 0};
  int sent = 0;
  for (int k = 0; k < 10; ++k)
    sent += limiter.next(v, kTau).outcome != CorrectionOutcome::CapReached;
  // 0.19998 mm per cycle (the margin under v_max): five fit under 1 mm, the sixth does not.
  EXPECT_EQ(sent, 5);
  EXPECT_TRUE(limiter.capReached());
  EXPECT_LE(limiter.cumulative().translationNorm(), 1.0);
  const LimitedCorrection c = limiter.next(v, kTau);
  EXPECT_EQ(c.outcome, CorrectionOutcome::CapReached);
  EXPECT_EQ(c.rkorr.x, 0);
  // Going back is allowed.
  const double back[6] = {-0.05, 0, 0, 0, 0, 0};
  EXPECT_EQ(limiter.next(back, kTau).outcome, CorrectionOutcome::Scaled); // v_max is just over the margin
}

} // namespace
} // namespace p2pvs::rsi
