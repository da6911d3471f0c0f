// SPDX-License-Identifier: GPL-2.0-or-later
// rimSectorCovariance(): a rim whose residuals are independent gets next to nothing; a rim ragged by runs of
// neighbouring points (one offset shared by each sector, as an undone fattening leaves it) gets what its centre's
// error over many draws shows: the centre's NEES against the fit's covariance plus the term averages its 2 dof.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "RimSectorCovariance.h"

namespace
{

struct Draw {
  std::vector<p2pvs::RimPoint> rim;
  std::vector<int> cluster;
  p2pvs::RimCircle circle;     //!< the least-squares circle through the rim (to first order)
  Eigen::Vector2d error;       //!< its centre's error, in the wall (e1, e2) = (x, y)
  Eigen::Matrix2d independent; //!< the fit's covariance of it, the residuals taken as independent
};

/*!
  n points round a circle of radius R about the origin of the wall z = 0.5 m (normal along the camera's z), each
  radially off by its sector's shared offset (std shared) plus its own noise (std own); the circle is the linearised
  least-squares fit (centre and radius free), whose centre is (2 / n) sum u_i r_i on evenly spread points.
*/
Draw draw(std::mt19937 &rng, int n, double R, double shared, double own)
{
  std::normal_distribution<double> g(0, 1);
  std::vector<double> offset(p2pvs::kRimSectors);
  for (double &o : offset)
    o = shared * g(rng);
  Draw d;
  std::vector<double> r(n);
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const double a = -M_PI + (i + 0.5) * 2 * M_PI / n;
    const int sector = static_cast<int>((a + M_PI) / (2 * M_PI) * p2pvs::kRimSectors);
    r[i] = offset[sector] + own * g(rng);
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    centre += 2.0 / n * r[i] * u;
    p2pvs::RimPoint q{};
    q.u = q.v = 0;
    q.toOpening = -Eigen::Vector3d(u.x(), u.y(), 0);
    q.p = Eigen::Vector3d((R + r[i]) * u.x(), (R + r[i]) * u.y(), 0.5);
    q.onEdge = q.p;
    d.rim.push_back(q);
    d.cluster.push_back(i);
  }
  double mean = 0;
  for (double x : r)
    mean += x / n;
  double squares = 0;
  for (int i = 0; i < n; ++i) {
    const double a = -M_PI + (i + 0.5) * 2 * M_PI / n;
    const double e = r[i] - mean - centre.dot(Eigen::Vector2d(std::cos(a), std::sin(a)));
    squares += e * e;
  }
  d.circle.centre = Eigen::Vector3d(centre.x(), centre.y(), 0.5);
  d.circle.radius = R + mean;
  d.circle.footprint = 1e-3;
  d.error = centre;
  d.independent = squares / (n - 3) * 2.0 / n * Eigen::Matrix2d::Identity();
  return d;
}

//! The centre's mean NEES over draws, with the term (sectors) or without.
double meanNees(double shared, double own, bool sectors)
{
  std::mt19937 rng(7);
  const int draws = 400;
  double sum = 0;
  for (int k = 0; k < draws; ++k) {
    const Draw d = draw(rng, 160, 0.025, shared, own);
    Eigen::Matrix2d C = d.independent;
    if (sectors)
      C += p2pvs::rimSectorCovariance(d.rim, d.cluster, Eigen::Vector3d::UnitZ(), d.circle, 1.5).topLeftCorner<2, 2>();
    sum += d.error.dot(C.ldlt().solve(d.error));
  }
  return sum / draws;
}

} // namespace

TEST(RimSectorCovariance, IndependentResidualsGetNextToNothing)
{
  std::mt19937 rng(3);
  double term = 0, fit = 0;
  for (int k = 0; k < 100; ++k) {
    const Draw d = draw(rng, 160, 0.025, 0.0, 2e-4);
    term += p2pvs::rimSectorCovariance(d.rim, d.cluster, Eigen::Vector3d::UnitZ(), d.circle, 1.5).trace();
    fit += d.independent.trace();
  }
  // The sandwich over 16 sectors scatters by some sqrt(2 / 16) of the fit's variance; its positive part's mean is a
  // fraction of that.
  std::printf("  independent: the term's trace %.3f of the fit's\n", term / fit);
  EXPECT_LT(term, 0.25 * fit);
  // Without the term the fit is right here: NEES near its 2 dof (400 draws: a standard error of 0.1).
  EXPECT_NEAR(meanNees(0.0, 2e-4, false), 2.0, 0.35);
  EXPECT_NEAR(meanNees(0.0, 2e-4, true), 2.0, 0.5);
}

TEST(RimSectorCovariance, ResidualsSharedBySectorAreCovered)
{
  // A shared offset of 0.3 mm a sector under 0.1 mm of the points' own: the fit alone is overconfident by about the
  // points a sector (10), which the shared part's variance multiplies.
  const double without = meanNees(3e-4, 1e-4, false), with = meanNees(3e-4, 1e-4, true);
  std::printf("  shared 0.3 mm a sector: mean NEES %.2f without the term, %.2f with it (dof 2)\n", without, with);
  EXPECT_GT(without, 8.0);
  EXPECT_GT(with, 1.0);
  EXPECT_LT(with, 3.5);
}
