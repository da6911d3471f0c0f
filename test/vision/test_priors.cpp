// SPDX-License-Identifier: GPL-2.0-or-later
// The right hole among several (docs/detector.md#the-right-hole): the gates of HolePriors on their own, and the
// detector told the holes of the analytic flange and plate from a believed part pose that is off from the truth.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <visp3/core/vpMath.h>

#include <p2pvs/vision/HoleDetector.h>

#include "TargetChoice.h"
#include "support/PartLayouts.h"
#include "support/SyntheticDepth.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

HolePrior priorAt(double x, double y, double z, double diameter, double bound)
{
  HolePrior p;
  p.cMh = vpHomogeneousMatrix(x, y, z, 0, 0, 0);
  p.diameter = diameter;
  p.centreBound = bound;
  return p;
}

GateCandidate candidateAt(double x, double y, double z, double diameter, double sigma)
{
  GateCandidate c;
  c.centre = Eigen::Vector3d(x, y, z);
  c.covariance = sigma * sigma * Eigen::Matrix3d::Identity();
  c.diameter = diameter;
  c.diameterSigma = 0.1e-3;
  return c;
}

} // namespace

TEST(HolePriorsGates, TheBoundIsHardAndTheCovarianceWeighsWhatLiesBeyondIt)
{
  const HolePrior p = priorAt(0, 0, 0.5, 0.018, 0.01);
  HolePriors priors;
  // Anywhere inside the bound: distance 0.
  EXPECT_EQ(positionGateDistance(candidateAt(0.009, 0, 0.5, 0.018, 1e-3), p, 0), 0.0);
  // 2 std beyond it along x: 4; the floor adds to the covariance.
  EXPECT_NEAR(positionGateDistance(candidateAt(0.012, 0, 0.5, 0.018, 1e-3), p, 0), 4.0, 1e-9);
  EXPECT_NEAR(positionGateDistance(candidateAt(0, 0.012, 0.5, 0.018, 1e-3), p, 1e-3), 2.0, 1e-9);
  // The gate's edge at sqrt(16.27) std beyond the bound.
  const double edge = 0.01 + std::sqrt(priors.positionGate) * 1e-3;
  EXPECT_TRUE(fitsGate(candidateAt(edge - 1e-6, 0, 0.5, 0.018, 1e-3), p, priors, 0));
  EXPECT_FALSE(fitsGate(candidateAt(edge + 1e-6, 0, 0.5, 0.018, 1e-3), p, priors, 0));
  // The diameter: 3.29 std of the measured (0.1 mm) and declared (0.05 mm) diameters combined.
  const double sd = std::hypot(0.1e-3, priors.diameterSigma);
  EXPECT_TRUE(fitsGate(candidateAt(0, 0, 0.5, 0.018 + 3.2 * sd, 1e-3), p, priors, 0));
  EXPECT_FALSE(fitsGate(candidateAt(0, 0, 0.5, 0.018 + 3.4 * sd, 1e-3), p, priors, 0));
}

TEST(HolePriorsGates, OneOpeningInTheTargetsGateAndNoOtherIsTheTarget)
{
  HolePriors priors;
  priors.holes = {priorAt(0, 0, 0.5, 0.016, 0.01), priorAt(0.026, 0, 0.5, 0.016, 0.01),
                  priorAt(-0.015, 0, 0.5, 0.020, 0.01)};
  priors.target = 0;
  // The target 8 mm off its prediction, the neighbour 8 mm off its own, a 20 mm hole 7 mm off its own and 8 mm off
  // the target's.
  const std::vector<GateCandidate> seen = {candidateAt(0.034, 0, 0.5, 0.016, 2e-4),
                                           candidateAt(0.008, 0, 0.5, 0.016, 2e-4),
                                           candidateAt(-0.008, 0, 0.5, 0.020, 2e-4)};
  const TargetChoice t = chooseTarget(seen, priors, 0);
  ASSERT_TRUE(t.chosen) << t.why;
  EXPECT_EQ(*t.chosen, 1u);
  ASSERT_EQ(t.openings.size(), 3u);
  EXPECT_TRUE(t.openings[1].inTargetGate);
  EXPECT_FALSE(t.openings[0].inTargetGate);
  EXPECT_EQ(t.openings[0].otherGates, 1);
  // The 20 mm hole is in the target's gate by position but not by diameter.
  EXPECT_FALSE(t.openings[2].inTargetGate);
  EXPECT_EQ(t.openings[2].otherGates, 1);
}

TEST(HolePriorsGates, TwoOpeningsInTheGateOrOneThatFitsANeighboursAreAmbiguous)
{
  HolePriors priors;
  priors.holes = {priorAt(0, 0, 0.5, 0.018, 0.02), priorAt(0.03, 0, 0.5, 0.018, 0.02)};
  // Both openings within 20 mm of the target's prediction.
  TargetChoice t =
      chooseTarget({candidateAt(0.015, 0, 0.5, 0.018, 2e-4), candidateAt(-0.015, 0, 0.5, 0.018, 2e-4)}, priors, 0);
  EXPECT_FALSE(t.chosen);
  EXPECT_EQ(t.failure, HoleDetectionFailure::Ambiguous) << t.why;
  // One opening, between both predictions: it could be either hole.
  t = chooseTarget({candidateAt(0.015, 0, 0.5, 0.018, 2e-4)}, priors, 0);
  EXPECT_FALSE(t.chosen);
  EXPECT_EQ(t.failure, HoleDetectionFailure::Ambiguous) << t.why;
  // Only the neighbour, clear of the target's gate: not the target, never returned as it.
  t = chooseTarget({candidateAt(0.045, 0, 0.5, 0.018, 2e-4)}, priors, 0);
  EXPECT_FALSE(t.chosen);
  EXPECT_EQ(t.failure, HoleDetectionFailure::NotInGate) << t.why;
  // Priors that make no sense are refused.
  priors.target = 2;
  EXPECT_FALSE(checkPriors(priors).empty());
}

namespace
{

SyntheticScene sceneOf(const std::vector<LayoutHole> &layout)
{
  SyntheticScene s;
  for (const LayoutHole &h : layout) {
    SyntheticHole hole;
    hole.centre = Eigen::Vector3d(h.u, h.v, 0);
    hole.radius = 0.5 * h.diameter;
    hole.depth = 0.05;
    s.holes.push_back(hole);
  }
  return s;
}

enum class Verdict { Right, Wrong, Ambiguous, NotFound };

struct Outcome {
  Verdict verdict = Verdict::NotFound;
  double centreMm = 0, axisDeg = 0;
  std::string reason;
  std::size_t target = 0;
};

/*!
  The target of a layout seen from hMc (the camera in the target's frame), with the part believed off its true pose
  by `error` in the face's plane and the fixture's tolerance told as `bound`: right or wrong by the truth (the hole
  whose mouth is nearest the detected one).
*/
Outcome detectTarget(const std::vector<LayoutHole> &layout, std::size_t target, const vpHomogeneousMatrix &hMc,
                     const vpColVector &error, double bound, std::uint32_t seed)
{
  const SyntheticScene scene = sceneOf(layout);
  const vpHomogeneousMatrix wMc = holePose(scene.holes[target]) * hMc;
  const CameraIntrinsics K;
  SensorEffects effects;
  effects.seed = seed;
  const auto depth = renderDepth(scene, wMc, K, effects);
  HoleDetectorParams params;
  params.priors = layoutPriors(layout, target, vpHomogeneousMatrix(),
                               vpHomogeneousMatrix(error[0], error[1], 0, 0, 0, 0), wMc, bound, 0);
  HoleDetector detector(params);
  const HoleDetection d = detector.detect(depth, K);
  Outcome o;
  o.reason = d.reason;
  o.target = target;
  if (std::getenv("P2PVS_PRIORS_DEBUG"))
    for (const HoleOpening &h : d.openings)
      std::printf("  target %zu opening (%.4f %.4f %.4f) d %.3f mm +- %.3f in %d others %d; %s\n", target, h.centre[0],
                  h.centre[1], h.centre[2], h.diameter * 1000, h.diameterSigma * 1000, h.inTargetGate, h.otherGates,
                  d.reason.c_str());
  if (!d.found) {
    o.verdict = d.failure == HoleDetectionFailure::Ambiguous ? Verdict::Ambiguous : Verdict::NotFound;
    return o;
  }
  const vpHomogeneousMatrix wMh = wMc * d.cMh;
  o.verdict = nearestHole(layout, wMh[0][3], wMh[1][3]) == target ? Verdict::Right : Verdict::Wrong;
  poseErrors(d.cMh, wMc.inverse() * holePose(scene.holes[target]), o.centreMm, o.axisDeg);
  o.centreMm *= 1000;
  return o;
}

//! Runs every hole of the layout from two views with the part off by `fraction` of each target's nearest neighbour
//! distance, in a drawn direction (or towards that neighbour), the tolerance told as that much.
std::vector<Outcome> sweep(const std::vector<LayoutHole> &layout, double fraction, bool towardsNeighbour)
{
  std::vector<Outcome> out;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const vpHomogeneousMatrix views[] = {scanPose(0.45, 0, 0, 0), scanPose(0.55, 0, 15, -10)};
  for (std::size_t target = 0; target < layout.size(); ++target)
    for (const vpHomogeneousMatrix &hMc : views) {
      const double D = nearestNeighbour(layout, target);
      double a = angle(rng);
      if (towardsNeighbour) {
        double best = INFINITY;
        for (std::size_t j = 0; j < layout.size(); ++j) {
          const double dj = std::hypot(layout[j].u - layout[target].u, layout[j].v - layout[target].v);
          if (j != target && dj < best) {
            best = dj;
            // The believed part is shifted towards the neighbour: its predicted target lies near the neighbour.
            a = std::atan2(layout[j].v - layout[target].v, layout[j].u - layout[target].u);
          }
        }
      }
      const vpColVector error{fraction * D * std::cos(a), fraction * D * std::sin(a)};
      out.push_back(detectTarget(layout, target, hMc, error, fraction * D, static_cast<std::uint32_t>(out.size() + 1)));
    }
  return out;
}

void expectRight(const std::vector<Outcome> &outcomes)
{
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    const Outcome &o = outcomes[k];
    EXPECT_EQ(o.verdict, Verdict::Right) << "frame " << k << ": " << o.reason;
    if (o.verdict == Verdict::Right) {
      EXPECT_LT(o.centreMm, 1.0) << "frame " << k;
      EXPECT_LT(o.axisDeg, 0.5) << "frame " << k;
    }
  }
}

} // namespace

TEST(HolePriorsAnalytic, FlangeEveryHoleRightWithTheBeliefOffByFourTenthsOfTheNeighbourDistance)
{
  expectRight(sweep(flangeLayout(), 0.4, false));
  expectRight(sweep(flangeLayout(), 0.4, true));
}

TEST(HolePriorsAnalytic, PlateEveryHoleRightWithTheBeliefOffByFourTenthsOfTheNeighbourDistance)
{
  expectRight(sweep(plateLayout(), 0.4, false));
  expectRight(sweep(plateLayout(), 0.4, true));
}

TEST(HolePriorsAnalytic, BeyondThatAmbiguousNeverAnotherHole)
{
  // Shifted 0.8 of the way towards the nearest neighbour, the prediction lies nearer the neighbour's mouth than the
  // target's, and both are in the target's gate: no choice can be sure, unless the diameter tells them apart (the
  // flange's 50 mm centre among 18 mm bolts; the plate's 16 and 20 mm holes, and its 16 and 17 mm ones when the
  // measured diameters are precise enough).
  for (const Outcome &o : sweep(flangeLayout(), 0.8, true)) {
    EXPECT_NE(o.verdict, Verdict::Wrong) << o.reason;
    EXPECT_EQ(o.verdict, o.target < 8 ? Verdict::Ambiguous : Verdict::Right)
        << "target " << o.target << ": " << o.reason;
  }
  for (const Outcome &o : sweep(plateLayout(), 0.8, true))
    EXPECT_NE(o.verdict, Verdict::Wrong) << o.reason;
  for (const auto &layout : {flangeLayout(), plateLayout()})
    for (const Outcome &o : sweep(layout, 0.6, false))
      EXPECT_NE(o.verdict, Verdict::Wrong) << o.reason;
}

TEST(HolePriorsAnalytic, TheTargetsMeasurementIsTheOneWithoutPriors)
{
  // One hole, told as its own prior: the same pose and covariance as the detector finds without priors.
  SyntheticHole h;
  h.radius = 0.009;
  const SyntheticScene scene{{h}};
  const CameraIntrinsics K;
  const vpHomogeneousMatrix wMc = scanPose(0.5, 0.05, 8, -6);
  const auto depth = renderDepth(scene, wMc, K, {});
  HoleDetectorParams params;
  params.expectedDiameter = 0.018;
  const HoleDetection plain = HoleDetector(params).detect(depth, K);
  params.priors = layoutPriors({{0, 0, 0.018, "one"}}, 0, vpHomogeneousMatrix(),
                               vpHomogeneousMatrix(0.01, 0, 0, 0, 0, 0), wMc, 0.01, 0);
  const HoleDetection primed = HoleDetector(params).detect(depth, K);
  ASSERT_TRUE(plain.found) << plain.reason;
  ASSERT_TRUE(primed.found) << primed.reason;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c)
      EXPECT_EQ(plain.cMh[r][c], primed.cMh[r][c]);
  EXPECT_EQ(plain.radius, primed.radius);
  EXPECT_TRUE(plain.openings.empty());
  ASSERT_EQ(primed.openings.size(), 1u);
  EXPECT_TRUE(primed.openings[0].inTargetGate);
  // Its free diameter within 3 of its own std of the truth.
  EXPECT_NEAR(primed.openings[0].diameter, 0.018, 3 * primed.openings[0].diameterSigma);
}

TEST(HolePriorsAnalytic, ADeclaredHoleThatIsNotThereIsNotInGate)
{
  // The part's holes are declared, but only the 17 mm one was drilled: the 16 mm target is never it.
  const std::vector<LayoutHole> declared = {{0, 0, 0.016, "a16"}, {0.026, 0, 0.017, "b17"}};
  SyntheticHole drilled;
  drilled.centre = Eigen::Vector3d(0.026, 0, 0);
  drilled.radius = 0.0085;
  const SyntheticScene scene{{drilled}};
  const CameraIntrinsics K;
  const vpHomogeneousMatrix wMc = scanPose(0.45, 0, 0, 0);
  HoleDetectorParams params;
  params.priors = layoutPriors(declared, 0, vpHomogeneousMatrix(), vpHomogeneousMatrix(), wMc, 0.005, 0);
  const HoleDetection d = HoleDetector(params).detect(renderDepth(scene, wMc, K, {}), K);
  EXPECT_FALSE(d.found);
  EXPECT_EQ(d.failure, HoleDetectionFailure::NotInGate) << d.reason;
}

TEST(HolePriorsAnalytic, AShallowBlindBoresRimIsTakenOnItsPixelEdges)
{
  // The flange's centre (docs/detector.md#a-shallow-blind-bore): a 50 mm bore 12 mm deep, its flat bottom within the
  // reach of the rim's bore-side points, which pull the free circle inwards and out of the diameter gate.
  SyntheticHole h;
  h.depth = 0.012;
  const SyntheticScene scene{{h}};
  const CameraIntrinsics K;
  const vpHomogeneousMatrix wMc = scanPose(0.5, 0.05, 8, -6);
  const vpHomogeneousMatrix cMh = wMc.inverse() * holePose(h);
  HoleDetectorParams free;
  free.diameterSigma = 0; // the free circle, as the gates see it
  HoleDetectorParams params;
  params.priors = layoutPriors({{0, 0, 0.05, "centre"}}, 0, vpHomogeneousMatrix(),
                               vpHomogeneousMatrix(0.005, 0, 0, 0, 0, 0), wMc, 0.01, 0);
  int right = 0, small = 0;
  const int seeds = 10;
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    SensorEffects e;
    e.seed = seed;
    const auto depth = renderDepth(scene, wMc, K, e);
    const HoleDetection plain = HoleDetector(free).detect(depth, K);
    small += plain.found && plain.radius < 0.025 - 0.0005;
    const HoleDetection d = HoleDetector(params).detect(depth, K);
    if (!d.found) {
      ADD_FAILURE() << "seed " << seed << ": " << d.reason;
      continue;
    }
    double centre, axis;
    poseErrors(d.cMh, cMh, centre, axis);
    right += centre <= 0.001 && axis <= 0.5;
    ASSERT_EQ(d.openings.size(), 1u);
    EXPECT_NEAR(d.openings[0].diameter, 0.05, 3.29 * std::hypot(d.openings[0].diameterSigma, 0.05e-3)) << seed;
  }
  std::printf("shallow blind bore: the free circle 0.5 mm or more too small in %d of %d frames; with priors %d of %d "
              "right\n",
              small, seeds, right, seeds);
  EXPECT_GE(small, seeds / 2); // the failure this is about
  EXPECT_EQ(right, seeds);
}

TEST(HolePriorsAnalytic, ABlindBoreSeenOffItsAxisIsFittedOnItsSideNotItsBottom)
{
  // The flange's centre as the chain's camera sees it at its goal (docs/detector.md#a-blind-bores-bottom): 0.15 m off
  // the axis, the flat bottom 12 mm down lands some 3 mm inside the near side's edge and the far side's edges lie up
  // its wall, inside the mouth. The bore's declared depth tells the bottom from the side.
  SyntheticHole h;
  h.depth = 0.012;
  const SyntheticScene scene{{h}};
  const CameraIntrinsics K;
  const vpHomogeneousMatrix wMc = scanPose(0.4, 0.15, 0, 0);
  const vpHomogeneousMatrix cMh = wMc.inverse() * holePose(h);
  ASSERT_TRUE(holeInView(h, wMc, K));
  HolePriors priors = layoutPriors({{0, 0, 0.05, "centre"}}, 0, vpHomogeneousMatrix(),
                                   vpHomogeneousMatrix(0.002, 0, 0, 0, 0, 0), wMc, 0.005, 0);
  HoleDetectorParams through, blind;
  through.priors = priors;
  priors.holes[0].depth = h.depth;
  blind.priors = priors;
  // The lateral error, in the wall's plane: the bias is across the axis.
  const auto lateral = [&](const HoleDetection &d) {
    const vpHomogeneousMatrix e = cMh.inverse() * d.cMh;
    return std::hypot(e[0][3], e[1][3]);
  };
  int worseWithout = 0, within = 0;
  const int seeds = 10;
  double worst = 0;
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    SensorEffects e;
    e.seed = seed;
    const auto depth = renderDepth(scene, wMc, K, e);
    const HoleDetection old = HoleDetector(through).detect(depth, K);
    const HoleDetection d = HoleDetector(blind).detect(depth, K);
    if (!d.found) {
      ADD_FAILURE() << "seed " << seed << ": " << d.reason;
      continue;
    }
    // Without the depth, as before it was declared: refused (the free circle too small for the diameter gate), or
    // a circle pulled towards the camera by more than the chain's 0.1 mm.
    worseWithout += !old.found || lateral(old) > 0.1e-3;
    // One frame's detection, not the filter's end: within twice the chain's 0.1 mm, for the grid's pattern.
    within += lateral(d) <= 0.2e-3;
    worst = std::max(worst, lateral(d));
  }
  std::printf("blind bore off its axis: without its depth refused or over 0.1 mm off in %d of %d frames; with it "
              "within 0.2 mm in %d, worst %.3f mm\n",
              worseWithout, seeds, within, 1e3 * worst);
  EXPECT_GE(worseWithout, seeds / 2); // the failure this is about
  EXPECT_EQ(within, seeds);
}

namespace
{

struct TiltOutcome {
  bool found = false, axisFromBore = false, axisFromMouth = false;
  double axisDeg = 0;
  std::string reason;
};

/*!
  A lone 18 mm bore whose true axis is hole.axis, seen square from 0.45 m along that axis, told to the detector with
  the part believed turned by believedOffDeg about the hole's x at its mouth (only the axis is off) and the fixture's
  rotation tolerance axisBoundDeg (HolePrior::axisBound).
*/
TiltOutcome detectBelievedTurned(const SyntheticHole &hole, double believedOffDeg, double axisBoundDeg,
                                 std::uint32_t seed)
{
  const SyntheticScene scene{{hole}};
  const CameraIntrinsics K;
  const vpHomogeneousMatrix wMh = holePose(hole);
  const vpHomogeneousMatrix wMc = wMh * scanPose(0.45, 0, 0, 0);
  SensorEffects effects;
  effects.seed = seed;
  HoleDetectorParams params;
  params.expectedDiameter = 2 * hole.radius;
  HolePriors priors = layoutPriors({{0, 0, 2 * hole.radius, "one"}}, 0, wMh,
                                   vpHomogeneousMatrix(0, 0, 0, vpMath::rad(believedOffDeg), 0, 0), wMc, 0.005, 0);
  priors.holes[0].axisBound = vpMath::rad(axisBoundDeg);
  params.priors = priors;
  const HoleDetection d = HoleDetector(params).detect(renderDepth(scene, wMc, K, effects), K);
  TiltOutcome o;
  o.found = d.found;
  o.reason = d.reason + d.boreNote;
  if (!d.found)
    return o;
  o.axisFromBore = d.axisFromBore;
  o.axisFromMouth = d.axisFromMouth;
  double centre = 0;
  poseErrors(d.cMh, wMc.inverse() * wMh, centre, o.axisDeg);
  return o;
}

} // namespace

TEST(HolePriorsTilt, AStraightHoleOfAPartBelievedTurnedWithinItsToleranceIsNotTakenForATiltedOne)
{
  // The part believed 6 deg off, its fixture's rotation tolerance 5 deg: the prior's axis lies beyond boreMinTiltDeg
  // (4 deg) of the wall's normal, but a part turned within its tolerance accounts for that, and the hole is straight
  // (commit 1fe365d). Its cylinder is not found (too little of its side in view): the mouth's fit must not be tried,
  // and the axis is the wall's normal, within the priors tests' 0.5 deg.
  SyntheticHole straight;
  straight.radius = 0.009;
  straight.depth = 0.05;
  const HoleDetectorParams defaults;
  ASSERT_GT(6.0, defaults.boreMinTiltDeg);
  ASSERT_LT(6.0, defaults.boreMinTiltDeg + 5.0);
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const TiltOutcome o = detectBelievedTurned(straight, 6, 5, seed);
    ASSERT_TRUE(o.found) << "seed " << seed << ": " << o.reason;
    EXPECT_FALSE(o.axisFromMouth) << "seed " << seed << ": taken for a tilted bore";
    EXPECT_FALSE(o.axisFromBore) << "seed " << seed;
    EXPECT_LT(o.axisDeg, 0.5) << "seed " << seed;
  }
}

TEST(HolePriorsTilt, ABoreTiltedBeyondTheToleranceIsStillTakenAsTilted)
{
  // A 15 deg bore, the part believed 2 deg off, the tolerance 5 deg: 15 - 2 deg is beyond 4 + 5 deg. Seen along its
  // axis its side is hidden: the axis comes from the mouth, within the 2 deg asked of a bore's fitted axis.
  SyntheticHole tilted;
  tilted.radius = 0.009;
  tilted.depth = 0.05;
  tilted.axis = Eigen::Vector3d(0, std::sin(vpMath::rad(15)), std::cos(vpMath::rad(15)));
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const TiltOutcome o = detectBelievedTurned(tilted, 2, 5, seed);
    ASSERT_TRUE(o.found) << "seed " << seed << ": " << o.reason;
    EXPECT_TRUE(o.axisFromMouth) << "seed " << seed << ": " << o.reason;
    EXPECT_TRUE(o.axisFromBore) << "seed " << seed;
    EXPECT_LT(o.axisDeg, 2.0) << "seed " << seed;
  }
}
