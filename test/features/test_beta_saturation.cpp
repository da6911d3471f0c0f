// SPDX-License-Identifier: GPL-2.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>

#include <p2pvs/features/vpBetaSaturation.h>

namespace
{

// The paper's values (Sec. IV): tau = 4 ms, v_max = 50 mm/s, w_max = 40 deg/s, beta' = 0.001.
vpBetaSaturation paperPolicy()
{
  return vpBetaSaturation(0.004, 0.05, vpMath::rad(40), 0.001, 0.001);
}

double norm3(const vpColVector &v, unsigned int first)
{
  return std::sqrt(v[first] * v[first] + v[first + 1] * v[first + 1] + v[first + 2] * v[first + 2]);
}

// cos of the angle between two 3-vectors; 1 when the direction is kept.
double cosine(const vpColVector &a, const vpColVector &b, unsigned int first)
{
  double d = 0;
  for (unsigned int i = first; i < first + 3; ++i)
    d += a[i] * b[i];
  return d / (norm3(a, first) * norm3(b, first));
}

} // namespace

TEST(BetaSaturation, PerCycleCapsAreThePapersPointTwoMillimetreAndPointSixteenDegree)
{
  vpBetaSaturation policy = paperPolicy();
  vpColVector huge(6, 0.0);
  huge[2] = 10.0; // 10 m of raw correction along z
  huge[3] = 5.0;  // 5 rad about x
  const vpColVector s = policy.correction(huge);
  EXPECT_NEAR(s[2], 0.2e-3, 1e-15);
  EXPECT_NEAR(vpMath::deg(s[3]), 0.16, 1e-12);
  const vpColVector v = policy.twist(huge);
  EXPECT_NEAR(v[2], 0.05, 1e-12);
  EXPECT_NEAR(vpMath::deg(v[3]), 40.0, 1e-9);
}

TEST(BetaSaturation, NeverExceedsTheCapsAndKeepsEachDirectionOnRandomInputs)
{
  vpBetaSaturation policy = paperPolicy();
  const double capT = 0.05 * 0.004, capR = vpMath::rad(40) * 0.004;
  std::mt19937 rng(42);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> logScale(-12, 12);
  for (int trial = 0; trial < 100000; ++trial) {
    vpColVector raw(6);
    const double st = std::pow(10.0, logScale(rng)), sr = std::pow(10.0, logScale(rng));
    for (unsigned int i = 0; i < 3; ++i) {
      raw[i] = st * g(rng);
      raw[3 + i] = sr * g(rng);
    }
    const p2pvs::SaturationResult r = policy.apply(raw);
    ASSERT_FALSE(r.rejected);
    ASSERT_LE(norm3(r.correction, 0), capT * (1 + 1e-12));
    ASSERT_LE(norm3(r.correction, 3), capR * (1 + 1e-12));
    ASSERT_NEAR(cosine(r.correction, raw, 0), 1.0, 1e-12);
    ASSERT_NEAR(cosine(r.correction, raw, 3), 1.0, 1e-12);
    ASSERT_EQ(r.translationCapped, 0.001 * norm3(raw, 0) > capT);
    ASSERT_EQ(r.rotationCapped, 0.001 * norm3(raw, 3) > capR);
  }
}

TEST(BetaSaturation, IsTheScalingByBetaBelowTheCaps)
{
  vpBetaSaturation policy(0.004, 0.05, vpMath::rad(40), 0.002, 0.0005);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 1000; ++trial) {
    vpColVector raw(6);
    for (unsigned int i = 0; i < 3; ++i) {
      raw[i] = 0.05 * u(rng);    // at most 0.087 m: 0.17 mm after beta'_p, under the 0.2 mm cap
      raw[3 + i] = 0.6 * u(rng); // at most 1.04 rad: 0.03 deg after beta'_r, under the 0.16 deg cap
    }
    const vpColVector s = policy.correction(raw);
    for (unsigned int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(s[i], 0.002 * raw[i]);
      EXPECT_DOUBLE_EQ(s[3 + i], 0.0005 * raw[3 + i]);
    }
  }
}

TEST(BetaSaturation, CapsTranslationAndRotationSeparately)
{
  vpBetaSaturation policy = paperPolicy();
  vpColVector raw(6, 0.0);
  raw[0] = 100.0; // saturates
  raw[4] = 1e-3;  // tiny rotation, far below its cap: untouched
  const p2pvs::SaturationResult r = policy.apply(raw);
  EXPECT_TRUE(r.translationCapped);
  EXPECT_FALSE(r.rotationCapped);
  EXPECT_DOUBLE_EQ(r.correction[4], 1e-6);
}

TEST(BetaSaturation, ZeroStaysZeroAndNonFiniteInputGivesZeroAndAFlag)
{
  vpBetaSaturation policy = paperPolicy();
  const p2pvs::SaturationResult zero = policy.apply(vpColVector(6, 0.0));
  EXPECT_FALSE(zero.rejected);
  EXPECT_EQ(zero.correction.frobeniusNorm(), 0.0);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    for (unsigned int i = 0; i < 6; ++i) {
      vpColVector raw(6, 0.01);
      raw[i] = bad;
      const p2pvs::SaturationResult r = policy.apply(raw);
      EXPECT_TRUE(r.rejected);
      EXPECT_EQ(r.correction.size(), 6u);
      EXPECT_EQ(r.correction.frobeniusNorm(), 0.0);
      const vpColVector v = policy.twist(raw);
      for (unsigned int k = 0; k < 6; ++k)
        EXPECT_EQ(v[k], 0.0);
    }
  }
  vpColVector extreme(6, std::numeric_limits<double>::max());
  const p2pvs::SaturationResult r = policy.apply(extreme);
  EXPECT_FALSE(r.rejected);
  EXPECT_NEAR(norm3(r.correction, 0), 0.05 * 0.004, 1e-15);
  // Direction kept: the raw correction points along (1, 1, 1).
  for (unsigned int i = 0; i < 3; ++i)
    EXPECT_NEAR(r.correction[i], 0.05 * 0.004 / std::sqrt(3.0), 1e-15);
}

TEST(BetaSaturation, RejectsNonPositiveParametersAndWrongSizes)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(vpBetaSaturation(0, 0.05, 0.7, 0.001, 0.001), vpException);
  EXPECT_THROW(vpBetaSaturation(0.004, -0.05, 0.7, 0.001, 0.001), vpException);
  EXPECT_THROW(vpBetaSaturation(0.004, 0.05, nan, 0.001, 0.001), vpException);
  EXPECT_THROW(vpBetaSaturation(0.004, 0.05, 0.7, 0, 0.001), vpException);
  EXPECT_THROW(vpBetaSaturation(0.004, 0.05, 0.7, 0.001, -1), vpException);
  vpBetaSaturation policy = paperPolicy();
  EXPECT_THROW(policy.apply(vpColVector(5, 0.0)), vpException);
}
