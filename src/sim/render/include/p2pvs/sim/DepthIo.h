// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <opencv2/core/mat.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <p2pvs/sim/CameraModel.h>
#include <p2pvs/sim/D435.h>

namespace p2pvs
{

//! CV_16UC1 in millimetres (a copy).
cv::Mat toMat(const DepthImage &depth);
//! CV_8UC3, BGR as OpenCV writes it (a copy). Throws if the frame has no colour.
cv::Mat colourToMat(const IdealFrame &frame);

//! 16-bit PNG in millimetres, librealsense's convention. Throws std::runtime_error when it cannot write.
void writeDepthPng(const std::string &path, const DepthImage &depth);
void writeColourPng(const std::string &path, const IdealFrame &frame);
/*!
  A picture of the depth for people: colour-mapped (turbo: near blue, far red) between the 1st and 99th
  percentiles of the valid depths; invalid pixels black.
*/
void writeDepthPreviewPng(const std::string &path, const DepthImage &depth);
//! Reads a 16-bit millimetre PNG back. Throws when the file is not one.
DepthImage readDepthPng(const std::string &path);

//! Organized cloud (width x height) in the camera frame, metres; NaN where the depth is 0.
pcl::PointCloud<pcl::PointXYZ> toPointCloud(const DepthImage &depth, const CameraModel &camera);
//! Binary PCD 0.7 (x y z floats), organized, readable by pcl::io::loadPCDFile. Throws std::runtime_error when it cannot
//! write.
void writeCloudPcd(const std::string &path, const pcl::PointCloud<pcl::PointXYZ> &cloud);

} // namespace p2pvs
