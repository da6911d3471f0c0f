// SPDX-License-Identifier: GPL-2.0-or-later
// No false positives: a plain wall is never a hole; with two holes the expected position decides.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <p2pvs/vision/HoleDetector.h>

#include "support/SyntheticDepth.h"

using namespace p2pvs;
using namespace p2pvs::test;

TEST(HoleDetectorNegatives, WallWithoutHoleIsNeverFoundIn100Seeds)
{
  const SyntheticScene wall;
  const CameraIntrinsics K;
  HoleDetector detector;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(0.3, 1.2), l(0, 0.45), angle(-10, 10);
  int noOpening = 0;
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    SensorEffects e;
    e.seed = seed;
    const HoleDetection det =
        detector.detect(renderDepth(wall, scanPose(d(rng), l(rng), angle(rng), angle(rng)), K, e), K);
    EXPECT_FALSE(det.found) << "seed " << seed;
    noOpening += det.failure == HoleDetectionFailure::NoHoleSizedOpening;
  }
  EXPECT_EQ(noOpening, 100);
}

TEST(HoleDetectorNegatives, HoleOfAnotherSizeIsNotFound)
{
  SyntheticHole small;
  small.radius = 0.012; // a 24 mm hole when 50 mm are expected
  const CameraIntrinsics K;
  HoleDetector detector;
  const HoleDetection det = detector.detect(renderDepth(SyntheticScene{{small}}, scanPose(0.6, 0, 0, 0), K, {}), K);
  EXPECT_FALSE(det.found);
  EXPECT_EQ(det.failure, HoleDetectionFailure::NoHoleSizedOpening);
}

TEST(HoleDetectorNegatives, TwoHolesTheNearestToTheExpectedPositionWins)
{
  SyntheticHole left, right;
  left.centre = Eigen::Vector3d(-0.12, 0, 0);
  right.centre = Eigen::Vector3d(0.12, 0.03, 0);
  const SyntheticScene scene{{left, right}};
  const CameraIntrinsics K;
  const vpHomogeneousMatrix wMc = scanPose(0.7, 0.05, 5, -5);
  const auto depth = renderDepth(scene, wMc, K, {});

  HoleDetectorParams params;
  HoleDetector unguided(params);
  const HoleDetection ambiguous = unguided.detect(depth, K);
  EXPECT_FALSE(ambiguous.found);
  EXPECT_EQ(ambiguous.failure, HoleDetectionFailure::Ambiguous) << ambiguous.reason;

  for (const SyntheticHole *target : {&left, &right}) {
    const vpHomogeneousMatrix cMh = wMc.inverse() * holePose(*target);
    // A guess 5 cm off (an earlier frame, the config's nominal pose) is enough to pick the right one.
    params.expectedPosition = vpColVector{cMh[0][3] + 0.03, cMh[1][3] - 0.04, cMh[2][3] + 0.05};
    HoleDetector guided(params);
    const HoleDetection det = guided.detect(depth, K);
    ASSERT_TRUE(det.found) << det.reason;
    EXPECT_EQ(det.candidates, 2);
    double centre, axis;
    poseErrors(det.cMh, cMh, centre, axis);
    EXPECT_LT(centre, 0.002);
    EXPECT_LT(axis, 0.5);
  }
}
