// SPDX-License-Identifier: GPL-2.0-or-later
// The depth panel's one-pass painter against the chain of OpenCV calls it replaced (float metres, nearest resize,
// convertTo, turbo colour map, Sobel steps), kept here as the reference.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "video/DepthPanel.h"

using namespace p2pvs;

namespace
{

constexpr double kNear = 0.3, kFar = 1.6;

// The panel as it was first drawn, call by call.
cv::Mat reference(const DepthImage &image, const cv::Size &size)
{
  cv::Mat mm(static_cast<int>(image.height), static_cast<int>(image.width), CV_16UC1,
             const_cast<std::uint16_t *>(image.mm.data()));
  cv::Mat depthM;
  mm.convertTo(depthM, CV_32FC1, 0.001);
  cv::Mat d = depthM;
  if (d.size() != size)
    cv::resize(depthM, d, size, 0, 0, cv::INTER_NEAREST);
  cv::Mat grey;
  d.convertTo(grey, CV_8UC1, 255.0 / (kFar - kNear), -255.0 * kNear / (kFar - kNear));
  cv::Mat out;
  cv::applyColorMap(grey, out, cv::COLORMAP_TURBO);
  cv::Mat gx, gy;
  cv::Sobel(d, gx, CV_32F, 1, 0, 3, 0.125);
  cv::Sobel(d, gy, CV_32F, 0, 1, 3, 0.125);
  cv::Mat step = cv::abs(gx) + cv::abs(gy) > 0.02f;
  out.setTo(cv::Scalar(40, 40, 40), step);
  out.setTo(cv::Scalar(0, 0, 0), d <= 0.0f);
  return out;
}

cv::Mat painted(DepthPainter &painter, const DepthImage &image, const cv::Size &size)
{
  // Painted into a view of a larger frame, as the composer does: the panel's stride is not its width.
  cv::Mat frame(size.height + 4, size.width + 6, CV_8UC3, cv::Scalar(1, 2, 3));
  cv::Mat panel = frame(cv::Rect(3, 2, size.width, size.height));
  painter.paint(image, panel);
  EXPECT_EQ(frame.at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3)) << "nothing outside the panel";
  return panel.clone();
}

} // namespace

TEST(DepthPanel, EveryDepthGetsTheColourOfTheFormulaItReplaced)
{
  // All 65536 millimetre values in one row, 1 mm apart: a gentle slope, no step, so every pixel shows its colour.
  DepthImage ramp;
  ramp.width = 65536;
  ramp.height = 1;
  ramp.mm.resize(65536);
  for (size_t i = 0; i < ramp.mm.size(); ++i)
    ramp.mm[i] = static_cast<std::uint16_t>(i);
  DepthPainter painter(kNear, kFar);
  const cv::Mat want = reference(ramp, cv::Size(65536, 1));
  const cv::Mat got = painted(painter, ramp, cv::Size(65536, 1));
  int differ = 0;
  for (int i = 0; i < 65536; ++i) {
    differ += want.at<cv::Vec3b>(0, i) != got.at<cv::Vec3b>(0, i);
    if (i > 0) {
      EXPECT_EQ(painter.colour(static_cast<std::uint16_t>(i)), want.at<cv::Vec3b>(0, i)) << i << " mm";
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(got.at<cv::Vec3b>(0, 0), kNoDepthColour);
  // The range's ends: blue-ish below near, red-ish beyond far, not the same colour.
  EXPECT_NE(painter.colour(300), painter.colour(1600));
  EXPECT_EQ(painter.colour(100), painter.colour(250)) << "clamped below near";
  EXPECT_EQ(painter.colour(60000), painter.colour(1700)) << "clamped beyond far";
}

TEST(DepthPanel, StepsHolesAndTheResizeAreThoseOfTheFormulaItReplaced)
{
  // A D435-sized frame: a slanted wall with a bore (a deep disc), blocks nearer and farther, holes without depth,
  // noise, on the full range of depths the video shows.
  const unsigned int W = 848, H = 480;
  DepthImage image;
  image.width = W;
  image.height = H;
  image.mm.resize(size_t(W) * H);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 2.0);
  for (unsigned int y = 0; y < H; ++y)
    for (unsigned int x = 0; x < W; ++x) {
      double mm = 400 + 1.5 * x + 0.4 * y + noise(rng);
      if (std::hypot(double(x) - 420, double(y) - 250) < 40)
        mm += 150; // the bore
      if (x > 600 && x < 700 && y > 50 && y < 150)
        mm -= 30 + 0.05 * x; // a step of about 6 cm
      if (x > 100 && x < 180 && y > 300 && y < 420 && (x + y) % 7 == 0)
        mm = 0; // stereo holes
      if (y < 20 && x > 800)
        mm = 0; // no depth at the corner
      image.mm[size_t(y) * W + x] = static_cast<std::uint16_t>(std::clamp(mm, 0.0, 65535.0));
    }
  DepthPainter painter(kNear, kFar);
  for (const cv::Size &size : {cv::Size(576, 326), cv::Size(848, 480), cv::Size(320, 181), cv::Size(1000, 566)}) {
    const cv::Mat want = reference(image, size), got = painted(painter, image, size);
    int differ = 0, steps = 0, none = 0;
    for (int y = 0; y < size.height; ++y)
      for (int x = 0; x < size.width; ++x) {
        const cv::Vec3b w = want.at<cv::Vec3b>(y, x), g = got.at<cv::Vec3b>(y, x);
        steps += w == kDepthStepColour;
        none += w == kNoDepthColour;
        if (w != g) {
          ++differ;
          // Only where the float and the millimetre sums of derivatives fall on the threshold itself.
          EXPECT_TRUE(w == kDepthStepColour || g == kDepthStepColour) << size << " at " << x << "," << y;
        }
      }
    EXPECT_GT(steps, 500) << size << ": the test needs steps";
    EXPECT_GT(none, 100) << size << ": the test needs pixels without depth";
    EXPECT_LE(differ, size.area() / 2000) << size;
  }
}

TEST(DepthPanel, AnIdealFrameIsPaintedAsItsDepthInMillimetres)
{
  IdealFrame f;
  f.width = 40;
  f.height = 30;
  f.depth.assign(1200, 0.0f);
  DepthImage mm;
  mm.width = 40;
  mm.height = 30;
  mm.mm.assign(1200, 0);
  for (size_t i = 0; i < 1200; ++i) {
    if (i % 11 == 0)
      continue;
    f.depth[i] = 0.5f + 0.0004f * float(i % 40) + (i / 40 > 15 ? 0.1f : 0.0f);
    mm.mm[i] = static_cast<std::uint16_t>(std::lround(1000.0 * f.depth[i]));
  }
  DepthPainter painter(kNear, kFar);
  cv::Mat a(30, 40, CV_8UC3), b(30, 40, CV_8UC3);
  painter.paint(f, a);
  painter.paint(mm, b);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(DepthPanel, APanelInsideTheVideoFrameWritesNoPixelOutsideIt)
{
  // The panel is a view into the frame, its rows followed by the next panel's pixels: painting touches none of them.
  DepthPainter painter(0.3, 1.4);
  DepthImage depth;
  depth.width = 90;
  depth.height = 50;
  std::mt19937 rng(3);
  depth.mm.resize(size_t(depth.width) * depth.height);
  for (auto &d : depth.mm)
    d = rng() % 5 == 0 ? 0 : std::uint16_t(300 + rng() % 1200);
  cv::Mat frame(80, 120, CV_8UC3, cv::Scalar(1, 2, 3));
  const cv::Rect inside(17, 9, 61, 37);
  cv::Mat panel = frame(inside);
  painter.paint(depth, panel);
  size_t strays = 0, painted = 0;
  for (int v = 0; v < frame.rows; ++v)
    for (int u = 0; u < frame.cols; ++u) {
      const bool in = inside.contains(cv::Point(u, v));
      const bool sentinel = frame.at<cv::Vec3b>(v, u) == cv::Vec3b(1, 2, 3);
      strays += !in && !sentinel;
      painted += in && !sentinel;
    }
  EXPECT_EQ(strays, 0u);
  EXPECT_EQ(painted, inside.area()); // (1, 2, 3) is no colour of the map's
}
