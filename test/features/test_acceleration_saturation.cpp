// SPDX-License-Identifier: GPL-2.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>

#include <p2pvs/features/vpAccelerationSaturation.h>

namespace
{

const double kTau = 0.004, kV = 0.05, kW = vpMath::rad(40), kA = 1.0, kAlpha = vpMath::rad(100), kK = 10.0;

vpAccelerationSaturation policy()
{
  return vpAccelerationSaturation(kTau, kV, kW, kA, kAlpha, kK, kK);
}

double norm3(const vpColVector &v, unsigned int f)
{
  return std::hypot(v[f], v[f + 1], v[f + 2]);
}

} // namespace

TEST(AccelerationSaturation, BrakingLawIsContinuousWithContinuousSlopeAndStopsWithinTheDeceleration)
{
  const double knee = kA / (kK * kK);
  auto b = [](double d) { return vpAccelerationSaturation::brakingSpeed(d, kA, kK, 1e9); };
  EXPECT_NEAR(b(knee * (1 - 1e-9)), b(knee * (1 + 1e-9)), 1e-9);
  const double h = 1e-7;
  EXPECT_NEAR((b(knee) - b(knee - h)) / h, (b(knee + h) - b(knee)) / h, 1e-3);
  // From every distance, braking at a covers at most the distance: v^2 / (2a) <= d.
  for (double d = 1e-6; d < 1.0; d *= 1.3)
    EXPECT_LE(b(d) * b(d) / (2 * kA), d * (1 + 1e-12)) << d;
  EXPECT_DOUBLE_EQ(vpAccelerationSaturation::brakingSpeed(10.0, kA, kK, kV), kV);
  EXPECT_EQ(vpAccelerationSaturation::brakingSpeed(0.0, kA, kK, kV), 0.0);
}

TEST(AccelerationSaturation, NeverExceedsSpeedOrAccelerationOnRandomSequences)
{
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> logScale(-6, 3);
  vpAccelerationSaturation p = policy();
  vpColVector previous(6, 0.0);
  for (int k = 0; k < 100000; ++k) {
    vpColVector raw(6);
    const double st = std::pow(10.0, logScale(rng)), sr = std::pow(10.0, logScale(rng));
    for (unsigned int i = 0; i < 3; ++i) {
      raw[i] = st * g(rng);
      raw[3 + i] = sr * g(rng);
    }
    if (k % 97 == 0)
      raw[k % 6] = std::numeric_limits<double>::quiet_NaN();
    const p2pvs::SaturationResult r = k % 89 == 0 ? p.brake() : p.apply(raw);
    const vpColVector twist = r.correction / kTau;
    ASSERT_LE(norm3(twist, 0), kV * (1 + 1e-12));
    ASSERT_LE(norm3(twist, 3), kW * (1 + 1e-12));
    const vpColVector acc = (twist - previous) / kTau;
    ASSERT_LE(norm3(acc, 0), kA * (1 + 1e-9));
    ASSERT_LE(norm3(acc, 3), kAlpha * (1 + 1e-9));
    for (unsigned int i = 0; i < 6; ++i)
      ASSERT_TRUE(std::isfinite(twist[i]));
    previous = twist;
  }
}

TEST(AccelerationSaturation, AStraightMoveTakesTheTimeOptimalProfileAndStopsOnTheTarget)
{
  // A target 0.3 m away along x, the raw correction being the remaining distance (a perfect Gauss-Newton step).
  vpAccelerationSaturation p = policy();
  double x = 0, t = 0, maxOvershoot = 0;
  const double D = 0.3;
  while (t < 20) {
    vpColVector raw(6, 0.0);
    raw[0] = D - x;
    x += p.apply(raw).correction[0];
    t += kTau;
    maxOvershoot = std::max(maxOvershoot, x - D);
    if (std::fabs(D - x) < 1e-3 && std::fabs(p.lastTwist()[0]) < 1e-3)
      break;
  }
  const double tOptimal = D / kV + kV / kA; // accelerate, cruise, decelerate at the limits
  EXPECT_LT(t, 1.1 * tOptimal);
  EXPECT_GT(t, tOptimal - 2 * kTau - 1e-3 / kV);
  EXPECT_LT(maxOvershoot, 1e-5);
}

TEST(AccelerationSaturation, BrakeAndRejectedInputsDecelerateToRestAtTheLimit)
{
  vpAccelerationSaturation p = policy();
  vpColVector raw(6, 0.0);
  raw[2] = 1.0;
  raw[3] = 1.0;
  for (int k = 0; k < 500; ++k)
    p.apply(raw);
  ASSERT_NEAR(p.lastTwist()[2], kV, 1e-12);
  // One gain for both parts: the rotation goes as far in proportion as the translation, 0.05 rad/s here.
  ASSERT_NEAR(p.lastTwist()[3], kV, 1e-12);
  const double cyclesToRest = std::max(norm3(p.lastTwist(), 0) / kA, norm3(p.lastTwist(), 3) / kAlpha) / kTau;
  vpColVector bad(6, 0.0);
  bad[1] = std::numeric_limits<double>::infinity();
  const p2pvs::SaturationResult r = p.apply(bad);
  EXPECT_TRUE(r.rejected);
  EXPECT_NEAR(r.correction[2] / kTau, kV - kA * kTau, 1e-12); // slowed by one cycle's worth of deceleration
  int cycles = 1;
  while (norm3(p.lastTwist(), 0) > 0 || norm3(p.lastTwist(), 3) > 0) {
    p.brake();
    ++cycles;
    ASSERT_LT(cycles, 1000);
  }
  EXPECT_EQ(cycles, static_cast<int>(std::ceil(cyclesToRest - 1e-9)));
  p.reset();
  EXPECT_EQ(p.lastTwist().frobeniusNorm(), 0.0);
}

TEST(AccelerationSaturation, RejectsBadParameters)
{
  EXPECT_THROW(vpAccelerationSaturation(kTau, kV, kW, 0, kAlpha), vpException);
  EXPECT_THROW(vpAccelerationSaturation(kTau, kV, kW, kA, -1), vpException);
  EXPECT_THROW(vpAccelerationSaturation(kTau, kV, kW, kA, kAlpha, 300.0, kK), vpException); // K tau > 1
  vpAccelerationSaturation p = policy();
  EXPECT_THROW(p.apply(vpColVector(3, 0.0)), vpException);
}
