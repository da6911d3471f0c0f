// SPDX-License-Identifier: GPL-2.0-or-later
#include "RimSectorCovariance.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "AxisBasis.h"

namespace p2pvs
{

Eigen::Matrix3d rimSectorCovariance(const std::vector<RimPoint> &rim, const std::vector<int> &cluster,
                                    const Eigen::Vector3d &n, const RimCircle &circle, double thresholdPixels,
                                    const std::vector<double> *pattern)
{
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> basis = basisAcross(n);
  const Eigen::Vector3d &e1 = basis.first, &e2 = basis.second; // a lambda below captures them
  const double threshold = thresholdPixels * circle.footprint;
  // A held radius is no unknown of the fit: the centre's two only.
  const int p = circle.radiusPinned ? 2 : 3;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d s[kRimSectors];
  for (Eigen::Vector3d &g : s)
    g.setZero();
  double squares = 0;
  int inliers = 0;
  const auto flat = [&](const Eigen::Vector3d &q) {
    const Eigen::Vector3d d = q - circle.centre;
    return Eigen::Vector2d(d.dot(e1), d.dot(e2));
  };
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    const int i = cluster[k];
    Eigen::Vector2d d = flat(rim[i].p);
    if (rim[i].fromDepth && std::abs(d.norm() - circle.radius) > threshold) {
      const Eigen::Vector2d edge = flat(rim[i].onEdge);
      if (std::abs(edge.norm() - circle.radius) <= threshold)
        d = edge;
    }
    double r = d.norm() - circle.radius;
    if (!(d.norm() > 0) || std::abs(r) > threshold)
      continue;
    if (pattern)
      r -= (*pattern)[k];
    const Eigen::Vector3d J(-d.x() / d.norm(), -d.y() / d.norm(), p == 3 ? -1.0 : 0.0);
    A += J * J.transpose();
    const int g =
        std::clamp(static_cast<int>((std::atan2(d.y(), d.x()) + M_PI) / (2 * M_PI) * kRimSectors), 0, kRimSectors - 1);
    s[g] += J * r;
    squares += r * r;
    ++inliers;
  }
  if (p == 2)
    A(2, 2) = 1; // the radius's row is empty
  int sectors = 0;
  Eigen::Matrix3d meat = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d &g : s) {
    sectors += g.squaredNorm() > 0;
    meat += g * g.transpose();
  }
  if (inliers <= p || sectors < 2)
    return Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d inverse = A.inverse();
  if (!inverse.allFinite())
    return Eigen::Matrix3d::Zero();
  const Eigen::Matrix2d sandwich = (sectors / (sectors - 1.0) * inverse * meat * inverse).topLeftCorner<2, 2>();
  const Eigen::Matrix2d independent = (squares / (inliers - p) * inverse).topLeftCorner<2, 2>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(sandwich - independent);
  const Eigen::Matrix2d excess =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
  Eigen::Matrix<double, 3, 2> E;
  E << e1, e2;
  return E * excess * E.transpose();
}

} // namespace p2pvs
