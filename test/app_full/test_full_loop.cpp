// SPDX-License-Identifier: GPL-2.0-or-later
// docs/targets.md#whole-chain: the loop with the rendered D435 and the PCL detector: convergence on the true poses, the
// hole hidden by an occluder for a second and for good, and a pose outlier injected into the detector's output.
#include <gtest/gtest.h>

#include <cmath>

#include <visp3/core/vpMath.h>

#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/ServoLoop.h>
#include "support/ErrorShape.h"

namespace
{

double norm3(const vpColVector &v, unsigned int f)
{
  return std::hypot(v[f], v[f + 1], v[f + 2]);
}

struct FullRun {
  p2pvs::ServoSummary summary;
  std::vector<p2pvs::CycleRecord> cycles;
};

FullRun run(const p2pvs::RunSpec &c, p2pvs::HoleSensor &sensor)
{
  p2pvs::Rig rig = p2pvs::makeRig(c);
  p2pvs::ServoLoop loop(c, *rig.robot, sensor);
  FullRun r;
  r.summary = loop.run([&r](const p2pvs::CycleRecord &rec) { r.cycles.push_back(rec); });
  return r;
}

std::unique_ptr<p2pvs::D435HoleSensor> d435(const p2pvs::RunSpec &c)
{
  const p2pvs::D435CameraSpec &d = *p2pvs::d435Of(c);
  auto s = std::make_unique<p2pvs::D435HoleSensor>(c.scene, d.d435, d.fps, p2pvs::servoDetectorParams(c, d),
                                                    d.boreCheckEvery);
  s->setRefineWholeFrame(c.measurement.filter == p2pvs::MeasurementFilter::Fused); // as makeRig
  return s;
}

// A board 0.25 m in front of the hole's mouth (on the camera's side), there only within [from, until).
std::function<std::vector<p2pvs::Primitive>(double)> occluder(const vpHomogeneousMatrix &wMh, double from, double until)
{
  return [wMh, from, until](double t) {
    std::vector<p2pvs::Primitive> p;
    if (t >= from && t < until) {
      p2pvs::Primitive board;
      board.wMp = wMh * vpHomogeneousMatrix(0, 0, -0.25, 0, 0, 0);
      board.sizeX = board.sizeY = 0.3;
      board.sizeZ = 0.01;
      board.name = "occluder";
      p.push_back(board);
    }
    return p;
  };
}

// The paper's experiment with the acceleration policy: the same chain, converged in about 9 s instead of 34.
p2pvs::RunSpec fastConfig(double duration)
{
  p2pvs::RunSpec c = p2pvs::loadRunSpecFile("config/paper_experiment_full.yaml");
  c.policy = p2pvs::AccelerationPolicySpec{};
  c.duration = duration;
  c.tolerance = 1e-3;
  return c;
}

void expectCommandsWithinCaps(const p2pvs::ServoSummary &s, const p2pvs::RunSpec &c)
{
  EXPECT_LE(s.maxVNorm, c.vMax * (1 + 1e-12));
  EXPECT_LE(s.maxWNorm, c.wMax * (1 + 1e-12));
}

} // namespace

TEST(FullLoop, ThePapersExperimentConvergesOnTheTruePoses)
{
  const p2pvs::RunSpec c = p2pvs::loadRunSpecFile("config/paper_experiment_full.yaml");
  ASSERT_TRUE(std::holds_alternative<p2pvs::Kr120Spec>(c.robot));
  ASSERT_TRUE(p2pvs::d435Of(c));
  auto sensor = d435(c);
  const FullRun r = run(c, *sensor);
  EXPECT_EQ(r.summary.status, "ok");
  EXPECT_EQ(r.summary.cyclesWithoutMeasurement, 0u);
  EXPECT_NEAR(sensor->frames(), c.duration * p2pvs::d435Of(c)->fps + 1, 1.0);
  // docs/targets.md#whole-chain: the bounds on the true alignment, from the simulator's poses.
  EXPECT_LE(r.summary.finalLateralMm, 2.0);
  EXPECT_LE(r.summary.finalAxisDeg, 0.5);
  EXPECT_LE(r.summary.finalDepthMm, 2.0);
  EXPECT_TRUE(r.summary.tConvergedAt[1].second) << "the true max|e| never stayed under 1 mm";
  expectCommandsWithinCaps(r.summary, c);
}

TEST(FullLoop, HiddenForASecondTheToolStopsNeverMovesOnAStaleMeasurementResumesAndConverges)
{
  const p2pvs::RunSpec c = fastConfig(16.0);
  auto sensor = d435(c);
  const double from = c.startDelay + 3.0, until = from + 1.0;
  sensor->setMovingPrimitives(occluder(c.wMh, from, until));
  const FullRun r = run(c, *sensor);
  double lostAt = -1, foundAgain = -1;
  for (size_t k = 1; k < r.cycles.size(); ++k) {
    const p2pvs::CycleRecord &rec = r.cycles[k];
    if (rec.lost && lostAt < 0)
      lostAt = rec.t;
    if (lostAt >= 0 && foundAgain < 0 && !rec.lost)
      foundAgain = rec.t;
    if (rec.lost) {
      EXPECT_FALSE(rec.detected);
      // Only the ramp down of the last command: never faster than the cycle before.
      EXPECT_LE(norm3(rec.toolTwist, 0), norm3(r.cycles[k - 1].toolTwist, 0) + 1e-15);
      if (rec.t >= lostAt + c.measurement.stopTime - 1e-9) {
        EXPECT_EQ(rec.toolTwist.frobeniusNorm(), 0.0) << rec.t;
      }
    }
  }
  // Lost at the first frame with the board in view, found at the first frame after it is gone.
  const double framePeriod = 1.0 / p2pvs::d435Of(c)->fps;
  EXPECT_NEAR(lostAt, from, framePeriod + c.tau);
  EXPECT_NEAR(foundAgain, until, framePeriod + c.tau);
  // At rest within the stop time plus the KR120's own braking (its measured speed follows the command).
  for (const auto &rec : r.cycles)
    if (rec.t > lostAt + c.measurement.stopTime + 0.2 && rec.t < foundAgain) {
      EXPECT_LT(norm3(rec.measuredTwist, 0), 1e-3) << rec.t;
    }
  EXPECT_EQ(r.summary.status, "ok");
  EXPECT_TRUE(r.summary.converged) << r.summary.finalErrorMax;
  EXPECT_LE(r.summary.finalLateralMm, 2.0);
  expectCommandsWithinCaps(r.summary, c);
}

TEST(FullLoop, HiddenForGoodTheRunEndsLostWithTheRobotAtRest)
{
  p2pvs::RunSpec c = fastConfig(20.0);
  c.measurement.timeout = 1.0;
  auto sensor = d435(c);
  sensor->setMovingPrimitives(occluder(c.wMh, c.startDelay + 2.0, 1e9));
  const FullRun r = run(c, *sensor);
  EXPECT_EQ(r.summary.status, "lost");
  ASSERT_FALSE(r.cycles.empty());
  EXPECT_NEAR(r.cycles.back().t, c.startDelay + 2.0 + c.measurement.timeout, 2.0 / p2pvs::d435Of(c)->fps);
  EXPECT_EQ(r.cycles.back().toolTwist.frobeniusNorm(), 0.0);
  EXPECT_LT(norm3(r.cycles.back().measuredTwist, 0), 1e-3);
}

//! The D435 chain with one detection displaced by 10 cm at a given time, as a bad detection would be.
class OutlierInjector : public p2pvs::HoleSensor
{
public:
  OutlierInjector(p2pvs::HoleSensor &inner, double at) : m_inner(inner), m_at(at) {}
  p2pvs::HoleMeasurement measure(const vpHomogeneousMatrix &wMc, double t) override
  {
    p2pvs::HoleMeasurement m = m_inner.measure(wMc, t);
    if (m.found && m.stamp >= m_at && (m_injectedStamp < 0 || m.stamp == m_injectedStamp)) {
      m_injectedStamp = m.stamp;
      m.cMh = vpHomogeneousMatrix(0.1, 0, 0, 0, 0, 0) * m.cMh;
    }
    return m;
  }
  std::string name() const override { return "outlier"; }

private:
  p2pvs::HoleSensor &m_inner;
  double m_at, m_injectedStamp = -1;
};

TEST(FullLoop, AnInjectedPoseOutlierIsRejectedWithNoJumpInTheCommand)
{
  const p2pvs::RunSpec c = fastConfig(8.0);
  auto cleanSensor = d435(c), spikedSensor = d435(c);
  OutlierInjector spiked(*spikedSensor, c.startDelay + 1.0);
  const FullRun clean = run(c, *cleanSensor), bad = run(c, spiked);
  EXPECT_EQ(bad.summary.outliers, 1u);
  EXPECT_EQ(clean.summary.outliers, 0u);
  ASSERT_EQ(clean.cycles.size(), bad.cycles.size());
  double worst = 0;
  for (size_t k = 0; k < clean.cycles.size(); ++k)
    worst = std::max(worst, norm3(clean.cycles[k].toolTwist - bad.cycles[k].toolTwist, 0));
  // One frame held instead of a fresh one: sub-millimetre noise, against 10 cm had it been used.
  EXPECT_LT(worst, 0.002) << "m/s";
}

// docs/targets.md#acceleration-policy on the whole chain: the acceleration policy with the KR120, with the ideal camera
// and with the D435 at 30 fps, converges without oscillation (at most 2 sign changes of any error component after its
// first zero).
TEST(FullLoop, TheAccelerationPolicyConvergesWithoutOscillationOnTheKr120WithBothCameras)
{
  const p2pvs::RunSpec withD435 = fastConfig(16.0);
  for (const std::string camera : {"ideal", "d435"}) {
    p2pvs::RunSpec c = withD435;
    if (camera == "ideal") {
      c.camera = p2pvs::IdealCameraSpec{};
      c.measurement.filter = p2pvs::MeasurementFilter::None; // its measurements have no covariance to fuse by
    }
    p2pvs::Rig rig = p2pvs::makeRig(c);
    p2pvs::ServoLoop loop(c, *rig.robot, *rig.sensor);
    // The D435's pose noise (0.1 to 0.2 mm here) is no oscillation: a dead band of 0.5 mm for it, 10 um without.
    p2pvs::test::ErrorShape shape(camera == "d435" ? 5e-4 : 1e-5);
    const p2pvs::ServoSummary s = loop.run([&shape](const p2pvs::CycleRecord &r) {
      if (r.servoActive)
        shape.add(r.eTrue);
    });
    EXPECT_TRUE(s.converged) << camera << ": " << s.finalErrorMax;
    EXPECT_LE(shape.maxSignChanges(), 2) << camera;
    const p2pvs::AccelerationPolicySpec &a = std::get<p2pvs::AccelerationPolicySpec>(c.policy);
    EXPECT_LE(s.maxAccNorm, a.aMax * (1 + 1e-9)) << camera;
    EXPECT_LE(s.maxAngAccNorm, a.alphaMax * (1 + 1e-9)) << camera;
    expectCommandsWithinCaps(s, c);
  }
}
