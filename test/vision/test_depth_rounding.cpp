// SPDX-License-Identifier: GPL-2.0-or-later
// The depth's two roundings (the matcher's disparity step, then the depth unit): the mean error the detector takes
// for them (DepthRounding.h) against draws of the D435 model's own arithmetic (src/sim/render/D435Model.cpp: the
// depth's noise, the disparity rounded to a multiple of the step, the depth to the nearest unit), and the plane's
// share of it on a wall at one depth and on a tilted one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "DepthRounding.h"

using namespace p2pvs;

namespace
{

DepthNoiseModel steppedD435()
{
  DepthNoiseModel m;
  m.disparityStep = 1.0 / 32;
  return m;
}

//! The mean written depth minus z over n draws of the model's arithmetic, and its standard error.
double drawnBias(const DepthNoiseModel &m, double z, int n, std::mt19937 &rng, double &stderrOut)
{
  std::normal_distribution<double> g(0, 1);
  const double fxB = m.fx * m.baseline, sigma = m.sigma(z);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double measured = z + sigma * g(rng);
    const double stepped = fxB / (std::floor(fxB / measured / m.disparityStep + 0.5) * m.disparityStep);
    const double written = m.quantisation * std::floor(stepped / m.quantisation + 0.5);
    sum += written - z;
    sum2 += (written - z) * (written - z);
  }
  const double mean = sum / n;
  stderrOut = std::sqrt((sum2 / n - mean * mean) / n);
  return mean;
}

//! A plane's inliers on a grid of the D435's 848x480 rays, the wall z = z0 + slope x.
Cloud wallSample(double z0, double slope, std::vector<int> &inliers)
{
  Cloud c;
  const DepthNoiseModel m;
  for (int v = 0; v < 480; v += 6)
    for (int u = 0; u < 848; u += 6) {
      const double x = (u - 424.0) / m.fx, y = (v - 240.0) / m.fx;
      const double z = z0 / (1 - slope * x); // the ray (x, y, 1) z meets z = z0 + slope X
      c.push_back(pcl::PointXYZ(static_cast<float>(x * z), static_cast<float>(y * z), static_cast<float>(z)));
      inliers.push_back(static_cast<int>(c.size()) - 1);
    }
  return c;
}

//! The plane through a sample with its least-squares normal matrix inverse, as WallPlane.cpp has it.
WallPlane planeOf(const Cloud &c, double slope, Eigen::Matrix3d &Ainv)
{
  WallPlane p;
  p.n = Eigen::Vector3d(-slope, 0, 1).normalized();
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const pcl::PointXYZ &q : c)
    m += q.getVector3fMap().cast<double>();
  p.centroid = m / static_cast<double>(c.size());
  p.offset = -p.n.dot(p.centroid);
  p.e1 = (Eigen::Vector3d::UnitX() - p.n.x() * p.n).normalized();
  p.e2 = p.n.cross(p.e1);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (const pcl::PointXYZ &q : c) {
    const Eigen::RowVector3d J = p.heightJacobian(q.getVector3fMap().cast<double>());
    A += J.transpose() * J;
  }
  Ainv = A.inverse();
  return p;
}

} // namespace

TEST(DepthRounding, TheMeanErrorIsTheModelsTwoRoundingsOfANoisyDepth)
{
  const DepthNoiseModel m = steppedD435();
  std::mt19937 rng(3);
  const DepthRoundingBias bias(m, 0.35, 1.05, 0);
  double largest = 0;
  for (double z : {0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}) {
    double se = 0;
    const double drawn = drawnBias(m, z, 400000, rng, se);
    // The table takes the noise in disparity (std s), the model draws it in depth (std z^2 s / fx B): the two differ
    // by the noise's curvature, some (s / d)^2 of it, under a micrometre here; 4 standard errors for the draws.
    EXPECT_NEAR(bias.at(z, 0), drawn, 4 * se + 2e-6) << "at " << z << " m";
    largest = std::max(largest, std::abs(drawn));
  }
  // The offset is there to be modelled: a tenth of a millimetre or more at some of these depths.
  EXPECT_GT(largest, 1e-4);
}

TEST(DepthRounding, AWallAtOneDepthCarriesTheMeanSquareATiltedOneAveragesItOut)
{
  const DepthNoiseModel m = steppedD435();
  for (double z0 : {0.6, 0.8}) {
    std::vector<int> inliers;
    const Cloud frontal = wallSample(z0, 0, inliers);
    Eigen::Matrix3d Ainv;
    const WallPlane plane = planeOf(frontal, 0, Ainv);
    const Eigen::Matrix3d S = roundingOffsetCovariance(plane, frontal, inliers, Ainv, m);
    // A frontal wall is at depth z0 at every pixel: the plane takes the whole offset, b(z0) at each shift, so its
    // variance is the mean of b^2 over the shifts.
    const DepthRoundingBias bias(m, z0 * 0.9, z0 * 1.2, kRoundingShifts);
    double meanSquare = 0;
    for (int k = -kRoundingShifts; k <= kRoundingShifts; ++k)
      meanSquare += std::pow(bias.at(z0, k), 2) / (2 * kRoundingShifts + 1);
    EXPECT_NEAR(S(2, 2), meanSquare, 0.01 * meanSquare) << z0;
    // And next to nothing in its tilt (the points' float depths differ by a micrometre): 0.1 m from the centroid.
    EXPECT_LT(0.01 * S(0, 0), 1e-3 * S(2, 2)) << z0;
    // Tilted by 30 degrees the wall's depth spans some 20 cm, thousands of levels: the offsets average out.
    std::vector<int> tiltedInliers;
    const double slope = std::tan(M_PI / 6);
    const Cloud tilted = wallSample(z0, slope, tiltedInliers);
    const WallPlane tiltedPlane = planeOf(tilted, slope, Ainv);
    const Eigen::Matrix3d T = roundingOffsetCovariance(tiltedPlane, tilted, tiltedInliers, Ainv, m);
    EXPECT_LT(T(2, 2), 0.05 * S(2, 2)) << z0;
  }
}

TEST(DepthRounding, NothingWithoutADisparityStep)
{
  std::vector<int> inliers;
  const Cloud frontal = wallSample(0.8, 0, inliers);
  Eigen::Matrix3d Ainv;
  const WallPlane plane = planeOf(frontal, 0, Ainv);
  EXPECT_EQ(roundingOffsetCovariance(plane, frontal, inliers, Ainv, DepthNoiseModel{}), Eigen::Matrix3d::Zero());
}
