// SPDX-License-Identifier: GPL-2.0-or-later
// inlierPull() (WallPull.h) on drawn walls: a plane's inliers, Gaussian about the wall with the noise model's spread,
// and a known share of them read behind it (a metal wall's mirrored depths), all within the inlier distance. The
// least squares' offset is the inliers' mean, so its error is known exactly; the term must cover it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "WallPull.h"

using namespace p2pvs;

namespace
{

//! One drawn wall: the residuals to the least-squares plane, their model variances and that plane's offset error.
struct DrawnWall {
  std::vector<double> residuals, sigma2;
  double error = 0;   //!< the least squares' centre minus the wall (m)
  double meanVar = 0; //!< sum(sigma_i^2) / N^2, the mean's variance by the model (m^2)
};

/*!
  n inliers of sigma 1.4 to 4.5 mm (a whole frame from 0.6 to 1.1 m), a share `behind` of them read farther by a
  uniform draw in [near, far] sigma_i, kept when within three of the frame's largest sigmas of the wall, as the
  plane's inlier distance keeps them (WallPlane.cpp).
*/
DrawnWall drawWall(std::mt19937 &rng, int n, double behind, double near, double far)
{
  std::uniform_real_distribution<double> spread(1.4e-3, 4.5e-3), u(0, 1), depth(near, far);
  std::normal_distribution<double> g(0, 1);
  const double window = 3 * 4.5e-3;
  DrawnWall w;
  std::vector<double> raw;
  for (int i = 0; i < n; ++i) {
    const double s = spread(rng);
    double r = s * g(rng);
    if (u(rng) < behind)
      r += depth(rng) * s;
    if (std::abs(r) > window)
      continue;
    raw.push_back(r);
    w.sigma2.push_back(s * s);
  }
  const double N = static_cast<double>(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    w.error += raw[i] / N;
    w.meanVar += w.sigma2[i] / (N * N);
  }
  for (double r : raw)
    w.residuals.push_back(r - w.error);
  return w;
}

//! Over `draws` walls: the mean of b^2 / meanVar, the mean NEES of the offset with b^2 added and the share beyond
//! chi-square(1)'s 0.95 quantile.
struct Summary {
  double termOverMeanVar = 0, nees = 0, beyond = 0, errorOverSd = 0;
};

Summary summarise(unsigned seed, int draws, double behind, double near, double far)
{
  std::mt19937 rng(seed);
  Summary s;
  for (int k = 0; k < draws; ++k) {
    const DrawnWall w = drawWall(rng, 6000, behind, near, far);
    const double b = inlierPull(w.residuals, w.sigma2);
    const double nees = w.error * w.error / (w.meanVar + b * b);
    s.termOverMeanVar += b * b / w.meanVar / draws;
    s.nees += nees / draws;
    s.beyond += (nees > 3.8415) / static_cast<double>(draws);
    s.errorOverSd += w.error / std::sqrt(w.meanVar) / draws;
  }
  return s;
}

} // namespace

// On a wall the noise alone explains, delta is the difference of two estimates of one centre, N(0, 1.1 meanVar)
// (kWallPullSpread); the clipped square beyond 1.1 meanVar then averages 1.1 E[max(0, X - 1)], X ~ chi-square(1),
// and E[max(0, X - 1)] = E[1 - X; X < 1] = 2 phi(1) (as E[X; X < 1] = P(X < 1) - 2 phi(1)): 0.532 meanVar, to which
// the unseen part adds kWallPullUnseen.
TEST(WallPull, OnAWallWithoutWrongDepthsTheTermIsItsClosedForm)
{
  const Summary s = summarise(1, 400, 0, 0, 0);
  const double expected = kWallPullSpread * 2 * std::exp(-0.5) / std::sqrt(2 * M_PI) + kWallPullUnseen;
  std::printf("  clean wall: b^2 / meanVar %.3f (closed form %.3f), NEES %.3f\n", s.termOverMeanVar, expected, s.nees);
  // 400 draws of a clipped chi-square: its standard error is about 0.05 meanVar.
  EXPECT_NEAR(s.termOverMeanVar, expected, 0.15);
  // The mean is unbiased and the covariance larger than its variance: NEES under 1, as much as the term adds.
  EXPECT_LT(s.nees, 1.0);
  EXPECT_GT(s.nees, 1 / (1 + expected) - 0.15);
}

// A machined wall's wrong depths, 5 to 50 mm behind (about 2 to 15 sigma): the biweight sees them, and b follows the
// least squares' error, which is many of its standard deviations.
TEST(WallPull, WrongDepthsBeyondTheBiweightsCutAreFound)
{
  const Summary s = summarise(2, 100, 0.05, 2.0, 6.0);
  std::printf("  far wrong depths: error %.1f sd, NEES %.2f, %.0f%% beyond\n", s.errorOverSd, s.nees, 100 * s.beyond);
  ASSERT_GT(s.errorOverSd, 5); // the pull is far larger than the noise: without the term NEES would be > 25
  EXPECT_LT(s.nees, 2.0);
  EXPECT_LT(s.beyond, 0.10);
}

// A bead-blasted wall's, 2 to 10 mm behind (0.5 to 2.6 sigma at 1 m), one percent of the points: the biweight weighs
// them almost as the wall's own, and the offset is pulled by less than delta's noise. The unseen part keeps the NEES
// at or under its dimension and the share beyond the 0.95 quantile near 5%.
TEST(WallPull, WrongDepthsWithinTheBiweightsCutAreCovered)
{
  const Summary s = summarise(3, 300, 0.01, 0.5, 2.6);
  std::printf("  near wrong depths: error %.2f sd, NEES %.2f, %.1f%% beyond\n", s.errorOverSd, s.nees, 100 * s.beyond);
  ASSERT_GT(s.errorOverSd, 0.3); // the one-sided pull the test is about
  EXPECT_LT(s.nees, 1.2);
  EXPECT_LT(s.beyond, 0.08);
}
