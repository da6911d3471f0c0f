// SPDX-License-Identifier: GPL-2.0-or-later
// measurement.filter: fused by default for the d435 camera, none for the ideal one (which has no covariance), and
// its keys checked.
#include <gtest/gtest.h>

#include <random>

#include <visp3/core/vpMath.h>

#include <p2pvs/loop/MeasurementTracker.h>
#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/RigError.h>

using p2pvs::ConfigError;
using p2pvs::ConfigNode;
using p2pvs::MeasurementFilter;

namespace
{

const std::string kMinimal = "servo: {}\nposes: {initial_cMh: [0, 0, 1, 0, 0, 0], desired_cMh: [0, 0, 0.5, 0, 0, 0]}\n";

p2pvs::RunSpec load(const std::string &extra)
{
  return p2pvs::loadServoConfig(ConfigNode::loadString(kMinimal + extra, "filter.yaml")).run;
}

} // namespace

TEST(MeasurementFilterConfig, FusedByDefaultForTheD435NoneForTheIdealCamera)
{
  EXPECT_EQ(load("").measurement.filter, MeasurementFilter::None);
  EXPECT_EQ(load("camera: {type: d435}\n").measurement.filter, MeasurementFilter::Fused);
  EXPECT_EQ(load("camera: {type: d435}\nmeasurement: {filter: none}\n").measurement.filter, MeasurementFilter::None);
  EXPECT_EQ(p2pvs::loadRunSpecFile("config/paper_experiment_full.yaml").measurement.filter, MeasurementFilter::Fused);
  EXPECT_EQ(p2pvs::loadRunSpecFile("config/paper_experiment.yaml").measurement.filter, MeasurementFilter::None);
}

TEST(MeasurementFilterConfig, TheFilterKeysAreRead)
{
  const p2pvs::RunSpec c = load("camera: {type: d435}\nmeasurement: {gate_probability: 0.99, consistency_window: 6,"
                                    " position_noise: 0.0002, axis_noise: 0.1}\n");
  EXPECT_EQ(c.measurement.fusion.gateProbability, 0.99);
  EXPECT_EQ(c.measurement.fusion.consistencyWindow, 6);
  EXPECT_EQ(c.measurement.fusion.positionNoise, 0.0002);
  EXPECT_NEAR(c.measurement.fusion.axisNoise, vpMath::rad(0.1), 1e-15);
}

TEST(MeasurementFilterConfig, BadValuesAreClearErrors)
{
  EXPECT_THROW(load("measurement: {filter: fused}\n"), ConfigError); // the ideal camera has no covariance
  EXPECT_THROW(load("camera: {type: d435}\nmeasurement: {filter: kalman}\n"), ConfigError);
  EXPECT_THROW(load("camera: {type: d435}\nmeasurement: {gate_probability: 1}\n"), ConfigError);
  EXPECT_THROW(load("camera: {type: d435}\nmeasurement: {consistency_window: 1}\n"), ConfigError);
  EXPECT_THROW(load("camera: {type: d435}\nmeasurement: {position_noise: -1}\n"), ConfigError);
}

namespace
{

p2pvs::HoleMeasurement frame(double t, double dx, std::mt19937 &rng, bool withCovariance = true)
{
  std::normal_distribution<double> noise(0.0, 1e-4);
  p2pvs::HoleMeasurement m;
  m.found = true;
  m.stamp = t;
  m.wMc = vpHomogeneousMatrix(0.01 * t, 0, 0, 0, 0.02 * t, 0); // the camera moves; the hole stays
  const vpHomogeneousMatrix wMh(0.1 + dx, 0.05, 0.7, 0, 0, 0);
  m.cMh = m.wMc.inverse() * wMh * vpHomogeneousMatrix(noise(rng), noise(rng), noise(rng), 0, 0, 0);
  if (withCovariance) {
    m.covariance.eye(6);
    m.covariance *= 1e-8;
    for (unsigned i = 3; i < 6; ++i)
      for (unsigned j = 3; j < 6; ++j)
        m.covariance[i][j] = 1e-6 * ((i == j) - m.cMh[i - 3][2] * m.cMh[j - 3][2]);
  }
  return m;
}

} // namespace

TEST(MeasurementTrackerFused, AJumpIsAnOutlierTheEstimateHoldsAndAMoveIsFollowed)
{
  p2pvs::MeasurementSettings s;
  s.filter = MeasurementFilter::Fused;
  p2pvs::MeasurementTracker tracker(s);
  std::mt19937 rng(5);
  double t = 0;
  for (int k = 0; k < 30; ++k, t += 1.0 / 30) {
    const p2pvs::HoleMeasurement m = frame(t, 0, rng);
    const p2pvs::MeasurementTracker::State st = tracker.update(m, m.wMc, t);
    ASSERT_TRUE(st.valid) << st.reason;
    EXPECT_FALSE(st.outlier);
  }
  // 20 mm off: gated out, and the held estimate is still the hole's (age below max_age).
  p2pvs::HoleMeasurement jump = frame(t, 0.02, rng);
  p2pvs::MeasurementTracker::State st = tracker.update(jump, jump.wMc, t);
  EXPECT_TRUE(st.outlier);
  ASSERT_TRUE(st.valid);
  const vpHomogeneousMatrix wMh = jump.wMc * st.cMh;
  EXPECT_NEAR(wMh[0][3], 0.1, 1e-4);
  // The hole really moved: after consistency_window frames that agree, the estimate is on the new place.
  for (int k = 1; k < s.fusion.consistencyWindow; ++k) {
    t += 1.0 / 30;
    jump = frame(t, 0.02, rng);
    st = tracker.update(jump, jump.wMc, t);
  }
  EXPECT_FALSE(st.outlier);
  ASSERT_TRUE(st.valid) << st.reason;
  EXPECT_NEAR((jump.wMc * st.cMh)[0][3], 0.12, 2e-4);
  // A frame without a covariance is no measurement.
  t += 1.0 / 30;
  const p2pvs::HoleMeasurement bare = frame(t, 0.02, rng, false);
  st = tracker.update(bare, bare.wMc, t);
  EXPECT_FALSE(st.valid);
  EXPECT_NE(st.reason.find("rejected by the filter"), std::string::npos) << st.reason;
}

TEST(MeasurementFilterConfig, ARunSpecAskingToFuseTheIdealCamerasMeasurementsIsRefusedByTheRig)
{
  p2pvs::RunSpec c = load(""); // the ideal camera
  c.measurement.filter = MeasurementFilter::Fused;
  EXPECT_THROW(p2pvs::makeRig(c), p2pvs::RigError);
  c.measurement.filter = MeasurementFilter::None;
  EXPECT_NO_THROW(p2pvs::makeRig(c));
}
