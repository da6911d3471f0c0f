// SPDX-License-Identifier: GPL-2.0-or-later
// `p2pvs render` as a user runs it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <pcl/io/pcd_io.h>

#include "support/CliRunner.h"

namespace fs = std::filesystem;

namespace
{

using p2pvs::test::CliRun;
using p2pvs::test::runP2pvs;

fs::path tempDir(const std::string &name)
{
  return p2pvs::test::tempDir("test_render", name);
}

} // namespace

TEST(RenderCli, ThePapersInitialViewWritesDepthColourPreviewAndCloud)
{
  const fs::path d = tempDir("paper");
  const CliRun r = runP2pvs("render config/scene.yaml --camera-pose 0.11,0.005,0.9,0,8,27 --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char *f : {"depth.png", "colour.png", "depth_preview.png", "cloud.pcd"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const cv::Mat depth = cv::imread((d / "depth.png").string(), cv::IMREAD_ANYDEPTH);
  EXPECT_EQ(depth.type(), CV_16UC1);
  EXPECT_EQ(depth.cols, 848);
  EXPECT_EQ(depth.rows, 480);
  EXPECT_EQ(cv::imread((d / "colour.png").string()).type(), CV_8UC3);
  // PCL reads the cloud back, organized, NaN exactly where the depth is 0, z equal to the depth.
  pcl::PointCloud<pcl::PointXYZ> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile((d / "cloud.pcd").string(), cloud), 0);
  ASSERT_EQ(cloud.width, 848u);
  ASSERT_EQ(cloud.height, 480u);
  size_t mismatches = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 848; ++u) {
      const std::uint16_t mm = depth.at<std::uint16_t>(v, u);
      const float z = cloud.at(u, v).z;
      mismatches += mm == 0 ? !std::isnan(z) : std::fabs(z - 0.001f * mm) > 1e-6f;
    }
  EXPECT_EQ(mismatches, 0u);
  fs::remove_all(d);
}

TEST(RenderCli, HeadOnTheCentrePixelSeesTheBottomOfTheHole)
{
  const fs::path d = tempDir("headon");
  const CliRun r = runP2pvs("render config/scene.yaml --camera-pose 0,0,0.9,0,0,0 --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const cv::Mat depth = cv::imread((d / "depth.png").string(), cv::IMREAD_ANYDEPTH);
  // Mouth 0.9 m ahead, bottom 0.15 m deeper; noise sigma there is 4.2 mm.
  EXPECT_NEAR(depth.at<std::uint16_t>(240, 424), 1050, 20);
  EXPECT_NEAR(depth.at<std::uint16_t>(240, 474), 900, 15);
  fs::remove_all(d);
}

TEST(RenderCli, ABadPoseOrConfigExitsWithTwo)
{
  const fs::path d = tempDir("bad");
  EXPECT_EQ(runP2pvs("render config/scene.yaml --camera-pose 1,2,3 --out " + d.string()).code, 2);
  const fs::path cfg = d / "bad.yaml";
  std::ofstream(cfg) << "scene: {hole: {depth: 0.5}}\n";
  const CliRun r = runP2pvs("render " + cfg.string() + " --camera-pose 0,0,0.9,0,0,0 --out " + d.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("deeper than the wall"), std::string::npos) << r.output;
  EXPECT_NE(runP2pvs("render config/scene.yaml --out " + d.string()).code, 0);
  fs::remove_all(d);
}
