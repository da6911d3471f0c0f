// SPDX-License-Identifier: GPL-2.0-or-later
#include "DetectionCovariance.h"

#include <algorithm>
#include <cmath>

namespace p2pvs
{

namespace
{

/*!
  The variance (m^2) of the wall's offset from the depth's two quantisers, which the plane fit cannot see. The D4
  matcher reports disparities on a 1/32 px grid (docs/d435.md#disparity-and-depth-steps), so the depths it can
  report are a discrete set, written in 1 mm units: each reportable depth z_k has a fixed rounding error e_k, and the
  noise (0.08 px of disparity, 2.56 grid steps) does not dither a rounding of a discrete set. A wall seen at one
  depth averages e_k over the levels its noise spreads over, with Gaussian weights w_k: a systematic offset of
  variance (u^2 / 12) sum w_k^2 = (u^2 / 12) (step / subpixel) / (2 sqrt(pi)), 0.096 mm RMS for u = 1 mm, the same at
  every range (the levels' spacing and the noise both grow as z^2). Measured on the simulated D435 with the step:
  -0.07, +0.02, +0.11, -0.01, -0.20, +0.14 mm at 0.4 to 1.0 m (RMS 0.11 mm). A wall whose true depth spans D across the
  view averages the bias's phases too, by about sigma_z / D: D is read from the far depth zFar above the centroid
  (a 90th percentile, 0.8 of a uniform spread's half-width) beyond the noise's own 1.28 sigma_z (the plane's rms).
*/
double quantisedOffsetVariance(const WallPlane &plane)
{
  constexpr double kUnit = 0.001, kStepOverSubpixel = (1.0 / 32) / 0.08;
  const double frontal = kUnit * kUnit / 12 * kStepOverSubpixel / (2 * std::sqrt(M_PI));
  const double sigma = std::max(plane.rms, 1e-4);
  const double spread = 2.5 * std::max(0.0, plane.zFar - plane.centroid.z() - 1.28 * sigma);
  return frontal * sigma / (sigma + spread);
}

} // namespace

Eigen::Matrix<double, 6, 6> detectionCovariance(const WallPlane &plane, const RimCircle &mouth, AxisSource source,
                                                const BoreAxis *bore, MouthSource mouthSource, double coneHalfAngle,
                                                const MouthAcrossBore *across)
{
  Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
  if (mouthSource == MouthSource::RimAcrossBore && bore && across && source == AxisSource::Bore) {
    const Eigen::Vector3d &a = bore->axis;
    const double na = std::max(0.2, plane.n.dot(a));
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * plane.n.transpose() / na;
    const Eigen::Vector3d r = across->centre.normalized();
    const double incidence = std::max(0.2, plane.n.dot(r));
    const Eigen::Matrix3d Jc = r / incidence * plane.heightJacobian(across->centre);
    const double l = across->lever;
    S.topLeftCorner<3, 3>() = Jc * plane.covariance * Jc.transpose() +
                              P * (across->section.centreCovariance + l * l * bore->axisCovariance) * P.transpose();
    S.topRightCorner<3, 3>() = -l * P * bore->axisCovariance;
    S.bottomLeftCorner<3, 3>() = S.topRightCorner<3, 3>().transpose();
    S.bottomRightCorner<3, 3>() = bore->axisCovariance;
    return S;
  }
  if (mouthSource == MouthSource::Bore && bore && source == AxisSource::Bore) {
    const Eigen::Vector3d &a = bore->axis;
    const double na = std::max(0.2, plane.n.dot(a));
    const Eigen::Matrix3d Ja = a / na * plane.heightJacobian(bore->mouth);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * plane.n.transpose() / na;
    S.topLeftCorner<3, 3>() = Ja * plane.covariance * Ja.transpose() + P * bore->mouthCovariance * P.transpose();
    S.topRightCorner<3, 3>() = P * bore->mouthAxisCovariance;
    S.bottomLeftCorner<3, 3>() = S.topRightCorner<3, 3>().transpose();
    S.bottomRightCorner<3, 3>() = bore->axisCovariance;
    return S;
  }
  const Eigen::Vector3d r = mouth.centre.normalized();
  const double incidence = std::max(0.2, plane.n.dot(r)); // the detector sees no wall beyond 78 degrees
  const Eigen::Matrix3d Jc = r / incidence * plane.heightJacobian(mouth.centre);
  Eigen::Matrix3d Jz;
  Jz << plane.e1, plane.e2, Eigen::Vector3d::Zero();

  S.topLeftCorner<3, 3>() = Jc * plane.covariance * Jc.transpose() + mouth.centreCovariance +
                            quantisedOffsetVariance(plane) / (incidence * incidence) * r * r.transpose();
  if (source == AxisSource::Bore && bore) {
    S.bottomRightCorner<3, 3>() = bore->axisCovariance;
  } else {
    S.bottomRightCorner<3, 3>() = Jz * plane.covariance * Jz.transpose();
    S.topRightCorner<3, 3>() = Jc * plane.covariance * Jz.transpose();
    S.bottomLeftCorner<3, 3>() = S.topRightCorner<3, 3>().transpose();
    if (source == AxisSource::Unknown)
      S.bottomRightCorner<3, 3>() +=
          coneHalfAngle * coneHalfAngle / 4 * (Eigen::Matrix3d::Identity() - plane.n * plane.n.transpose());
  }
  return S;
}

} // namespace p2pvs
