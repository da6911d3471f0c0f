// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include <p2pvs/features/vpFeaturePointToPlane.h>
#include <p2pvs/sim/D435.h>

namespace p2pvs
{

//! Overlay colours (BGR): neither occurs in the turbo colour map, so they stand out on any depth.
const cv::Scalar kMeasuredOverlay(255, 255, 255); //!< the measured hole: crosses on p1, p2 and the axis p1-p2
const cv::Scalar kDesiredOverlay(255, 0, 255);    //!< the desired axis beside them
//! Radius (px) of the ring around each measured point: it grows with the panel, so it frames the hole (some 24 px
//! across at the goal in a 576 px wide panel) instead of covering its rim.
inline int pointRing(int panelWidth)
{
  return std::max(6, panelWidth / 36);
}
//! Radius (px) of the ring around the desired axis's end next to p1: wider, so that at the goal the rings nest.
inline int desiredRing(int panelWidth)
{
  return pointRing(panelWidth) * 3 / 2;
}

//! Colour of a depth step (the hole's rim, the wall's edges) and of no depth.
const cv::Vec3b kDepthStepColour(40, 40, 40);
const cv::Vec3b kNoDepthColour(0, 0, 0);

/*!
  The depth panel's picture of a depth image, drawn in one pass a pixel:
  - the colour of every depth a DepthImage can hold (mm) over a fixed range [near, far] for the whole video, read
    from one table of 65536 entries (turbo: near blue, far red; 0 mm, no depth, black), so that colours mean the
    same distance in every frame;
  - the image resized to the panel by nearest neighbour (no invented depths at the hole's rim);
  - depth steps darkened: with the 3x3 Sobel derivatives normalised to metres a pixel (their weights sum to 8),
  \f[ \frac{|G_x| + |G_y|}{8} > 0.02~\mathrm{m} \iff |G_x| + |G_y| > 160~\mathrm{mm} \f]
  in whole millimetres, with the image's border reflected as OpenCV's default (BORDER_REFLECT_101) does. The colours
  alone hardly tell a 50 mm bore from the wall.
  The table and the resize maps are made once; nothing is allocated per frame once the sizes have been seen.
*/
class DepthPainter
{
public:
  DepthPainter(double near, double far);

  //! Paints `depth` onto `panel` (CV_8UC3, any size; a view into the video frame).
  void paint(const DepthImage &depth, cv::Mat &panel);
  /*!
    Paints `base`, a depth image of the panel's own size (the camera's image rendered at the panel's resolution),
    with `detail`'s pixels laid over it where `detail` was computed (its window: the loop's search window): there
    the panel reads what paint(detail, panel) would, elsewhere `base` pixel for pixel. The steps are found on the
    combined picture, as on a resized one.
  */
  void paint(const DepthImage &base, const DepthImage &detail, cv::Mat &panel);
  //! The same from metric depth (0 = none), rounded to the millimetre first.
  void paint(const IdealFrame &frame, cv::Mat &panel);

  //! The colour of `mm` away from any step.
  cv::Vec3b colour(std::uint16_t mm) const;

  //! Steps above this sum of absolute Sobel derivatives (mm) are darkened.
  static constexpr int kStepSum = 160;

private:
  void resizeMaps(unsigned int srcW, unsigned int srcH, const cv::Size &dst);
  //! m_resized's pixels in colour (steps darkened) onto the panel.
  void colourPass(cv::Mat &panel);

  //! The colour of each mm (B, G, R in the low three bytes of a word), and the steps' colour at kStepEntry.
  std::vector<std::uint32_t> m_lut;
  static constexpr size_t kStepEntry = 65536;
  std::vector<int> m_sx, m_sy; //!< source column / row of each panel column / row
  unsigned int m_srcW = 0, m_srcH = 0;
  cv::Size m_dst;
  std::vector<std::uint16_t> m_resized; //!< the depth at the panel's size, mm
  std::vector<std::uint8_t> m_steps;    //!< a row's step flags
  DepthImage m_rounded;                 //!< an IdealFrame's depth in mm
};

/*!
  Draws vpFeaturePointToPlane::overlay(cam) onto the panel: points scaled by `scale` from the camera's pixels to
  the panel's (the panel may be smaller than the camera image). Nothing of the feature's math is redone here.
*/
void drawFeatureOverlay(cv::Mat &panel, const vpFeaturePointToPlane::Overlay &overlay, double scale);

//! A camera pixel (u, v) as a panel pixel, the same mapping drawFeatureOverlay uses.
cv::Point2d overlayPixel(const vpImagePoint &ip, double scale);

} // namespace p2pvs
