// SPDX-License-Identifier: GPL-2.0-or-later
// Dropouts on the wall (docs/detector.md#dropouts-on-the-wall): a wall that loses depth on a share of its pixels at
// random must not read as a wall peppered with openings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <p2pvs/vision/HoleDetector.h>

#include "DepthCloud.h"
#include "RimExtraction.h"
#include "WallPlane.h"
#include "support/SyntheticDepth.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{
//! Every pixel of the frame loses its depth with probability share, independently (the material layer's draw).
void dropAtRandom(std::vector<std::uint16_t> &depth, double share, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::bernoulli_distribution drop(share);
  for (std::uint16_t &z : depth)
    if (drop(rng))
      z = 0;
}
} // namespace

TEST(WallDropouts, TheClosingFillsTheWallAndLeavesTheHole)
{
  // Labels of a 200 x 200 image: a disk of radius 20 px is the hole, the rest wall of which 70% reads no depth.
  const int W = 200, H = 200;
  const double cu = 101.3, cv = 98.6, radius = 20;
  std::mt19937 rng(7);
  std::bernoulli_distribution lost(0.7);
  std::vector<PixelClass> labels(W * H);
  Cloud cloud(W, H, pcl::PointXYZ(0.f, 0.f, 1.f)); // the wall; the hole's and the lost pixels have no depth
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const bool inHole = std::hypot(u - cu, v - cv) < radius;
      const bool open = inHole || lost(rng);
      labels[v * W + u] = open ? PixelClass::Opening : PixelClass::Wall;
      if (open)
        cloud(u, v).z = std::numeric_limits<float>::quiet_NaN();
    }
  std::vector<std::uint32_t> scratch;
  const DropoutClosing c = closeWallDropouts(cloud, labels, scratch);
  EXPECT_TRUE(c.closed);
  EXPECT_NEAR(c.loneDropoutShare, 0.7 * 0.3 * 0.3 * 0.3, 0.01); // p w^3, away from the hole
  int wrongWall = 0, wrongHole = 0;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double r = std::hypot(u - cu, v - cv);
      // Within the closing's half-size of the circle the closing decides by the measured pixels there (a wall pixel
      // is filled only when the hole's pixels of its square are near measured wall): either label is right.
      // At the image's border the squares are clipped and hold fewer measured pixels: a gap of the border's
      // width may stay (0.7^28 = 5e-5 a pixel of the first row); it touches the border and is no hole.
      const bool border = std::min({u, v, W - 1 - u, H - 1 - v}) < kDropoutClosingPixels + 1;
      if (r > radius + kDropoutClosingPixels + 0.5 && !border)
        wrongWall += labels[v * W + u] != PixelClass::Wall;
      if (r < radius - 1.5)
        wrongHole += labels[v * W + u] != PixelClass::Opening;
    }
  EXPECT_EQ(wrongWall, 0);
  EXPECT_EQ(wrongHole, 0);
}

//! The detector's labels of a depth frame, before and after the closing, and what the closing did.
struct Labelled {
  std::vector<PixelClass> before, after;
  DropoutClosing closing;
  int largest = 0, largestBefore = 0; //!< points of the largest rim, after and before the closing
  int rims = 0;                       //!< rims of at least 8 points after it
};

Labelled labelled(const std::vector<std::uint16_t> &depth, const CameraIntrinsics &K)
{
  const HoleDetectorParams params;
  Cloud cloud;
  depthToCloud(depth, K, 0.001, cloud);
  std::string why;
  const std::optional<WallPlane> plane = fitWallPlane(cloud, params, why);
  EXPECT_TRUE(plane) << why;
  Labelled out;
  if (!plane)
    return out;
  classifyPixels(cloud, *plane, params, out.before);
  out.after = out.before;
  std::vector<std::uint32_t> scratch;
  out.closing = closeWallDropouts(cloud, out.after, scratch);
  std::vector<RimPoint> rim;
  extractRimPoints(cloud, out.before, K, *plane, params, rim);
  auto clusters = clusterRim(rim, 2.5 * plane->zFar / K.fx, 8);
  out.largestBefore = clusters.empty() ? 0 : static_cast<int>(clusters.front().size());
  extractRimPoints(cloud, out.after, K, *plane, params, rim);
  clusters = clusterRim(rim, 2.5 * plane->zFar / K.fx, 8);
  out.largest = clusters.empty() ? 0 : static_cast<int>(clusters.front().size());
  out.rims = static_cast<int>(clusters.size());
  return out;
}

TEST(WallDropouts, ACleanFrameIsLeftAsItIs)
{
  const SyntheticScene scene{{SyntheticHole{}}};
  const CameraIntrinsics K;
  for (double range : {0.35, 0.6, 1.0}) {
    SensorEffects e;
    const Labelled l = labelled(renderDepth(scene, scanPose(range, 0.05, 0, 0), K, e), K);
    std::printf("clean wall at %.2f m: lone dropouts per wall pixel %.6f\n", range, l.closing.loneDropoutShare);
    EXPECT_FALSE(l.closing.closed) << range << " m";
    EXPECT_LT(l.closing.loneDropoutShare, kDropoutTrigger / 2) << range << " m";
    EXPECT_TRUE(l.after == l.before) << range << " m";
  }
}

TEST(WallDropouts, AHoleInAWallThatLosesHalfItsPixelsIsFound)
{
  const SyntheticScene scene{{SyntheticHole{}}};
  const CameraIntrinsics K;
  const vpHomogeneousMatrix wMc = scanPose(0.6, 0.05, 5, 0);
  const vpHomogeneousMatrix cMh = wMc.inverse() * holePose(scene.holes[0]);
  int within = 0;
  double worst = 0;
  const int seeds = 20;
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    SensorEffects e;
    e.seed = seed;
    std::vector<std::uint16_t> depth = renderDepth(scene, wMc, K, e);
    dropAtRandom(depth, 0.5, seed);
    if (seed == 1) {
      // Without the closing the wall's lost pixels make one rim that spans the wall; with it, a few rims are left:
      // the hole's (about 8 points a pixel of radius, 17.7 px at 0.6 m) and the edge of the left band (480 rows).
      const Labelled l = labelled(depth, K);
      const double holeRim = 8 * 0.025 * K.fx / 0.6;
      std::printf(
          "half the pixels lost: lone dropouts per wall pixel %.3f; the largest rim %d points before the closing; "
          "after it %d rims, the largest %d points (the hole's about %.0f)\n",
          l.closing.loneDropoutShare, l.largestBefore, l.rims, l.largest, holeRim);
      EXPECT_TRUE(l.closing.closed);
      EXPECT_GT(l.largestBefore, 100 * holeRim);
      EXPECT_LE(l.rims, 4);
      EXPECT_LT(l.largest, 2 * K.height);
    }
    const HoleDetection d = HoleDetector().detect(depth, K);
    if (!d.found) {
      ADD_FAILURE() << "seed " << seed << ": " << d.reason;
      continue;
    }
    double centre, axis;
    poseErrors(d.cMh, cMh, centre, axis);
    worst = std::max(worst, centre);
    within += centre <= 0.001 && axis <= 0.5;
  }
  std::printf("half the pixels lost at 0.6 m: %d/%d within 1 mm and 0.5 deg (worst centre %.3f mm)\n", within, seeds,
              worst * 1000);
  EXPECT_GE(within, 19);
}
