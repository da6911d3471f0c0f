// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

namespace p2pvs
{

//! Pinhole intrinsics of a depth image without distortion (the D435's depth stream has none), pixels.
struct CameraIntrinsics {
  double fx = 424.2;
  double fy = 424.2;
  double cx = 424;
  double cy = 240;
  int width = 848;
  int height = 480;
};

} // namespace p2pvs
