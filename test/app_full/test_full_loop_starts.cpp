// SPDX-License-Identifier: GPL-2.0-or-later
// The whole chain with the fused measurement filter (the d435 default) and the acceleration policy: from drawn
// visible starts, the true error falls under 1 mm and 0.1 mm within a few tenths over the time-optimal bound the
// tool's speed and acceleration caps set; a hole that moves mid-run is followed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>

#include "support/ChainTiming.h"
#include <p2pvs/config/SceneConfig.h>
#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Campaign.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/ServoLoop.h>

using p2pvs::test::convergedAt;
using p2pvs::test::timeOptimalBound;

namespace
{

/*!
  The most clean frames a gate at probability p may shut out of n without its covariance being wrong: the smallest
  k with P(Binomial(n, 1 - p) > k) < 1e-3. A gate at the 0.999 quantile loses one honest frame in a thousand by
  design, so "none lost" over a run's few hundred frames would ask for a covariance too wide, against the NEES tests.
*/
unsigned int cleanFramesAGateMayLose(int n, double p)
{
  const double q = 1 - p;
  double term = std::pow(p, n), below = term; // P(X = 0)
  unsigned int k = 0;
  while (1 - below >= 1e-3 && k < static_cast<unsigned int>(n)) {
    term *= (n - k) / (k + 1.0) * q / p;
    below += term;
    ++k;
  }
  return k;
}

//! The cap of cleanFramesAGateMayLose for the frames the run's D435 took.
unsigned int cleanFramesAGateMayLose(const p2pvs::Rig &rig, const p2pvs::RunSpec &c)
{
  return cleanFramesAGateMayLose(rig.sensorCounters().frames, c.measurement.fusion.gateProbability);
}

p2pvs::RunSpec accelerationOnTheWholeChain()
{
  p2pvs::RunSpec c = p2pvs::loadRunSpecFile("config/paper_experiment_full.yaml");
  c.policy = p2pvs::AccelerationPolicySpec{};
  return c;
}

} // namespace

TEST(FullLoopStarts, FromDrawnVisibleStartsTheFusedChainIsWithinItsBoundsOfTheTimeOptimalOne)
{
  const p2pvs::ServoConfigFile file = p2pvs::loadServoConfigFile("config/paper_experiment_full.yaml");
  ASSERT_EQ(file.run.measurement.filter, p2pvs::MeasurementFilter::Fused);
  ASSERT_EQ(file.campaign.region, p2pvs::CampaignRegion::Visible);
  for (int index : {0, 1, 2}) {
    p2pvs::RunSpec c = accelerationOnTheWholeChain();
    c.seed = file.campaign.seed + static_cast<unsigned int>(index);
    c.initialCMh = p2pvs::holePoseFromViewpoint(p2pvs::drawStart(file.campaign, index));
    const double bound1mm = timeOptimalBound(c, 1e-3), bound01mm = timeOptimalBound(c, 1e-4);
    // Long enough to see 0.1 mm held for a few seconds after 1.5x its bound.
    c.duration = c.startDelay + 1.5 * bound01mm + 3.0;
    c.tolerance = 1e-4;
    p2pvs::Rig rig = p2pvs::makeRig(c);
    p2pvs::ServoLoop loop(c, *rig.robot, *rig.sensor);
    const p2pvs::ServoSummary s = loop.run();
    EXPECT_EQ(s.status, "ok") << "start " << index;
    EXPECT_EQ(s.cyclesWithoutMeasurement, 0u) << "start " << index;
    EXPECT_LE(s.outliers, cleanFramesAGateMayLose(rig, c)) << "start " << index << ": clean frames gated out";
    const std::optional<double> t1 = convergedAt(s, 1e-3), t01 = convergedAt(s, 1e-4);
    ASSERT_TRUE(t1 && t01) << "start " << index << ": final max|e| " << s.finalErrorMax;
    EXPECT_LE(*t1, 1.2 * bound1mm) << "start " << index << ", bound " << bound1mm << " s";
    EXPECT_LE(*t01, 1.5 * bound01mm) << "start " << index << ", bound " << bound01mm << " s";
  }
}

TEST(FullLoopStarts, ThePapersStartReachesATenthOfAMillimetreWithinOnePointFiveTimesTheBound)
{
  p2pvs::RunSpec c = accelerationOnTheWholeChain();
  const double bound = timeOptimalBound(c, 1e-3);
  // The tool's travel from the paper's start: 0.3935 m at 50 mm/s after the 1 m/s^2 ramp, 7.90 s to 1 mm.
  EXPECT_NEAR(bound, 7.90, 0.01);
  c.duration = c.startDelay + 14.0;
  p2pvs::Rig rig = p2pvs::makeRig(c);
  p2pvs::ServoLoop loop(c, *rig.robot, *rig.sensor);
  const p2pvs::ServoSummary s = loop.run();
  const std::optional<double> t01 = convergedAt(s, 1e-4);
  ASSERT_TRUE(t01) << s.finalErrorMax;
  EXPECT_LE(*t01, 1.5 * bound);
  EXPECT_EQ(s.cyclesWithoutMeasurement, 0u);
  EXPECT_LE(s.outliers, cleanFramesAGateMayLose(rig, c));
}

TEST(FullLoopStarts, AtRestTheTrueAlignmentStaysWithinFiveHundredthsOfAMillimetreAndAHundredthOfADegree)
{
  // The bounds asked of the whole chain at rest (docs/targets.md): 0.05 mm lateral and 0.01 deg on the axis, held
  // in every cycle of the last 5 s of a run that has rested at the goal for about 10 s, on several noise seeds.
  for (unsigned int seed : {1u, 2u, 3u, 4u, 5u}) {
    p2pvs::RunSpec c = accelerationOnTheWholeChain();
    c.seed = seed;
    c.duration = c.startDelay + 20.0;
    p2pvs::Rig rig = p2pvs::makeRig(c);
    p2pvs::ServoLoop loop(c, *rig.robot, *rig.sensor);
    double lateral = 0, axis = 0;
    const p2pvs::ServoSummary s = loop.run([&](const p2pvs::CycleRecord &r) {
      if (r.t < c.duration - 5.0)
        return;
      const p2pvs::Alignment a = p2pvs::alignmentError(rig.robot->wMt(), c.wMh, c);
      lateral = std::max(lateral, a.lateral);
      axis = std::max(axis, a.axis);
    });
    ASSERT_EQ(s.status, "ok") << "seed " << seed;
    EXPECT_LE(lateral, 0.05e-3) << "seed " << seed;
    EXPECT_LE(vpMath::deg(axis), 0.01) << "seed " << seed;
    std::cout << "seed " << seed << ": over the last 5 s, lateral <= " << lateral * 1e3 << " mm, axis <= "
              << vpMath::deg(axis) << " deg\n";
  }
}

namespace
{

//! The D435 chain whose detections, from a given time on, see the hole moved by `shift` in the world.
class MovedHole : public p2pvs::HoleSensor
{
public:
  MovedHole(p2pvs::HoleSensor &inner, double at, const vpHomogeneousMatrix &shift)
      : m_inner(inner), m_at(at), m_shift(shift)
  {
  }
  p2pvs::HoleMeasurement measure(const vpHomogeneousMatrix &wMc, double t) override
  {
    p2pvs::HoleMeasurement m = m_inner.measure(wMc, t);
    if (m.found && m.stamp >= m_at)
      m.cMh = m.wMc.inverse() * m_shift * m.wMc * m.cMh;
    return m;
  }
  std::string name() const override { return "moved"; }

private:
  p2pvs::HoleSensor &m_inner;
  double m_at;
  vpHomogeneousMatrix m_shift;
};

} // namespace

TEST(FullLoopStarts, AHoleMovedFiveMillimetresMidRunIsFollowedWithinHalfASecond)
{
  p2pvs::RunSpec c = accelerationOnTheWholeChain();
  c.duration = c.startDelay + 14.0;
  const double movedAt = c.startDelay + 10.0;            // converged by then (8.4 s after the start)
  const vpHomogeneousMatrix shift(0, 0.005, 0, 0, 0, 0); // 5 mm along the wall (y_w)
  p2pvs::Rig rig = p2pvs::makeRig(c);
  MovedHole sensor(*rig.sensor, movedAt, shift);
  p2pvs::ServoLoop loop(c, *rig.robot, sensor);
  loop.setHoleTrajectory([&](double t) { return t >= movedAt ? shift * c.wMh : c.wMh; });
  double worstAfter = 0;
  int lostAfter = 0;
  const p2pvs::ServoSummary s = loop.run([&](const p2pvs::CycleRecord &r) {
    if (r.t >= movedAt + 0.5) {
      // The estimate is on the moved hole: its error a tenth of the move at most (the detector's is 0.1 mm).
      const double e = (r.cMhMeasured.getTranslationVector() - r.cMhTrue.getTranslationVector()).frobeniusNorm();
      worstAfter = std::max(worstAfter, e);
    }
    lostAfter += r.t >= movedAt && !r.detected;
  });
  EXPECT_LT(worstAfter, 5e-4);
  // The gated-out frames hold the estimate from before for at most the consistency window.
  EXPECT_LE(lostAfter, 30);
  EXPECT_EQ(s.status, "ok");
  EXPECT_LT(s.finalErrorMax, 1e-3) << "the servo did not follow the hole";
}

TEST(FullLoopStarts, OnATiltedBoreTheServosAxisNeverFallsBackToTheWallsNormal)
{
  for (double tilt : {6.0, 12.0}) {
    p2pvs::RunSpec c = accelerationOnTheWholeChain();
    c.duration = c.startDelay + 12.0;
    c.scene = p2pvs::loadScene(
        p2pvs::ConfigNode::loadString("floor: {below_hole: 0.6}\nhole: {tilt: [" + std::to_string(tilt) + ", 0]}",
                                      "tilted-scene"),
        c.wMh);
    // The wall's normal in the hole's frame: the hole is the wall turned by the tilt about x.
    const vpColVector normalInHole = {0.0, std::sin(vpMath::rad(tilt)), std::cos(vpMath::rad(tilt))};
    p2pvs::Rig rig = p2pvs::makeRig(c);
    p2pvs::ServoLoop loop(c, *rig.robot, *rig.sensor);
    double nearestNormal = 180, worstLate = 0;
    const p2pvs::ServoSummary s = loop.run([&](const p2pvs::CycleRecord &r) {
      if (!r.servoActive || !r.detected)
        return;
      const vpColVector used = r.cMhMeasured.getRotationMatrix().getCol(2);
      const vpColVector normal = r.cMhTrue.getRotationMatrix() * normalInHole;
      const vpColVector truth = r.cMhTrue.getRotationMatrix().getCol(2);
      nearestNormal =
          std::min(nearestNormal, vpMath::deg(std::acos(std::min(1.0, vpColVector::dotProd(used, normal)))));
      if (r.t > c.startDelay + 5.0)
        worstLate = std::max(worstLate, vpMath::deg(std::acos(std::min(1.0, vpColVector::dotProd(used, truth)))));
    });
    // Never nearer the normal than half the tilt: the axis held is the bore's, within its fit's tenths of a degree.
    EXPECT_GT(nearestNormal, 0.5 * tilt) << tilt << " deg";
    EXPECT_LT(worstLate, 0.5) << tilt << " deg";
    EXPECT_LE(s.finalAxisDeg, 0.2) << tilt << " deg";
    EXPECT_EQ(s.status, "ok");
  }
}

TEST(FullLoopStarts, TheFirstFramesDetectionIsWithinItsCovarianceOnceRefinedInItsWindow)
{
  const p2pvs::RunSpec c = accelerationOnTheWholeChain();
  const p2pvs::D435CameraSpec &d = *p2pvs::d435Of(c);
  const vpHomogeneousMatrix wMc = c.wMh * c.initialCMh.inverse();
  for (unsigned int seed : {1u, 2u, 3u, 4u}) {
    p2pvs::D435Config d435 = d.d435;
    d435.settings.seed = seed;
    double along[2] = {0, 0}, sigma[2] = {0, 0};
    for (int refine = 0; refine < 2; ++refine) {
      p2pvs::D435HoleSensor sensor(c.scene, d435, d.fps, p2pvs::servoDetectorParams(c, d), d.boreCheckEvery);
      sensor.setRefineWholeFrame(refine == 1);
      const p2pvs::HoleMeasurement m = sensor.measure(wMc, 0.0);
      ASSERT_TRUE(m.found) << m.reason;
      // The mouth's error along the wall's normal (the hole's z), against the covariance's spread that way.
      const vpColVector n = c.initialCMh.getRotationMatrix().getCol(2);
      const vpColVector e =
          vpColVector(m.cMh.getTranslationVector()) - vpColVector(c.initialCMh.getTranslationVector());
      double variance = 0;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          variance += n[i] * m.covariance[i][j] * n[j];
      along[refine] = vpColVector::dotProd(e, n);
      sigma[refine] = std::sqrt(variance);
    }
    std::cout << "seed " << seed << ": refined " << along[1] * 1e3 << " mm (sigma " << sigma[1] * 1e3
              << "), whole frame " << along[0] * 1e3 << " mm (sigma " << sigma[0] * 1e3 << ")\n";
    EXPECT_LT(std::abs(along[1]), 3 * sigma[1])
        << "seed " << seed << ": refined " << along[1] * 1e3 << " mm, sigma " << sigma[1] * 1e3 << " mm; whole frame "
        << along[0] * 1e3 << " mm, sigma " << sigma[0] * 1e3 << " mm";
  }
}
