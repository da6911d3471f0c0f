// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/DepthPanel.h"

#include <opencv2/imgproc.hpp>

namespace p2pvs
{

namespace
{
const cv::Scalar kOutline(0, 0, 0);
constexpr int kShift = 4; // sub-pixel bits for cv drawing: the overlay lands where overlay() says, not rounded twice
constexpr double kOne = 1 << kShift;
constexpr float kEdgeStep = 0.02f; // m per pixel: a step in depth, not a slanted surface seen at a grazing angle

cv::Point fixedPoint(const cv::Point2d &p)
{
  return {cvRound(p.x * kOne), cvRound(p.y * kOne)};
}

// Two passes: every black outline first, then every colour stroke, so that one mark's outline never cuts another.
void line(cv::Mat &img, const cv::Point2d &a, const cv::Point2d &b, const cv::Scalar &c, bool outline)
{
  cv::line(img, fixedPoint(a), fixedPoint(b), outline ? kOutline : c, outline ? 4 : 2, cv::LINE_AA, kShift);
}

// A ring framing a point rather than a cross covering it: the hole stays visible inside. Not anti-aliased, so the
// ring's pixels are exactly the overlay colour.
void ring(cv::Mat &img, const cv::Point2d &p, int radius, const cv::Scalar &c, bool outline)
{
  cv::circle(img, fixedPoint(p), radius << kShift, outline ? kOutline : c, outline ? 4 : 2, cv::LINE_8, kShift);
}
} // namespace

cv::Mat depthMetres(const IdealFrame &frame)
{
  cv::Mat m(static_cast<int>(frame.height), static_cast<int>(frame.width), CV_32FC1);
  std::copy(frame.depth.begin(), frame.depth.end(), m.ptr<float>());
  return m;
}

cv::Mat depthMetres(const DepthImage &image)
{
  cv::Mat mm(static_cast<int>(image.height), static_cast<int>(image.width), CV_16UC1,
             const_cast<std::uint16_t *>(image.mm.data()));
  cv::Mat m;
  mm.convertTo(m, CV_32FC1, 0.001);
  return m;
}

cv::Mat colourMapDepth(const cv::Mat &depthM, double near, double far, const cv::Size &size)
{
  cv::Mat d = depthM;
  if (d.size() != size)
    cv::resize(depthM, d, size, 0, 0, cv::INTER_NEAREST); // nearest: no invented depths at the hole's rim
  cv::Mat grey;
  d.convertTo(grey, CV_8UC1, 255.0 / (far - near), -255.0 * near / (far - near));
  cv::Mat out;
  cv::applyColorMap(grey, out, cv::COLORMAP_TURBO);
  // Depth steps (the hole's rim, the wall's edges) darkened: the colours alone hardly tell a 50 mm bore from the wall.
  cv::Mat gx, gy;
  cv::Sobel(d, gx, CV_32F, 1, 0, 3, 0.125);
  cv::Sobel(d, gy, CV_32F, 0, 1, 3, 0.125);
  cv::Mat step = cv::abs(gx) + cv::abs(gy) > kEdgeStep;
  out.setTo(cv::Scalar(40, 40, 40), step);
  out.setTo(cv::Scalar(0, 0, 0), d <= 0.0f);
  return out;
}

cv::Point2d overlayPixel(const vpImagePoint &ip, double scale)
{
  // ViSP's pixel (u, v) is the pixel's centre, as OpenCV's integer coordinates are: scaling maps centres to centres.
  return {(ip.get_u() + 0.5) * scale - 0.5, (ip.get_v() + 0.5) * scale - 0.5};
}

void drawFeatureOverlay(cv::Mat &panel, const vpFeaturePointToPlane::Overlay &overlay, double scale)
{
  const int rp = pointRing(panel.cols), rd = desiredRing(panel.cols);
  for (bool outline : {true, false}) {
    // The desired axis, with a wider ring where p1 should be: at convergence the two rings are concentric.
    for (const auto &l : overlay.desiredAxis) {
      line(panel, overlayPixel(l.first, scale), overlayPixel(l.second, scale), kDesiredOverlay, outline);
      ring(panel, overlayPixel(l.first, scale), rd, kDesiredOverlay, outline);
    }
    for (const auto &l : overlay.axis)
      line(panel, overlayPixel(l.first, scale), overlayPixel(l.second, scale), kMeasuredOverlay, outline);
    for (const auto &p : overlay.points)
      ring(panel, overlayPixel(p, scale), rp, kMeasuredOverlay, outline);
  }
}

} // namespace p2pvs
