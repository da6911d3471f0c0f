// SPDX-License-Identifier: GPL-2.0-or-later
// The hole-pose filter against ground truth: synthetic detections with a known Gaussian error, a camera that
// moves by an exactly known motion, a hole that is fixed or drifts as the filter's model says.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <visp3/core/vpExponentialMap.h>

#include <p2pvs/loop/ChiSquare.h>
#include <p2pvs/loop/HolePoseFilter.h>
#include "SyntheticDetections.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

constexpr double kFps = 30;

//! The camera looking at the hole (along the world's x) from range metres, shifted and turned by t (s): it comes
//! in from 0.9 m as the servo does, and sways.
vpHomogeneousMatrix approachingCamera(double t, double speed = 1.0)
{
  const double range = 0.9 - 0.3 * (1 - std::exp(-speed * t / 3));
  // The camera's z along the world's x (into the wall), its x along the world's -y, its y along -z.
  const vpHomogeneousMatrix look(0, 0, 0, 0, 0, 0);
  vpRotationMatrix R;
  R[0][0] = 0, R[0][1] = 0, R[0][2] = 1;
  R[1][0] = -1, R[1][1] = 0, R[1][2] = 0;
  R[2][0] = 0, R[2][1] = -1, R[2][2] = 0;
  const vpHomogeneousMatrix base(vpTranslationVector(2.4 - range, 0.15 * std::sin(speed * t), 0.6), R);
  const vpHomogeneousMatrix sway(0.05 * std::sin(1.3 * speed * t), 0.04 * std::cos(0.7 * speed * t), 0,
                                 0.2 * std::sin(0.9 * speed * t), 0.25 * std::sin(1.1 * speed * t),
                                 0.3 * std::cos(0.5 * speed * t));
  return base * sway;
}

//! The truth drifting by the filter's own random walk over dt.
void drift(HoleTruth &truth, DetectionSimulator &sim, const HolePoseFilterSettings &s, double dt)
{
  truth.position += s.positionNoise * std::sqrt(dt) * sim.gauss3();
  const Eigen::Matrix<double, 3, 2> B = orthogonalBasis(truth.axis);
  truth.axis = turned(truth.axis, B * (s.axisNoise * std::sqrt(dt) * Eigen::Vector2d(sim.gauss(), sim.gauss())));
}

struct Band {
  double lo, hi;
};

//! The two-sided 95% band of the mean of n independent chi-square(dof) variables.
Band meanNeesBand(int n, double dof)
{
  return {chiSquareQuantile(0.025, n * dof) / n, chiSquareQuantile(0.975, n * dof) / n};
}

} // namespace

TEST(HolePoseFilterNees, ErrorIsConsistentWithItsCovariance)
{
  // 2000 seeded runs of 3 s at 30 fps, the camera approaching and swaying, the hole drifting as the model says:
  // at every frame, the NEES averaged over the runs must lie in its 95% band, as it does for a right covariance.
  const HolePoseFilterSettings settings;
  constexpr int runs = 2000, frames = 90;
  std::vector<double> sum(frames, 0.0);
  int gated = 0;
  for (int run = 0; run < runs; ++run) {
    DetectionSimulator sim(1000 + run);
    HolePoseFilter filter(settings);
    HoleTruth truth;
    for (int k = 0; k < frames; ++k) {
      const double t = k / kFps;
      if (k > 0)
        drift(truth, sim, settings, 1 / kFps);
      const FilterUpdate u = filter.update(sim.observe(truth, approachingCamera(t), t));
      ASSERT_NE(u.verdict, FilterVerdict::Rejected) << u.reason;
      gated += u.verdict == FilterVerdict::GatedOut;
      sum[k] += estimateNees(filter.estimate(), truth);
    }
  }
  const Band band = meanNeesBand(runs, 5);
  int inBand = 0;
  for (int k = 0; k < frames; ++k)
    inBand += sum[k] / runs >= band.lo && sum[k] / runs <= band.hi;
  std::printf("mean NEES over %d runs (dof 5, 95%% band %.2f .. %.2f): frame 1 %.2f, 10 %.2f, 30 %.2f, 90 %.2f; "
              "%d of %d frames in the band; %d of %d detections gated out\n",
              runs, band.lo, band.hi, sum[0] / runs, sum[9] / runs, sum[29] / runs, sum[89] / runs, inBand, frames,
              gated, runs * frames);
  for (int k : {0, 9, 29, 89}) {
    EXPECT_GE(sum[k] / runs, band.lo) << "frame " << k + 1;
    EXPECT_LE(sum[k] / runs, band.hi) << "frame " << k + 1;
  }
  // The frames are not independent (the same runs), so the share in the band is looser than 95%.
  EXPECT_GE(inBand, 0.8 * frames);
}

TEST(HolePoseFilter, FusionShrinksTheCovarianceAndTheError)
{
  // Fixed hole, no process noise: n detections of equal covariance R give R / n, and the error shrinks with it.
  HolePoseFilterSettings settings;
  settings.positionNoise = settings.axisNoise = 0;
  double sq1 = 0, sqN = 0;
  constexpr int runs = 300, frames = 25;
  for (int run = 0; run < runs; ++run) {
    DetectionSimulator sim(50 + run, 2e-4, 1e-3);
    HolePoseFilter filter(settings);
    const HoleTruth truth;
    for (int k = 0; k < frames; ++k) {
      filter.update(sim.observe(truth, approachingCamera(k / kFps), k / kFps));
      const double e2 = (filter.estimate().position - truth.position).squaredNorm();
      (k == 0 ? sq1 : sqN) += k == 0 || k == frames - 1 ? e2 : 0.0;
    }
  }
  const double ratio = std::sqrt(sqN / sq1);
  std::printf("rms mouth error after 1 frame %.3f mm, after %d frames %.3f mm (ratio %.3f, 1/sqrt(n) = %.3f)\n",
              1e3 * std::sqrt(sq1 / runs), frames, 1e3 * std::sqrt(sqN / runs), ratio, 1 / std::sqrt(25.0));
  // The detections' covariances differ frame to frame, so the fused error beats 1/sqrt(n) of the first's; over 300
  // runs the rms is known to some 5%.
  EXPECT_LT(ratio, 1.15 / std::sqrt(25.0));
}

TEST(HolePoseFilter, GatingRejectsGrossOutliers)
{
  // One frame in ten is a gross outlier (the mouth 10 to 30 mm off in any direction, or the axis 5 to 15 deg off):
  // none may be fused, none restart the estimate (they scatter), and the estimate stays consistent. The hole is
  // fixed, and so is the filter's model of it (no process noise).
  HolePoseFilterSettings settings;
  settings.positionNoise = settings.axisNoise = 0;
  int outliers = 0, outliersFused = 0, restarts = 0, goodGated = 0, good = 0;
  double neesSum = 0;
  constexpr int runs = 50, frames = 300;
  for (int run = 0; run < runs; ++run) {
    DetectionSimulator sim(7000 + run);
    std::uniform_real_distribution<double> uniform(0, 1);
    HolePoseFilter filter(settings);
    const HoleTruth truth;
    for (int k = 0; k < frames; ++k) {
      const double t = k / kFps;
      const vpHomogeneousMatrix wMc = approachingCamera(t);
      HoleObservation o = sim.observe(truth, wMc, t);
      const bool outlier = k > 0 && uniform(sim.rng()) < 0.1;
      if (outlier) {
        HoleTruth wrong = truth;
        if (uniform(sim.rng()) < 0.5) {
          wrong.position += (0.01 + 0.02 * uniform(sim.rng())) * sim.gauss3().normalized();
        } else {
          const Eigen::Vector3d t3 = orthogonalBasis(truth.axis) * Eigen::Vector2d(sim.gauss(), sim.gauss());
          wrong.axis = turned(truth.axis, vpMath::rad(5 + 10 * uniform(sim.rng())) * t3.normalized());
        }
        o = sim.observe(wrong, wMc, t);
      }
      const FilterUpdate u = filter.update(o);
      outliers += outlier;
      outliersFused += outlier && u.verdict == FilterVerdict::Fused;
      restarts += u.verdict == FilterVerdict::Reinitialised;
      good += !outlier && k > 0;
      goodGated += !outlier && k > 0 && u.verdict != FilterVerdict::Fused;
    }
    neesSum += estimateNees(filter.estimate(), truth);
  }
  std::printf("%d gross outliers, %d fused, %d restarts; %d of %d good detections not fused; final mean NEES %.2f\n",
              outliers, outliersFused, restarts, goodGated, good, neesSum / runs);
  EXPECT_GT(outliers, 1000);
  EXPECT_EQ(outliersFused, 0);
  EXPECT_EQ(restarts, 0);
  // The gate loses 1 - 0.999 of the good ones: some 15 of 15 000.
  EXPECT_LT(goodGated, 0.004 * good);
  const Band band = meanNeesBand(runs, 5);
  EXPECT_GE(neesSum / runs, band.lo);
  EXPECT_LE(neesSum / runs, band.hi);
}

TEST(HolePoseFilter, GateLosesItsShareOfGoodDetections)
{
  // With a fixed hole and exact covariances, the share of good detections gated out is 1 - gateProbability.
  HolePoseFilterSettings settings;
  settings.gateProbability = 0.99;
  int gated = 0, n = 0;
  for (int run = 0; run < 40; ++run) {
    DetectionSimulator sim(300 + run);
    HolePoseFilter filter(settings);
    const HoleTruth truth;
    for (int k = 0; k < 500; ++k) {
      const FilterUpdate u = filter.update(sim.observe(truth, approachingCamera(k / kFps), k / kFps));
      if (k > 0) {
        ++n;
        gated += u.verdict == FilterVerdict::GatedOut;
      }
    }
  }
  const double share = static_cast<double>(gated) / n;
  std::printf("gate at 0.99: %d of %d good detections gated out (%.3f%%)\n", gated, n, 100 * share);
  // Binomial(20 000, 0.01): 200 +- 14.
  EXPECT_GT(share, 0.007);
  EXPECT_LT(share, 0.013);
}

TEST(HolePoseFilter, HoleMoved5mmIsFollowedWithinHalfASecond)
{
  // The hole jumps 5 mm in a random direction at t = 2 s; from t = 2.5 s on the estimate must be on the new hole:
  // within a tenth of the move, and within its own covariance (NEES under the 99.9% quantile).
  const HolePoseFilterSettings settings;
  const double nees999 = chiSquareQuantile(0.999, 5);
  double worstAfter = 0, worstNees = 0, latest = 0;
  constexpr int runs = 30;
  for (int run = 0; run < runs; ++run) {
    DetectionSimulator sim(500 + run);
    HolePoseFilter filter(settings);
    HoleTruth truth;
    const Eigen::Vector3d move = 0.005 * sim.gauss3().normalized();
    double followedAt = -1;
    for (int k = 0; k < 4 * kFps; ++k) {
      const double t = k / kFps;
      if (k == 2 * kFps)
        truth.position += move;
      filter.update(sim.observe(truth, approachingCamera(t), t));
      const double error = (filter.estimate().position - truth.position).norm();
      if (t >= 2 && followedAt < 0 && error < 0.0005)
        followedAt = t - 2;
      if (t >= 2.5 - 1e-9) {
        worstAfter = std::max(worstAfter, error);
        worstNees = std::max(worstNees, estimateNees(filter.estimate(), truth));
      }
    }
    latest = std::max(latest, followedAt);
    EXPECT_GE(followedAt, 0) << "run " << run;
  }
  std::printf("5 mm move: on the new hole (< 0.5 mm) at most %.3f s after it; worst error from 0.5 s on %.3f mm, "
              "worst NEES %.1f (99.9%%: %.1f)\n",
              latest, 1e3 * worstAfter, worstNees, nees999);
  EXPECT_LE(latest, 0.5);
  EXPECT_LT(worstAfter, 0.0005);
  EXPECT_LT(worstNees, nees999);
}

TEST(HolePoseFilter, FastCameraWithExactMotionKeepsTheEstimateUnbiased)
{
  // The camera sways ten times faster than the servo moves it (up to 1.5 m/s and some 3 rad/s), with its motion
  // known exactly: the final error, averaged over many runs, must be zero within its standard error, and the NEES
  // in its band. A transform taken the wrong way round (R for R^T) biases both. The hole is fixed, and so is the
  // filter's model of it (no process noise).
  HolePoseFilterSettings settings;
  settings.positionNoise = settings.axisNoise = 0;
  constexpr int runs = 400, frames = 60;
  Eigen::Matrix<double, 5, 1> mean = Eigen::Matrix<double, 5, 1>::Zero(), meanSq = mean;
  double nees = 0;
  for (int run = 0; run < runs; ++run) {
    DetectionSimulator sim(9000 + run);
    HolePoseFilter filter(settings);
    const HoleTruth truth;
    for (int k = 0; k < frames; ++k)
      filter.update(sim.observe(truth, approachingCamera(k / kFps, 10.0), k / kFps));
    const HoleEstimate &e = filter.estimate();
    Eigen::Matrix<double, 5, 1> err;
    err.head<3>() = e.position - truth.position;
    // The estimate's tangent basis differs from run to run: fixed directions orthogonal to the true axis instead.
    const Eigen::Matrix<double, 3, 2> B = orthogonalBasis(truth.axis);
    err.tail<2>() = B.transpose() * (e.axis - truth.axis);
    mean += err / runs;
    meanSq += err.cwiseAbs2() / runs;
    nees += estimateNees(e, truth) / runs;
  }
  const Eigen::Matrix<double, 5, 1> standardError = ((meanSq - mean.cwiseAbs2()) / (runs - 1)).cwiseSqrt();
  std::printf("fast camera: mean final error (um, urad) %.2f %.2f %.2f | %.1f %.1f, standard errors %.2f %.2f %.2f | "
              "%.1f %.1f; mean NEES %.2f\n",
              1e6 * mean(0), 1e6 * mean(1), 1e6 * mean(2), 1e6 * mean(3), 1e6 * mean(4), 1e6 * standardError(0),
              1e6 * standardError(1), 1e6 * standardError(2), 1e6 * standardError(3), 1e6 * standardError(4), nees);
  for (int i = 0; i < 5; ++i)
    EXPECT_LT(std::abs(mean(i)), 3.5 * standardError(i)) << "coordinate " << i;
  const Band band = meanNeesBand(runs, 5);
  EXPECT_GE(nees, band.lo);
  EXPECT_LE(nees, band.hi);
}

TEST(HolePoseFilter, CameraFrameCovarianceIsTheDetectionsAtTheFirstFrame)
{
  DetectionSimulator sim(3);
  HolePoseFilter filter;
  const vpHomogeneousMatrix wMc = approachingCamera(0.7);
  const HoleObservation o = sim.observe(HoleTruth{}, wMc, 0);
  ASSERT_EQ(filter.update(o).verdict, FilterVerdict::Initialised);
  const vpMatrix S = filter.estimate().cameraCovariance(wMc);
  // The mouth's block is the detection's, up to the 1e-12 floor; the axis's is the detection's seen orthogonally to
  // the detected axis (the state's tangent plane).
  const Eigen::Vector3d z(o.cMh[0][2], o.cMh[1][2], o.cMh[2][2]);
  const Eigen::Matrix3d Pi = Eigen::Matrix3d::Identity() - z * z.transpose();
  Eigen::Matrix3d Sa;
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) {
      EXPECT_NEAR(S[r][c], o.covariance[r][c], 2e-12) << r << " " << c;
      EXPECT_NEAR(S[r][c + 3], 0, 1e-20);
      Sa(r, c) = o.covariance[r + 3][c + 3];
    }
  const Eigen::Matrix3d expected = Pi * Sa * Pi;
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      EXPECT_NEAR(S[r + 3][c + 3], expected(r, c), 2e-12) << r << " " << c;
  const vpHomogeneousMatrix cMh = filter.estimate().cMh(wMc);
  for (unsigned r = 0; r < 3; ++r) {
    EXPECT_NEAR(cMh[r][3], o.cMh[r][3], 1e-12);
    EXPECT_NEAR(cMh[r][2], o.cMh[r][2], 1e-12);
  }
}

TEST(HolePoseFilter, BadObservationsAreRejectedAndChangeNothing)
{
  DetectionSimulator sim(4);
  HolePoseFilter filter;
  const HoleTruth truth;
  filter.update(sim.observe(truth, approachingCamera(0), 0));
  const HoleEstimate before = filter.estimate();

  HoleObservation noCovariance = sim.observe(truth, approachingCamera(0.1), 0.1);
  noCovariance.covariance.resize(0, 0);
  EXPECT_EQ(filter.update(noCovariance).verdict, FilterVerdict::Rejected);
  HoleObservation nan = sim.observe(truth, approachingCamera(0.1), 0.1);
  nan.cMh[0][3] = NAN;
  EXPECT_EQ(filter.update(nan).verdict, FilterVerdict::Rejected);
  HoleObservation negative = sim.observe(truth, approachingCamera(0.1), 0.1);
  negative.covariance[0][0] = -1;
  EXPECT_EQ(filter.update(negative).verdict, FilterVerdict::Rejected);
  HoleObservation older = sim.observe(truth, approachingCamera(0.1), -0.1);
  EXPECT_EQ(filter.update(older).verdict, FilterVerdict::Rejected);
  EXPECT_EQ(filter.estimate().position, before.position);
  EXPECT_EQ(filter.estimate().covariance, before.covariance);

  HolePoseFilterSettings bad;
  bad.gateProbability = 1;
  EXPECT_THROW(HolePoseFilter{bad}, std::invalid_argument);
  bad = {};
  bad.positionNoise = NAN;
  EXPECT_THROW(HolePoseFilter{bad}, std::invalid_argument);
}
