// SPDX-License-Identifier: GPL-2.0-or-later
// edgeOnlyRimTerm() against a Monte Carlo of what it models: random circles seen at random tilts and ranges, their
// rims of pixel edges moved in on the seen half by the labels' crease and out by flying pixels drawn at the declared
// rate (a flown wall pixel whose drawn depth lies beyond the labels' threshold moves its pair out by one pixel), and a
// least-squares circle through each draw. The draws' mean centre error is the term's bias, their covariance its spread,
// within what the sample size allows; the centre's NEES against the term (and the points' own noise) averages its 2
// dof.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "FlyingRimCovariance.h"

namespace
{

//! One circle on the wall z = Z (normal -z, towards the camera), seen from the origin at a tilt.
struct Scene {
  double R = 0.025;     //!< m
  double Z = 0.8;       //!< m, the wall's depth
  double tilt = 0.3;    //!< rad, the line of sight to the wall's normal at the centre
  double azimuth = 0.0; //!< rad, the tilt's direction in the wall
  double fx = 424;      //!< px
  Eigen::Vector3d centre() const
  {
    return Eigen::Vector3d(Z * std::tan(tilt) * std::cos(azimuth), Z * std::tan(tilt) * std::sin(azimuth), Z);
  }
  double footprint() const { return Z / fx; }
};

const Eigen::Vector3d kNormal(0, 0, -1);

//! The rim's true points (un-moved), their outward unit vectors, and each pair's in-plane vector to the opening.
struct Rim {
  std::vector<p2pvs::RimPoint> points;
  std::vector<int> cluster;
  std::vector<Eigen::Vector3d> outward;
};

Rim rimOf(const Scene &s, double phase)
{
  Rim rim;
  const double F = s.footprint();
  const int n = static_cast<int>(std::lround(2 * M_PI * s.R / F));
  const Eigen::Vector3d c = s.centre();
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * M_PI * k / n;
    const Eigen::Vector3d u(std::cos(a), std::sin(a), 0);
    p2pvs::RimPoint q{};
    q.p = q.onEdge = c + s.R * u;
    // The pair lies along the grid's axis nearest the radial direction, one pixel long, towards the opening.
    q.toOpening = std::abs(u.x()) > std::abs(u.y()) ? Eigen::Vector3d(-F * std::copysign(1.0, u.x()), 0, 0)
                                                    : Eigen::Vector3d(0, -F * std::copysign(1.0, u.y()), 0);
    q.u = q.v = 0;
    rim.points.push_back(q);
    rim.cluster.push_back(k);
    rim.outward.push_back(u);
  }
  return rim;
}

/*!
  One draw of the rim's radial moves: the crease on the seen half (where the in-plane ray leaves the mouth outwards,
  the label edge tau tan(alpha_r) inside, unless past the grazing limit), and on the flying arc each pair's wall pixel
  flown with probability f, its depth drawn uniformly between the wall and the bore's far side 2R / tan(alpha) behind
  it: beyond tau it is an opening pixel, the pair one pixel out. Plus independent noise of std sigma.
*/
std::vector<double> moves(const Scene &s, const Rim &rim, const p2pvs::EdgeOnlyRimModel &m, double sigma,
                          std::mt19937 &rng)
{
  const int n = static_cast<int>(rim.points.size());
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> G(0, 1);
  std::vector<double> out(n, 0.0);
  const double tau = m.openingSigmas * m.noise.sigma(s.Z) + m.noise.quantisation;
  const double farSide = 2 * s.R / std::max(1e-9, std::tan(s.tilt));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d ray = rim.points[k].onEdge.normalized();
    const Eigen::Vector3d inPlane = ray - ray.dot(kNormal) * kNormal;
    const double tanRadial = inPlane.dot(rim.outward[k]) / std::abs(ray.dot(kNormal));
    if (tanRadial > 0 && inPlane.dot(rim.outward[k]) >= std::cos(m.grazingLimit))
      out[k] -= tau * tanRadial;
    const bool flies = !(tanRadial > 0) || tau + 0.5 * s.footprint() / tanRadial > m.flyingJump;
    if (flies && U(rng) < m.flyingFraction && U(rng) * farSide > tau)
      out[k] += std::abs(rim.points[k].toOpening.dot(rim.outward[k]));
    out[k] += sigma * G(rng);
  }
  return out;
}

//! The least-squares circle's centre error (in the wall's x, y) for radial moves dr, to first order about the truth.
Eigen::Vector2d centreError(const Rim &rim, const std::vector<double> &dr, bool pinned)
{
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < dr.size(); ++k) {
    const Eigen::Vector3d J(-rim.outward[k].x(), -rim.outward[k].y(), pinned ? 0.0 : -1.0);
    A += J * J.transpose();
    g += J * dr[k];
  }
  if (pinned)
    A(2, 2) = 1;
  return (-A.inverse() * g).head<2>();
}

struct Check {
  Eigen::Vector2d mean, bias;
  Eigen::Matrix2d covariance, spread;
  double nees = 0;
  int draws = 0;
};

Check monteCarlo(const Scene &s, const p2pvs::EdgeOnlyRimModel &m, bool pinned, int draws, unsigned seed)
{
  std::mt19937 rng(seed);
  const Rim rim = rimOf(s, 0.37);
  const double sigma = 0.05 * s.footprint(); // the points' own noise, small beside the bumps
  p2pvs::RimCircle circle;
  circle.centre = s.centre();
  circle.radius = s.R;
  circle.footprint = s.footprint();
  circle.radiusPinned = pinned;
  const p2pvs::EdgeOnlyRimTerm term = p2pvs::edgeOnlyRimTerm(rim.points, rim.cluster, kNormal, circle, 1e9, m);
  const Eigen::Matrix2d noise = sigma * sigma * 2.0 / rim.points.size() * Eigen::Matrix2d::Identity();
  Check c;
  c.draws = draws;
  c.bias = term.centreShift.head<2>();
  c.spread = term.spread.topLeftCorner<2, 2>();
  const Eigen::Matrix2d total = term.covariance.topLeftCorner<2, 2>() + noise;
  std::vector<Eigen::Vector2d> errors;
  c.mean.setZero();
  for (int d = 0; d < draws; ++d) {
    errors.push_back(centreError(rim, moves(s, rim, m, sigma, rng), pinned));
    c.mean += errors.back() / draws;
    c.nees += errors.back().dot(total.ldlt().solve(errors.back())) / draws;
  }
  c.covariance.setZero();
  for (const Eigen::Vector2d &e : errors)
    c.covariance += (e - c.mean) * (e - c.mean).transpose() / (draws - 1);
  c.covariance -= noise;
  return c;
}

p2pvs::EdgeOnlyRimModel mapCamera(double flying)
{
  p2pvs::EdgeOnlyRimModel m;
  m.flyingFraction = flying;
  return m;
}

} // namespace

TEST(FlyingRimCovariance, TheTermIsTheMonteCarlosMeanAndSpreadOnRandomCircles)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  const int draws = 3000;
  for (int trial = 0; trial < 8; ++trial) {
    Scene s;
    s.R = 0.01 + 0.02 * U(rng);
    s.Z = 0.4 + 0.8 * U(rng);
    s.tilt = (2 + 28 * U(rng)) * M_PI / 180;
    s.azimuth = 2 * M_PI * U(rng);
    p2pvs::EdgeOnlyRimModel m = mapCamera(0.05 + 0.15 * U(rng));
    if (trial % 4 == 1)
      m.grazingLimit = 75 * M_PI / 180;
    const bool pinned = trial % 2 == 1;
    const Check c = monteCarlo(s, m, pinned, draws, 100u + trial);
    // The mean's standard error is the spread's over the draws; the covariance's, sqrt(2 / draws) of its scale.
    const double scale = std::sqrt(c.spread.trace() / 2);
    const double meanTolerance = 4 * scale / std::sqrt(draws) + 0.02 * c.bias.norm();
    std::printf("  R %.1f mm, %.2f m, tilt %4.1f deg, f %.2f%s: bias %.3f mm (Monte Carlo %.3f), spread %.3f mm "
                "(%.3f), NEES %.2f\n",
                1e3 * s.R, s.Z, s.tilt * 180 / M_PI, m.flyingFraction, pinned ? ", radius held" : "",
                1e3 * c.bias.norm(), 1e3 * c.mean.norm(), 1e3 * scale, 1e3 * std::sqrt(c.covariance.trace() / 2),
                c.nees);
    EXPECT_LT((c.mean - c.bias).norm(), meanTolerance) << trial;
    const double band = 4 * std::sqrt(2.0 / draws);
    EXPECT_LT(c.covariance.trace(), (1 + band) * c.spread.trace()) << trial;
    EXPECT_GT(c.covariance.trace(), (1 - band) * c.spread.trace()) << trial;
    // The NEES of 2 dof over the draws: a standard error of sqrt(4 / draws), 0.04.
    EXPECT_GT(c.nees, 1.8) << trial;
    EXPECT_LT(c.nees, 2.2) << trial;
  }
}

TEST(FlyingRimCovariance, WithoutFlyingPixelsAFrontalRimGetsNextToNothing)
{
  Scene s;
  s.tilt = 0;
  const Check c = monteCarlo(s, mapCamera(0.0), false, 200, 5);
  EXPECT_LT(c.bias.norm(), 1e-3 * s.footprint());
  EXPECT_LT(c.spread.trace(), 1e-12);
}

TEST(FlyingRimCovariance, TheSeenHalfsCreaseMovesTheCentreAwayFromIt)
{
  // No flying pixels, 20 degrees: the label edge is tau tan(alpha) cos(phi) inside on the seen half, so a free
  // circle's centre moves by half of tau tan(alpha) away from it (1/pi of the half-wave's first harmonic twice).
  Scene s;
  s.tilt = 20 * M_PI / 180;
  s.Z = 0.8;
  const p2pvs::EdgeOnlyRimModel m = mapCamera(0.0);
  const Check c = monteCarlo(s, m, false, 50, 9);
  const double tau = m.openingSigmas * m.noise.sigma(s.Z) + m.noise.quantisation;
  const Eigen::Vector2d towardsFar(std::cos(s.azimuth), std::sin(s.azimuth));
  EXPECT_NEAR(c.bias.dot(towardsFar), -0.5 * tau * std::tan(s.tilt), 0.08 * tau * std::tan(s.tilt));
  EXPECT_NEAR(c.mean.dot(towardsFar), c.bias.dot(towardsFar), 1e-3 * tau);
}
