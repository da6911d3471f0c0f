// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/VideoLayout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace p2pvs
{

VideoLayout makeVideoLayout(const cv::Size &f, const cv::Size &cam)
{
  if (f.width < 320 || f.height < 180 || f.width % 2 || f.height % 2)
    throw std::invalid_argument("video: frame size " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                                " must be even and at least 320x180");
  if (cam.width <= 0 || cam.height <= 0)
    throw std::invalid_argument("video: the camera image has no size");
  VideoLayout l;
  const int topH = static_cast<int>(std::lround(f.height * 0.62));
  // The depth panel keeps the camera's aspect ratio and leaves room for some lines of status under it.
  int camW = static_cast<int>(std::lround(f.width * 0.45));
  int camH = static_cast<int>(std::lround(camW * double(cam.height) / cam.width));
  const int maxCamH = topH - std::max(60, topH / 4);
  if (camH > maxCamH) {
    camH = maxCamH;
    camW = static_cast<int>(std::lround(camH * double(cam.width) / cam.height));
  }
  l.outside = {0, 0, f.width - camW, topH};
  l.camera = {f.width - camW, 0, camW, camH};
  l.status = {f.width - camW, camH, camW, topH - camH};
  const int plotH = f.height - topH;
  const int half = f.width / 2, quarter = (f.width - half) / 2;
  l.errors = {0, topH, half, plotH};
  l.speed = {half, topH, quarter, plotH};
  l.turn = {half + quarter, topH, f.width - half - quarter, plotH};
  return l;
}

} // namespace p2pvs
