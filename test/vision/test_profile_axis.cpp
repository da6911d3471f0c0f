// SPDX-License-Identifier: GPL-2.0-or-later
// The known-profile axis fit (src/vision/ProfileAxis.h) against closed forms: a plane cuts a cylinder of radius R
// whose axis is tilted t off the plane's normal in an ellipse of semi-axes R and R / cos t, the major one along the
// tilt, centred where the axis crosses the plane; points drawn on such an ellipse give back the axis and that centre.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ProfileAxis.h"

using namespace p2pvs;

namespace
{

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d randomUnit(std::mt19937 &rng)
{
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

//! A plane's cut of a tilted cylinder: the ellipse's points, and the axis that made it.
struct Cut {
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d centre, axis, normal;
};

//! The ellipse of semi-axes R / cos t (along m) and R (along n x m) about c in the plane of normal n: the cut of the
//! cylinder of radius R through c along cos t n + sin t m. Points at angles drawn over [0, arc).
Cut ellipseCut(std::mt19937 &rng, double R, double tilt, int count, double arc = 2 * M_PI)
{
  Cut cut;
  cut.normal = randomUnit(rng);
  Eigen::Vector3d m = randomUnit(rng);
  m = (m - m.dot(cut.normal) * cut.normal).normalized();
  const Eigen::Vector3d k = cut.normal.cross(m);
  std::uniform_real_distribution<double> position(-0.2, 0.2), angle(0, arc);
  cut.centre = Eigen::Vector3d(position(rng), position(rng), 0.5 + position(rng));
  cut.axis = std::cos(tilt) * cut.normal + std::sin(tilt) * m;
  for (int i = 0; i < count; ++i) {
    const double phi = angle(rng);
    cut.points.push_back(cut.centre + R / std::cos(tilt) * std::cos(phi) * m + R * std::sin(phi) * k);
  }
  return cut;
}

//! Started within 3 deg and 2 mm of the truth, as the prior and the rim circle start the detector's fit.
ProfileAxisInput startNear(const Cut &cut, std::mt19937 &rng, double R)
{
  ProfileAxisInput in;
  in.points = cut.points;
  in.profile.radius = R;
  Eigen::Vector3d off = randomUnit(rng);
  off -= off.dot(cut.axis) * cut.axis;
  in.axis = (cut.axis + std::tan(3 * kDeg) * off.normalized()).normalized();
  Eigen::Vector3d shift = randomUnit(rng);
  shift -= shift.dot(cut.normal) * cut.normal;
  in.centre = cut.centre + 2e-3 * shift.normalized();
  return in;
}

double angleDeg(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

//! The fit's centre put on the cut's plane along the fitted axis (a plain cylinder's centre slides along it).
Eigen::Vector3d onPlane(const ProfileAxisFit &f, const Cut &cut)
{
  return f.centre - cut.normal.dot(f.centre - cut.centre) / cut.normal.dot(f.axis) * f.axis;
}

} // namespace

TEST(ProfileAxis, AnEllipseOfSemiAxesRAndROverCosTIsTheCutOfTheCylinderTiltedT)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> tilts(8, 40), radii(4e-3, 30e-3);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE(trial);
    const double R = radii(rng), tilt = tilts(rng) * kDeg;
    const Cut cut = ellipseCut(rng, R, tilt, 80);
    std::string why;
    const auto fit = fitProfileAxis(startNear(cut, rng, R), why);
    ASSERT_TRUE(fit) << why;
    EXPECT_LT(angleDeg(fit->axis, cut.axis), 1e-5)
        << "tilt " << tilt / kDeg << " iterations " << fit->iterations << " condition " << fit->condition;
    EXPECT_LT((onPlane(*fit, cut) - cut.centre).norm(), 1e-9);
    EXPECT_LT(fit->rms, 1e-10);
    EXPECT_EQ(fit->kept, 80);
  }
}

TEST(ProfileAxis, TheCovarianceIsTheScatterOfTheAxisOverNoisyCuts)
{
  // Points of a 20 mm bore's 15 deg cut with 0.2 mm of noise across the cylinder: the axis's spread over the draws
  // against the covariance each fit gives (its trace, the two directions across the axis).
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 0.2e-3);
  const double R = 10e-3, tilt = 15 * kDeg;
  double predicted = 0, observed = 0;
  const int trials = 300;
  for (int trial = 0; trial < trials; ++trial) {
    Cut cut = ellipseCut(rng, R, tilt, 100);
    for (Eigen::Vector3d &p : cut.points) {
      const Eigen::Vector3d w = p - cut.centre;
      const Eigen::Vector3d radial = (w - w.dot(cut.axis) * cut.axis).normalized();
      p += noise(rng) * radial;
    }
    ProfileAxisInput in = startNear(cut, rng, R);
    in.weights.assign(in.points.size(), 1 / (0.2e-3 * 0.2e-3));
    std::string why;
    const auto fit = fitProfileAxis(in, why);
    ASSERT_TRUE(fit) << why;
    predicted += fit->covariance.bottomRightCorner<3, 3>().trace();
    observed += (fit->axis - cut.axis).squaredNorm();
  }
  const double ratio = observed / predicted;
  std::printf("axis: observed %.3f deg rms, predicted %.3f deg (ratio of variances %.2f)\n",
              std::sqrt(observed / trials) / kDeg, std::sqrt(predicted / trials) / kDeg, ratio);
  // 300 draws of a 2-dof variance: the ratio's sampling spread is about sqrt(2 / 600) = 6%.
  EXPECT_GT(ratio, 0.75);
  EXPECT_LT(ratio, 1.33);
}

TEST(ProfileAxis, ACylinderCutSquareToItsAxisDoesNotDetermineItsTilt)
{
  // At t = 0 the cut is a circle, and a turn of the axis changes every point's distance to it only to second order.
  std::mt19937 rng(3);
  const double R = 10e-3;
  const Cut cut = ellipseCut(rng, R, 0, 80);
  ProfileAxisInput in;
  in.points = cut.points;
  in.profile.radius = R;
  in.axis = cut.axis;
  in.centre = cut.centre;
  std::string why;
  EXPECT_FALSE(fitProfileAxis(in, why));
  EXPECT_NE(why.find("does not determine the axis"), std::string::npos) << why;
}

TEST(ProfileAxis, AChamferedMouthGivesItsCentreAlongTheAxisToo)
{
  // Points on the profile itself, a bore of radius R under a 45 deg chamfer w wide, at depths t along the axis from
  // the mouth centre c: the chamfer fixes where c lies along the axis, which a plain cylinder leaves free.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> depth(-2e-3, 6e-3), angle(0, 2 * M_PI);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    BoreProfile profile;
    profile.radius = 10e-3;
    profile.chamferWidth = profile.chamferDepth = 1e-3;
    const Eigen::Vector3d a = randomUnit(rng), c(0.01, -0.02, 0.5);
    Eigen::Vector3d f1 = (Eigen::Vector3d::UnitX() - a.x() * a).normalized(), f2 = a.cross(f1);
    ProfileAxisInput in;
    in.profile = profile;
    for (int i = 0; i < 120; ++i) {
      const double t = depth(rng), phi = angle(rng);
      in.points.push_back(c + t * a + profile.at(t) * (std::cos(phi) * f1 + std::sin(phi) * f2));
    }
    Eigen::Vector3d off = randomUnit(rng);
    off -= off.dot(a) * a;
    in.axis = (a + std::tan(3 * kDeg) * off.normalized()).normalized();
    in.centre = c + 0.5e-3 * randomUnit(rng);
    std::string why;
    const auto fit = fitProfileAxis(in, why);
    ASSERT_TRUE(fit) << why;
    EXPECT_LT(angleDeg(fit->axis, a), 1e-6);
    EXPECT_LT((fit->centre - c).norm(), 1e-9);
  }
}
