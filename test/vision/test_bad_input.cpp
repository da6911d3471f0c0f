// SPDX-License-Identifier: GPL-2.0-or-later
// Bad input: "not found" with a reason, never a crash, never a NaN pose.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <p2pvs/vision/HoleDetector.h>

#include "support/SyntheticDepth.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{
void expectCleanFailure(const HoleDetection &d, HoleDetectionFailure expected)
{
  EXPECT_FALSE(d.found);
  EXPECT_EQ(d.failure, expected) << d.reason;
  EXPECT_FALSE(d.reason.empty());
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c)
      EXPECT_TRUE(std::isfinite(d.cMh[r][c]));
}

pcl::PointCloud<pcl::PointXYZ> organized(int w, int h, float value)
{
  pcl::PointCloud<pcl::PointXYZ> cloud(w, h, pcl::PointXYZ(value, value, value));
  return cloud;
}

//! A depth image back-projected by hand, as a user holding a cloud from a driver would have it.
pcl::PointCloud<pcl::PointXYZ> toCloud(const std::vector<std::uint16_t> &depth, const CameraIntrinsics &K)
{
  pcl::PointCloud<pcl::PointXYZ> cloud(K.width, K.height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const double z = depth[v * K.width + u] * 0.001;
      cloud.at(u, v) =
          z > 0 ? pcl::PointXYZ((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z) : pcl::PointXYZ(nan, nan, nan);
    }
  return cloud;
}
} // namespace

TEST(HoleDetectorBadInput, EmptyCloud)
{
  HoleDetector detector;
  expectCleanFailure(detector.detect(pcl::PointCloud<pcl::PointXYZ>()), HoleDetectionFailure::BadInput);
  expectCleanFailure(detector.detect(pcl::PointCloud<pcl::PointXYZ>(), CameraIntrinsics{}),
                     HoleDetectionFailure::BadInput);
}

TEST(HoleDetectorBadInput, AllNaN)
{
  HoleDetector detector;
  const auto cloud = organized(848, 480, std::numeric_limits<float>::quiet_NaN());
  expectCleanFailure(detector.detect(cloud, CameraIntrinsics{}), HoleDetectionFailure::TooFewPoints);
  expectCleanFailure(detector.detect(cloud), HoleDetectionFailure::TooFewPoints);
  expectCleanFailure(detector.detect(std::vector<std::uint16_t>(848 * 480, 0), CameraIntrinsics{}),
                     HoleDetectionFailure::TooFewPoints);
}

TEST(HoleDetectorBadInput, PlanelessBlob)
{
  // Points scattered through a 20 cm cube 0.6 m away: no plane holds a third of them.
  const CameraIntrinsics K;
  pcl::PointCloud<pcl::PointXYZ> cloud(K.width, K.height);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> offset(-0.1f, 0.1f);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const float z = 0.6f + offset(rng);
      cloud.at(u, v) = pcl::PointXYZ((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z);
    }
  HoleDetector detector;
  expectCleanFailure(detector.detect(cloud, K), HoleDetectionFailure::NoPlane);
}

TEST(HoleDetectorBadInput, WrongSizeOrShape)
{
  HoleDetector detector;
  CameraIntrinsics K;
  expectCleanFailure(detector.detect(std::vector<std::uint16_t>(640 * 480, 600), K), HoleDetectionFailure::BadInput);
  expectCleanFailure(detector.detect(std::vector<std::uint16_t>(), K), HoleDetectionFailure::BadInput);
  expectCleanFailure(detector.detect(organized(640, 480, 0.5f), K), HoleDetectionFailure::BadInput);
  // An unorganized cloud (height 1) has no pixels to look for an opening in.
  expectCleanFailure(detector.detect(organized(848 * 480, 1, 0.5f)), HoleDetectionFailure::BadInput);
  expectCleanFailure(detector.detect(std::vector<std::uint16_t>(848 * 480, 600), K, 0.0),
                     HoleDetectionFailure::BadInput);
  K.fx = std::numeric_limits<double>::quiet_NaN();
  expectCleanFailure(detector.detect(std::vector<std::uint16_t>(848 * 480, 600), K), HoleDetectionFailure::BadInput);
}

TEST(HoleDetectorBadInput, ExpectedPositionOfTheWrongSize)
{
  const CameraIntrinsics K;
  HoleDetectorParams params;
  params.expectedPosition = vpColVector(2, 0.0);
  HoleDetector detector(params);
  expectCleanFailure(detector.detect(renderDepth(SyntheticScene{{SyntheticHole{}}}, scanPose(0.6, 0, 0, 0), K, {}), K),
                     HoleDetectionFailure::BadInput);
}

TEST(HoleDetectorCloud, CloudWithAndWithoutIntrinsicsMatchesTheDepthImage)
{
  const CameraIntrinsics K;
  const vpHomogeneousMatrix wMc = scanPose(0.8, 0.2, -5, 5);
  const auto depth = renderDepth(SyntheticScene{{SyntheticHole{}}}, wMc, K, {});
  HoleDetector detector;
  const HoleDetection fromDepth = detector.detect(depth, K);
  const auto cloud = toCloud(depth, K);
  const HoleDetection withK = detector.detect(cloud, K);
  const HoleDetection estimatedK = detector.detect(cloud);
  ASSERT_TRUE(fromDepth.found && withK.found && estimatedK.found) << estimatedK.reason;
  const vpHomogeneousMatrix cMh = wMc.inverse() * holePose(SyntheticHole{});
  for (const HoleDetection *d : {&fromDepth, &withK, &estimatedK}) {
    double centre, axis;
    poseErrors(d->cMh, cMh, centre, axis);
    EXPECT_LT(centre, 0.0015);
    EXPECT_LT(axis, 0.3);
  }
  EXPECT_NEAR(fromDepth.cMh[0][3], withK.cMh[0][3], 1e-5);
}
