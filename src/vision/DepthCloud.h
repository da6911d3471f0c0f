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

//! Least-squares pinhole intrinsics of an organized cloud (u = fx x/z + cx, v = fy y/z + cy); none when the
//! cloud does not behave like a pinhole image.
std::optional<CameraIntrinsics> estimateIntrinsics(const Cloud &cloud);

//! The ray (z = 1) through pixel coordinates (u, v), which need not be integers.
inline Eigen::Vector3d pixelRay(const CameraIntrinsics &K, double u, double v)
{
  return {(u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0};
}

} // namespace p2pvs
