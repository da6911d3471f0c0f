// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "VisionTypes.h"
#include <p2pvs/vision/CameraIntrinsics.h>

namespace p2pvs
{

//! Back-projects a depth image into an organized cloud, NaN where the depth is 0.
void depthToCloud(const std::vector<std::uint16_t> &depth, const CameraIntrinsics &K, double depthScale, Cloud &out);

//! The same for the window of the image whose top-left pixel is (u0, v0): the depth image has the full image's
//! intrinsics K, the cloud is window.width x window.height, and window are the intrinsics of the crop (K's
//! principal point shifted by (u0, v0)), so its points are those of the full image.
void depthToCloud(const std::vector<std::uint16_t> &depth, const CameraIntrinsics &K, double depthScale, int u0, int v0,
                  const CameraIntrinsics &window, Cloud &out);

//! Least-squares pinhole intrinsics of an organized cloud (u = fx x/z + cx, v = fy y/z + cy); none when the
//! cloud does not behave like a pinhole image.
std::optional<CameraIntrinsics> estimateIntrinsics(const Cloud &cloud);

//! The ray (z = 1) through pixel coordinates (u, v), which need not be integers.
inline Eigen::Vector3d pixelRay(const CameraIntrinsics &K, double u, double v)
{
  return {(u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0};
}

} // namespace p2pvs
