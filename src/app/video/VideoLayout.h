// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <opencv2/core.hpp>

namespace p2pvs
{

/*!
  Where each panel sits in a video frame: the outside view top left, the camera's depth top right (with the camera's
  aspect ratio) and the status text under it, and three live plots along the bottom (errors, |v|, |w|).
*/
struct VideoLayout {
  cv::Rect outside, camera, status, errors, speed, turn;
};

//! Throws std::invalid_argument when the frame is too small or odd-sized (H.264's 4:2:0 needs even sizes).
VideoLayout makeVideoLayout(const cv::Size &frame, const cv::Size &cameraImage);

} // namespace p2pvs
