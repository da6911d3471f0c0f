// SPDX-License-Identifier: GPL-2.0-or-later
#include "DetectionCovariance.h"

#include <algorithm>

namespace p2pvs
{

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

  S.topLeftCorner<3, 3>() = Jc * plane.covariance * Jc.transpose() + mouth.centreCovariance;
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
