// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/sim/DepthIo.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace p2pvs
{

cv::Mat toMat(const DepthImage &depth)
{
  cv::Mat m(depth.height, depth.width, CV_16UC1);
  std::copy(depth.mm.begin(), depth.mm.end(), m.ptr<std::uint16_t>(0));
  return m;
}

cv::Mat colourToMat(const IdealFrame &frame)
{
  if (frame.rgb.size() != 3u * frame.width * frame.height)
    throw std::invalid_argument("colourToMat: the frame was rendered without colour");
  cv::Mat m(frame.height, frame.width, CV_8UC3);
  std::uint8_t *p = m.ptr<std::uint8_t>(0);
  for (size_t i = 0; i < frame.rgb.size(); i += 3) {
    p[i] = frame.rgb[i + 2];
    p[i + 1] = frame.rgb[i + 1];
    p[i + 2] = frame.rgb[i];
  }
  return m;
}

namespace
{

void write(const std::string &path, const cv::Mat &m)
{
  bool ok = false;
  try {
    ok = cv::imwrite(path, m);
  } catch (const cv::Exception &) {
    ok = false;
  }
  if (!ok)
    throw std::runtime_error("cannot write " + path);
}

} // namespace

void writeDepthPng(const std::string &path, const DepthImage &depth)
{
  write(path, toMat(depth));
}

void writeColourPng(const std::string &path, const IdealFrame &frame)
{
  write(path, colourToMat(frame));
}

void writeDepthPreviewPng(const std::string &path, const DepthImage &depth)
{
  // Stretch between the 1st and 99th percentiles of the valid depths, so that a far floor does not flatten the
  // few centimetres of a hole; colour-mapped, because grey levels hide such steps.
  std::vector<std::uint16_t> valid;
  for (std::uint16_t d : depth.mm)
    if (d > 0)
      valid.push_back(d);
  double lo = 0, hi = 1;
  if (!valid.empty()) {
    std::nth_element(valid.begin(), valid.begin() + valid.size() / 100, valid.end());
    lo = valid[valid.size() / 100];
    std::nth_element(valid.begin(), valid.begin() + (99 * valid.size()) / 100, valid.end());
    hi = std::max(lo + 1.0, static_cast<double>(valid[(99 * valid.size()) / 100]));
  }
  cv::Mat grey(depth.height, depth.width, CV_8UC1, cv::Scalar(0));
  for (size_t i = 0; i < depth.mm.size(); ++i)
    if (depth.mm[i] > 0)
      grey.data[i] = static_cast<std::uint8_t>(std::clamp(255.0 * (depth.mm[i] - lo) / (hi - lo), 0.0, 255.0));
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);
  for (size_t i = 0; i < depth.mm.size(); ++i)
    if (depth.mm[i] == 0)
      colour.at<cv::Vec3b>(static_cast<int>(i / depth.width), static_cast<int>(i % depth.width)) = cv::Vec3b(0, 0, 0);
  write(path, colour);
}

DepthImage readDepthPng(const std::string &path)
{
  const cv::Mat m = cv::imread(path, cv::IMREAD_ANYDEPTH);
  if (m.empty() || m.type() != CV_16UC1)
    throw std::runtime_error(path + " is not a 16-bit one-channel PNG");
  DepthImage d;
  d.width = m.cols;
  d.height = m.rows;
  d.mm.resize(static_cast<size_t>(m.cols) * m.rows);
  for (int v = 0; v < m.rows; ++v)
    std::copy(m.ptr<std::uint16_t>(v), m.ptr<std::uint16_t>(v) + m.cols,
              d.mm.begin() + static_cast<size_t>(v) * m.cols);
  return d;
}

pcl::PointCloud<pcl::PointXYZ> toPointCloud(const DepthImage &depth, const CameraModel &camera)
{
  pcl::PointCloud<pcl::PointXYZ> cloud(depth.width, depth.height);
  cloud.is_dense = false;
  const double fx = camera.intrinsics.get_px(), fy = camera.intrinsics.get_py();
  const double cx = camera.intrinsics.get_u0(), cy = camera.intrinsics.get_v0();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (unsigned int v = 0; v < depth.height; ++v)
    for (unsigned int u = 0; u < depth.width; ++u) {
      pcl::PointXYZ &p = cloud.at(u, v);
      const std::uint16_t mm = depth.at(u, v);
      if (mm == 0) {
        p.x = p.y = p.z = nan;
        continue;
      }
      const double z = 0.001 * mm;
      p.x = static_cast<float>((u - cx) * z / fx);
      p.y = static_cast<float>((v - cy) * z / fy);
      p.z = static_cast<float>(z);
    }
  return cloud;
}

void writeCloudPcd(const std::string &path, const pcl::PointCloud<pcl::PointXYZ> &cloud)
{
  // PCL's own writer lives in pcl_io, which drags VTK, GDAL and a hundred more libraries into every user of this
  // room; the binary PCD 0.7 layout is a short header and packed floats.
  std::ofstream out(path, std::ios::binary);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
      << "COUNT 1 1 1\nWIDTH " << cloud.width << "\nHEIGHT " << cloud.height << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
      << cloud.size() << "\nDATA binary\n";
  for (const pcl::PointXYZ &p : cloud.points) {
    const float xyz[3] = {p.x, p.y, p.z};
    out.write(reinterpret_cast<const char *>(xyz), sizeof xyz);
  }
  if (!out)
    throw std::runtime_error("cannot write " + path);
}

} // namespace p2pvs
