// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include <p2pvs/vision/CameraIntrinsics.h>
#include <p2pvs/vision/HoleDetection.h>
#include <p2pvs/vision/HolePriors.h>

namespace p2pvs
{

//! Overlay colours (BGR), none of them in the turbo colour map's range of hues at full saturation.
const cv::Scalar kOpeningOverlay(255, 255, 255);    //!< every opening the detector found: its rim circle
const cv::Scalar kTargetOverlay(255, 0, 255);       //!< the target's predicted mouth, and its gate's reach
const cv::Scalar kOtherPriorOverlay(150, 150, 150); //!< the other declared holes' predicted mouths

/*!
  The part's holes on a depth panel (docs/detector.md#the-right-hole): each opening the detector found as its rim
  circle (white; the one returned thicker, with a cross on its centre), the target's predicted mouth at its declared
  diameter and, thinner, the circle of the gate's reach (the declared radius plus centreBound), both magenta; the other
  declared holes' predictions in grey. Circles are drawn in their own plane, projected through the intrinsics, then
  scaled by `scale` (panel pixels per camera pixel). A caption at the top left names the target and the verdict.
*/
void drawHoleOverlay(cv::Mat &panel, const HoleDetection &detection, const HolePriors &priors,
                     const CameraIntrinsics &intrinsics, double scale);

//! drawHoleOverlay's circles and cross without its caption (the servo video writes its own lines on the panel).
void drawHoleShapes(cv::Mat &panel, const HoleDetection &detection, const HolePriors &priors,
                    const CameraIntrinsics &intrinsics, double scale);

//! The caption drawHoleOverlay writes: "target bolt 3: found (2 openings in view, 1 in its gate)", "... ambiguous".
std::string holeOverlayCaption(const HoleDetection &detection, const HolePriors &priors);

} // namespace p2pvs
