// SPDX-License-Identifier: GPL-2.0-or-later
#include "DepthCloud.h"

#include <cmath>
#include <limits>

namespace p2pvs
{

void depthToCloud(const std::vector<std::uint16_t> &depth, const CameraIntrinsics &K, double depthScale, Cloud &out)
{
  depthToCloud(depth, K, depthScale, 0, 0, K, out);
}

void depthToCloud(const std::vector<std::uint16_t> &depth, const CameraIntrinsics &K, double depthScale, int u0, int v0,
                  const CameraIntrinsics &window, Cloud &out)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  out.resize(static_cast<std::size_t>(window.width) * window.height);
  out.width = window.width;
  out.height = window.height;
  out.is_dense = false;
  for (int v = 0; v < window.height; ++v) {
    const double ry = (v - window.cy) / window.fy;
    const std::uint16_t *row = depth.data() + static_cast<std::size_t>(v + v0) * K.width + u0;
    pcl::PointXYZ *p = &out[static_cast<std::size_t>(v) * window.width];
    for (int u = 0; u < window.width; ++u, ++p) {
      if (row[u] == 0) {
        p->x = p->y = p->z = nan;
        continue;
      }
      const double z = row[u] * depthScale;
      p->x = static_cast<float>((u - window.cx) / window.fx * z);
      p->y = static_cast<float>(ry * z);
      p->z = static_cast<float>(z);
    }
  }
}

std::optional<CameraIntrinsics> estimateIntrinsics(const Cloud &cloud)
{
  if (cloud.height < 2 || cloud.width < 2)
    return std::nullopt;
  // Normal equations of two independent lines: u against x/z, v against y/z.
  Eigen::Matrix2d Au = Eigen::Matrix2d::Zero(), Av = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bu = Eigen::Vector2d::Zero(), bv = Eigen::Vector2d::Zero();
  int n = 0;
  const int stride = 4;
  for (unsigned v = 0; v < cloud.height; v += stride)
    for (unsigned u = 0; u < cloud.width; u += stride) {
      const pcl::PointXYZ &p = cloud.at(u, v);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || p.z <= 0)
        continue;
      const Eigen::Vector2d a(p.x / p.z, 1.0), b(p.y / p.z, 1.0);
      Au += a * a.transpose();
      bu += a * u;
      Av += b * b.transpose();
      bv += b * v;
      ++n;
    }
  if (n < 100 || std::abs(Au.determinant()) < 1e-12 || std::abs(Av.determinant()) < 1e-12)
    return std::nullopt;
  const Eigen::Vector2d su = Au.ldlt().solve(bu), sv = Av.ldlt().solve(bv);
  CameraIntrinsics K;
  K.fx = su(0);
  K.cx = su(1);
  K.fy = sv(0);
  K.cy = sv(1);
  K.width = static_cast<int>(cloud.width);
  K.height = static_cast<int>(cloud.height);
  if (!(K.fx > 1) || !(K.fy > 1) || !std::isfinite(K.cx) || !std::isfinite(K.cy))
    return std::nullopt;
  // A cloud that is not a pinhole image (reordered, undistorted elsewhere) leaves pixel-sized residuals.
  double worst = 0;
  for (unsigned v = 0; v < cloud.height; v += 4 * stride)
    for (unsigned u = 0; u < cloud.width; u += 4 * stride) {
      const pcl::PointXYZ &p = cloud.at(u, v);
      if (!std::isfinite(p.x) || !std::isfinite(p.z) || p.z <= 0)
        continue;
      worst = std::max({worst, std::abs(K.fx * p.x / p.z + K.cx - u), std::abs(K.fy * p.y / p.z + K.cy - v)});
    }
  if (worst > 1.0)
    return std::nullopt;
  return K;
}

} // namespace p2pvs
