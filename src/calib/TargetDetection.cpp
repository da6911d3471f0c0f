// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/calib/TargetDetection.h>

#include <algorithm>
#include <map>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/detection/vpDetectorAprilTag.h>

namespace p2pvs
{

namespace
{

// The AprilTag library's corner of the top-left pixel is (0, 0); ViSP's pixel centres are at integers
// (measured: an upright tag drawn on pixels 100..259 is found with corners at about 100.1 and 259.9).
constexpr double kAprilTagPixelOffset = -0.5;

vpDetectorAprilTag::vpAprilTagFamily vispFamily(TagFamily f)
{
  switch (f) {
  case TagFamily::Tag25h9:
    return vpDetectorAprilTag::TAG_25h9;
  case TagFamily::Tag16h5:
    return vpDetectorAprilTag::TAG_16h5;
  case TagFamily::TagCircle21h7:
    return vpDetectorAprilTag::TAG_CIRCLE21h7;
  case TagFamily::Tag36h11:
    break;
  }
  return vpDetectorAprilTag::TAG_36h11;
}

//! Mean grey level of a 5x5 patch around p (clamped to the image).
double patchMean(const cv::Mat &img, const cv::Point2d &p)
{
  const int u = static_cast<int>(std::lround(p.x)), v = static_cast<int>(std::lround(p.y));
  double sum = 0;
  int n = 0;
  for (int dv = -2; dv <= 2; ++dv)
    for (int du = -2; du <= 2; ++du) {
      const int uu = std::clamp(u + du, 0, img.cols - 1), vv = std::clamp(v + dv, 0, img.rows - 1);
      sum += img.at<unsigned char>(vv, uu);
      ++n;
    }
  return sum / n;
}

/*!
  cornerSubPix with a window that stays inside the squares next to each corner: its half-size is 40% of the shortest
  spacing between neighbouring corners, at most 5 px (an 11 x 11 window), at least 2 px.
*/
void refineCorners(const cv::Mat &img, std::vector<cv::Point2f> &corners, int cols)
{
  double spacing = 1e9;
  for (size_t k = 0; k < corners.size(); ++k) {
    if ((k + 1) % static_cast<size_t>(cols) != 0)
      spacing = std::min(spacing, static_cast<double>(cv::norm(corners[k + 1] - corners[k])));
    if (k + static_cast<size_t>(cols) < corners.size())
      spacing = std::min(spacing, static_cast<double>(cv::norm(corners[k + static_cast<size_t>(cols)] - corners[k])));
  }
  const int half = std::clamp(static_cast<int>(0.4 * spacing), 2, 5);
  cv::cornerSubPix(img, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 0.001));
}

TargetObservation detectChessboard(const vpImage<unsigned char> &I, const CalibrationTarget &t)
{
  TargetObservation obs;
  cv::Mat img;
  vpImageConvert::convert(I, img);
  std::vector<cv::Point2f> corners;
  const cv::Size size(t.cols, t.rows);
  const size_t expected = static_cast<size_t>(t.cols * t.rows);
  // The sector-based detector finds the board (more often than the classic one, and about 20 times faster on these
  // noisy images); its own corners are up to 0.2 px off on tilted views, cornerSubPix's are the classic detector's
  // refined ones to 1e-3 px (docs/calibration.md).
  const bool found =
      cv::findChessboardCornersSB(img, size, corners, cv::CALIB_CB_EXHAUSTIVE) && corners.size() == expected;
  if (!found) {
    obs.reason = "no " + std::to_string(t.cols) + "x" + std::to_string(t.rows) + " chessboard found";
    return obs;
  }
  refineCorners(img, corners, t.cols);
  std::vector<cv::Point2f> board;
  for (int r = 0; r < t.rows; ++r)
    for (int c = 0; c < t.cols; ++c)
      board.emplace_back(static_cast<float>(c), static_cast<float>(r));
  // The square at (0.5, 0.5) squares has the colour of the one diagonally outside corner 0; (1.5, 0.5) the other.
  const cv::Mat H = cv::findHomography(board, corners);
  if (!H.empty()) {
    std::vector<cv::Point2d> probe{{0.5, 0.5}, {1.5, 0.5}}, seen;
    cv::perspectiveTransform(probe, seen, H);
    const bool originBlack = patchMean(img, seen[0]) < patchMean(img, seen[1]);
    if (originBlack != t.originSquareBlack)
      std::reverse(corners.begin(), corners.end());
  }
  obs.symmetricChessboard = (t.cols + t.rows) % 2 == 0;
  for (size_t k = 0; k < corners.size(); ++k) {
    obs.pixels.emplace_back(corners[k].y, corners[k].x);
    obs.boardPoints.push_back({board[k].x * t.square, board[k].y * t.square, 0.0});
  }
  obs.found = true;
  return obs;
}

TargetObservation detectTags(const vpImage<unsigned char> &I, const CalibrationTarget &t)
{
  TargetObservation obs;
  vpDetectorAprilTag detector(vispFamily(t.family));
  detector.detect(I);
  const std::vector<int> ids = detector.getTagsId();
  const std::vector<std::vector<vpImagePoint>> corners = detector.getTagsCorners();
  auto add = [&](const std::vector<vpImagePoint> &px, const std::array<std::array<double, 3>, 4> &board, int id) {
    for (size_t k = 0; k < 4; ++k) {
      obs.pixels.emplace_back(px[k].get_i() + kAprilTagPixelOffset, px[k].get_j() + kAprilTagPixelOffset);
      obs.boardPoints.push_back(board[k]);
    }
    obs.tagIds.push_back(id);
  };
  if (t.tags.empty()) {
    if (ids.size() != 1) {
      obs.reason = ids.empty() ? "no AprilTag found" : std::to_string(ids.size()) + " AprilTags found, expected one";
      return obs;
    }
    add(corners[0], uprightTagCorners(0, 0, t.tagSize), ids[0]);
  } else {
    std::map<int, const BoardTag *> byId;
    for (const BoardTag &b : t.tags)
      byId[b.id] = &b;
    for (size_t i = 0; i < ids.size() && i < corners.size(); ++i) {
      const auto it = byId.find(ids[i]);
      if (it != byId.end() && corners[i].size() == 4)
        add(corners[i], it->second->corners, ids[i]);
    }
    if (obs.tagIds.empty()) {
      obs.reason = ids.empty() ? "no AprilTag found"
                               : "no tag of the board found (" + std::to_string(ids.size()) + " tag(s) of other ids)";
      obs.pixels.clear();
      obs.boardPoints.clear();
      return obs;
    }
  }
  obs.found = true;
  return obs;
}

} // namespace

TargetObservation detectTarget(const vpImage<unsigned char> &I, const CalibrationTarget &target)
{
  return target.kind == TargetKind::Chessboard ? detectChessboard(I, target) : detectTags(I, target);
}

} // namespace p2pvs
