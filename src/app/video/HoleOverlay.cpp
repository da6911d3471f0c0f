// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/HoleOverlay.h"

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace p2pvs
{

namespace
{

Eigen::Vector3d vec(const vpTranslationVector &t)
{
  return {t[0], t[1], t[2]};
}

//! The circle of radius r about c in the plane normal to n, as panel pixels; empty when a point is behind the camera.
std::vector<cv::Point> projectedCircle(const Eigen::Vector3d &c, const Eigen::Vector3d &n, double r,
                                       const CameraIntrinsics &K, double scale)
{
  const Eigen::Vector3d a = n.normalized();
  const Eigen::Vector3d e1 =
      (std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(a).normalized();
  const Eigen::Vector3d e2 = a.cross(e1);
  std::vector<cv::Point> out;
  constexpr int kPoints = 72;
  for (int k = 0; k < kPoints; ++k) {
    const double t = 2 * M_PI * k / kPoints;
    const Eigen::Vector3d p = c + r * (std::cos(t) * e1 + std::sin(t) * e2);
    if (!(p.z() > 0))
      return {};
    // Pixel centres to pixel centres, as overlayPixel does.
    const double u = (K.fx * p.x() / p.z() + K.cx + 0.5) * scale - 0.5;
    const double v = (K.fy * p.y() / p.z() + K.cy + 0.5) * scale - 0.5;
    out.emplace_back(cvRound(u), cvRound(v));
  }
  return out;
}

void polyline(cv::Mat &panel, const std::vector<cv::Point> &pts, const cv::Scalar &colour, int thickness,
              bool outline = true)
{
  if (pts.empty())
    return;
  // A dark outline first, so that a white ring stays visible on the light (far, red) depths too.
  if (outline)
    cv::polylines(panel, pts, true, cv::Scalar(0, 0, 0), thickness + 2, cv::LINE_AA);
  cv::polylines(panel, pts, true, colour, thickness, cv::LINE_AA);
}

void text(cv::Mat &panel, const std::string &line, int row, double fontScale)
{
  const cv::Point at(8, 8 + cvRound((20 + 24 * row) * fontScale));
  cv::putText(panel, line, at, cv::FONT_HERSHEY_SIMPLEX, fontScale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(panel, line, at, cv::FONT_HERSHEY_SIMPLEX, fontScale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

} // namespace

std::string holeOverlayCaption(const HoleDetection &d, const HolePriors &priors)
{
  std::string name = "the target";
  if (priors.target < priors.holes.size())
    name = priors.holes[priors.target].name.empty() ? "hole " + std::to_string(priors.target)
                                                    : priors.holes[priors.target].name;
  int inGate = 0;
  for (const HoleOpening &o : d.openings)
    inGate += o.inTargetGate;
  const std::string verdict = d.found ? "found" : toString(d.failure);
  return "target " + name + ": " + verdict + " (" + std::to_string(d.openings.size()) + " openings, " +
         std::to_string(inGate) + " in its gate)";
}

void drawHoleShapes(cv::Mat &panel, const HoleDetection &d, const HolePriors &priors, const CameraIntrinsics &K,
                    double scale)
{
  for (std::size_t i = 0; i < priors.holes.size(); ++i) {
    const HolePrior &p = priors.holes[i];
    const Eigen::Vector3d c(p.cMh[0][3], p.cMh[1][3], p.cMh[2][3]), n(p.cMh[0][2], p.cMh[1][2], p.cMh[2][2]);
    if (i == priors.target) {
      polyline(panel, projectedCircle(c, n, 0.5 * p.diameter, K, scale), kTargetOverlay, 2);
      polyline(panel, projectedCircle(c, n, 0.5 * p.diameter + p.centreBound, K, scale), kTargetOverlay, 1);
    } else {
      polyline(panel, projectedCircle(c, n, 0.5 * p.diameter, K, scale), kOtherPriorOverlay, 1, false);
    }
  }
  const Eigen::Vector3d chosen = vec(d.rimCentre);
  for (const HoleOpening &o : d.openings) {
    const bool returned = d.found && (vec(o.centre) - chosen).norm() < 1e-9;
    polyline(panel, projectedCircle(vec(o.centre), vec(o.normal), 0.5 * o.diameter, K, scale), kOpeningOverlay,
             returned ? 3 : 1);
    if (returned) {
      const std::vector<cv::Point> centre = projectedCircle(vec(o.centre), vec(o.normal), 1e-6, K, scale);
      if (!centre.empty()) {
        const cv::Point q = centre.front();
        const int s = std::max(4, panel.cols / 120);
        cv::line(panel, q - cv::Point(s, 0), q + cv::Point(s, 0), kOpeningOverlay, 2);
        cv::line(panel, q - cv::Point(0, s), q + cv::Point(0, s), kOpeningOverlay, 2);
      }
    }
  }
}

void drawHoleOverlay(cv::Mat &panel, const HoleDetection &d, const HolePriors &priors, const CameraIntrinsics &K,
                     double scale)
{
  drawHoleShapes(panel, d, priors, K, scale);
  const double fontScale = std::max(0.4, panel.cols / 1600.0);
  text(panel, holeOverlayCaption(d, priors), 0, fontScale);
  text(panel, "white: openings found (thick: returned); magenta: the target's predicted mouth, its gate's reach", 1,
       fontScale);
  text(panel, "grey: the other declared holes, predicted", 2, fontScale);
}

} // namespace p2pvs
