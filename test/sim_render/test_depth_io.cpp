// SPDX-License-Identifier: GPL-2.0-or-later
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <p2pvs/sim/DepthIo.h>

using namespace p2pvs;

TEST(DepthIo, SixteenBitPngRoundTripsInMillimetres)
{
  DepthImage d;
  d.width = 64;
  d.height = 48;
  for (size_t i = 0; i < 64u * 48u; ++i)
    d.mm.push_back(static_cast<std::uint16_t>(i % 7 == 0 ? 0 : 300 + 13 * i));
  const std::string path = (std::filesystem::temp_directory_path() / "p2pvs_test_depth.png").string();
  writeDepthPng(path, d);
  const cv::Mat raw = cv::imread(path, cv::IMREAD_ANYDEPTH);
  EXPECT_EQ(raw.type(), CV_16UC1);
  EXPECT_EQ(raw.at<std::uint16_t>(0, 1), d.at(1, 0));
  EXPECT_EQ(readDepthPng(path).mm, d.mm);
  std::remove(path.c_str());
  EXPECT_THROW(writeDepthPng("/nonexistent-dir/x.png", d), std::runtime_error);
}

TEST(DepthIo, OrganizedCloudBackProjectsAndMarksInvalidWithNaN)
{
  CameraModel cam;
  DepthImage d;
  d.width = cam.width;
  d.height = cam.height;
  d.mm.assign(static_cast<size_t>(d.width) * d.height, 1000);
  d.mm[5] = 0;
  const auto cloud = toPointCloud(d, cam);
  EXPECT_EQ(cloud.width, cam.width);
  EXPECT_EQ(cloud.height, cam.height);
  EXPECT_FALSE(cloud.is_dense);
  EXPECT_TRUE(std::isnan(cloud.at(5, 0).z));
  const pcl::PointXYZ &p = cloud.at(100, 400);
  EXPECT_NEAR(p.z, 1.0, 1e-6);
  EXPECT_NEAR(p.x, (100 - 424.0) / 424.2, 1e-6);
  EXPECT_NEAR(p.y, (400 - 240.0) / 424.2, 1e-6);
}
