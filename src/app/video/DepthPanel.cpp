// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/DepthPanel.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numeric>

#include <opencv2/imgproc.hpp>

namespace p2pvs
{

namespace
{
const cv::Scalar kOutline(0, 0, 0);
constexpr int kShift = 4; // sub-pixel bits for cv drawing: the overlay lands where overlay() says, not rounded twice
constexpr double kOne = 1 << kShift;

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

// Which source index each of n destination indices reads under cv::resize's nearest neighbour: asked of cv::resize
// itself, on a row of indices, so that the panel picks the very pixels it always did.
std::vector<int> nearestMap(unsigned int src, int dst)
{
  cv::Mat idx(1, static_cast<int>(src), CV_32SC1);
  std::iota(idx.ptr<int>(), idx.ptr<int>() + src, 0);
  cv::Mat out;
  cv::resize(idx, out, cv::Size(dst, 1), 0, 0, cv::INTER_NEAREST);
  return std::vector<int>(out.ptr<int>(), out.ptr<int>() + dst);
}
} // namespace

DepthPainter::DepthPainter(double near, double far) : m_lut(kStepEntry + 1)
{
  // Every millimetre value through the float conversion and the colour map the panel was first drawn with, once.
  cv::Mat mm(1, 65536, CV_16UC1);
  std::iota(mm.ptr<std::uint16_t>(), mm.ptr<std::uint16_t>() + 65536, std::uint16_t(0));
  cv::Mat metres, grey, colour;
  mm.convertTo(metres, CV_32FC1, 0.001);
  metres.convertTo(grey, CV_8UC1, 255.0 / (far - near), -255.0 * near / (far - near));
  cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);
  // As 32-bit words (little-endian: the pixel's B, G, R first), so that the colour pass stores a pixel in one write.
  const auto pack = [](const cv::Vec3b &c) {
    std::uint32_t w = 0;
    std::memcpy(&w, &c[0], 3);
    return w;
  };
  for (int i = 0; i < 65536; ++i)
    m_lut[i] = pack(colour.at<cv::Vec3b>(0, i));
  m_lut[0] = pack(kNoDepthColour);
  m_lut[kStepEntry] = pack(kDepthStepColour);
}

cv::Vec3b DepthPainter::colour(std::uint16_t mm) const
{
  cv::Vec3b c;
  std::memcpy(&c[0], &m_lut[mm], 3);
  return c;
}

void DepthPainter::resizeMaps(unsigned int srcW, unsigned int srcH, const cv::Size &dst)
{
  if (srcW == m_srcW && srcH == m_srcH && dst == m_dst)
    return;
  m_sx = nearestMap(srcW, dst.width);
  m_sy = nearestMap(srcH, dst.height);
  m_srcW = srcW;
  m_srcH = srcH;
  m_dst = dst;
  m_resized.resize(size_t(dst.width) * dst.height);
}

void DepthPainter::paint(const DepthImage &depth, cv::Mat &panel)
{
  CV_Assert(panel.type() == CV_8UC3 && !panel.empty());
  CV_Assert(depth.width > 0 && depth.height > 0 && depth.mm.size() == size_t(depth.width) * depth.height);
  const int W = panel.cols, H = panel.rows;
  resizeMaps(depth.width, depth.height, panel.size());
  for (int y = 0; y < H; ++y) {
    const std::uint16_t *src = depth.mm.data() + size_t(m_sy[size_t(y)]) * depth.width;
    std::uint16_t *dst = m_resized.data() + size_t(y) * W;
    for (int x = 0; x < W; ++x)
      dst[x] = src[m_sx[size_t(x)]];
  }
  colourPass(panel);
}

void DepthPainter::paint(const DepthImage &base, const DepthImage &detail, cv::Mat &panel)
{
  CV_Assert(panel.type() == CV_8UC3 && !panel.empty());
  CV_Assert(int(base.width) == panel.cols && int(base.height) == panel.rows && base.mm.size() == panel.total());
  CV_Assert(detail.width > 0 && detail.height > 0 && detail.mm.size() == size_t(detail.width) * detail.height);
  const int W = panel.cols;
  resizeMaps(detail.width, detail.height, panel.size());
  std::copy(base.mm.begin(), base.mm.end(), m_resized.begin());
  // The maps never decrease: the panel's columns (rows) that read the window's are one run.
  const ImageWindow w = detail.window ? *detail.window : ImageWindow::all(detail.width, detail.height);
  const auto first = [](const std::vector<int> &map, unsigned int i) {
    return static_cast<int>(std::lower_bound(map.begin(), map.end(), static_cast<int>(i)) - map.begin());
  };
  const int x0 = first(m_sx, w.u0), x1 = first(m_sx, w.u1()), y0 = first(m_sy, w.v0), y1 = first(m_sy, w.v1());
  for (int y = y0; y < y1; ++y) {
    const std::uint16_t *src = detail.mm.data() + size_t(m_sy[size_t(y)]) * detail.width;
    std::uint16_t *dst = m_resized.data() + size_t(y) * W;
    for (int x = x0; x < x1; ++x)
      dst[x] = src[m_sx[size_t(x)]];
  }
  colourPass(panel);
}

namespace
{
// Whether each pixel of columns [1, W - 1) of a row is on a step: no reflection, no branch, vector code.
void stepRow(const std::uint16_t *up, const std::uint16_t *mid, const std::uint16_t *down, int W, std::uint8_t *steps)
{
  for (int x = 1; x < W - 1; ++x) {
    const int gx = (int(up[x + 1]) - int(up[x - 1])) + 2 * (int(mid[x + 1]) - int(mid[x - 1])) +
                   (int(down[x + 1]) - int(down[x - 1]));
    const int gy =
        (int(down[x - 1]) - int(up[x - 1])) + 2 * (int(down[x]) - int(up[x])) + (int(down[x + 1]) - int(up[x + 1]));
    steps[x] = static_cast<std::uint8_t>(std::abs(gx) + std::abs(gy) > DepthPainter::kStepSum);
  }
}
} // namespace

void DepthPainter::colourPass(cv::Mat &panel)
{
  const int W = panel.cols, H = panel.rows;
  m_steps.resize(size_t(W));
  // Reflected borders (BORDER_REFLECT_101): the row or column before the first is the second; one alone is its own.
  const auto reflect = [](int i, int n) { return n == 1 ? 0 : i < 0 ? 1 : i >= n ? n - 2 : i; };
  const auto stepAt = [&](const std::uint16_t *up, const std::uint16_t *mid, const std::uint16_t *down, int x) {
    const int l = reflect(x - 1, W), r = reflect(x + 1, W);
    const int gx = (up[r] - up[l]) + 2 * (mid[r] - mid[l]) + (down[r] - down[l]);
    const int gy = (down[l] - up[l]) + 2 * (down[x] - up[x]) + (down[r] - up[r]);
    return static_cast<std::uint8_t>(std::abs(gx) + std::abs(gy) > kStepSum);
  };
  for (int y = 0; y < H; ++y) {
    const std::uint16_t *up = m_resized.data() + size_t(reflect(y - 1, H)) * W;
    const std::uint16_t *mid = m_resized.data() + size_t(y) * W;
    const std::uint16_t *down = m_resized.data() + size_t(reflect(y + 1, H)) * W;
    std::uint8_t *steps = m_steps.data();
    stepRow(up, mid, down, W, steps);
    steps[0] = stepAt(up, mid, down, 0);
    steps[W - 1] = stepAt(up, mid, down, W - 1);
    // Four bytes a pixel from the packed table, each store's fourth byte overwritten by the next pixel's; the last
    // pixel of the row in three, so that nothing past the panel's row is written.
    std::uint8_t *out = panel.ptr<std::uint8_t>(y);
    const std::uint32_t *lut = m_lut.data();
    const auto packed = [&](int x) { return lut[steps[x] && mid[x] != 0 ? kStepEntry : mid[x]]; };
    for (int x = 0; x < W - 1; ++x) {
      const std::uint32_t c = packed(x);
      std::memcpy(out + 3 * x, &c, 4);
    }
    const std::uint32_t c = packed(W - 1);
    std::memcpy(out + 3 * (W - 1), &c, 3);
  }
}

void DepthPainter::paint(const IdealFrame &frame, cv::Mat &panel)
{
  m_rounded.width = frame.width;
  m_rounded.height = frame.height;
  m_rounded.mm.resize(frame.depth.size());
  for (size_t i = 0; i < frame.depth.size(); ++i) {
    const float d = frame.depth[i];
    m_rounded.mm[i] = d > 0 ? static_cast<std::uint16_t>(std::min(65535.0f, std::round(1000.0f * d))) : 0;
  }
  paint(m_rounded, panel);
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
