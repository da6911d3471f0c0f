// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <algorithm>

#include <algorithm>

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

//! Depth (CV_32FC1, metres, 0 = none) from an ideal render.
cv::Mat depthMetres(const IdealFrame &frame);
//! Depth (CV_32FC1, metres, 0 = none) from a D435 image.
cv::Mat depthMetres(const DepthImage &image);

/*!
  Colour-maps depth (turbo: near blue, far red) over a fixed range [near, far] for the whole video, so that colours
  mean the same distance in every frame; no depth is black. Resized (nearest) to `size` when that differs.
*/
cv::Mat colourMapDepth(const cv::Mat &depthM, double near, double far, const cv::Size &size);

/*!
  Draws vpFeaturePointToPlane::overlay(cam) onto the panel: points scaled by `scale` from the camera's pixels to
  the panel's (the panel may be smaller than the camera image). Nothing of the feature's math is redone here.
*/
void drawFeatureOverlay(cv::Mat &panel, const vpFeaturePointToPlane::Overlay &overlay, double scale);

//! A camera pixel (u, v) as a panel pixel, the same mapping drawFeatureOverlay uses.
cv::Point2d overlayPixel(const vpImagePoint &ip, double scale);

} // namespace p2pvs
