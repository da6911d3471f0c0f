// SPDX-License-Identifier: GPL-2.0-or-later
#include "FlyingRimCovariance.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "AxisBasis.h"

namespace p2pvs
{

EdgeOnlyRimModel edgeOnlyRimModel(const HoleDetectorParams &params)
{
  EdgeOnlyRimModel m;
  m.openingSigmas = params.openingSigmas;
  m.noise = params.noise;
  m.flyingFraction = params.flyingFraction;
  m.flyingJump = params.flyingJump;
  m.grazingLimit = params.grazingLimit;
  return m;
}

EdgeOnlyRimTerm edgeOnlyRimTerm(const std::vector<RimPoint> &rim, const std::vector<int> &cluster,
                                const Eigen::Vector3d &n, const RimCircle &circle, double thresholdPixels,
                                const EdgeOnlyRimModel &model)
{
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> basis = basisAcross(n);
  const Eigen::Vector3d &e1 = basis.first, &e2 = basis.second;
  const double threshold = thresholdPixels * circle.footprint;
  const bool pinned = circle.radiusPinned;
  const double f = model.flyingFraction;
  // A flown wall pixel beside the rim reads a depth drawn between the wall's and the far surface's, on the hidden side
  // the bore's far side, 2R / tan(alpha) behind the wall; beyond the labels' threshold it is an opening pixel and
  // moves its pair out by one pixel. With the wall on three or four of its sides it opens nothing round it
  // (unfattenOpenings), and a flown fattened pixel changes nothing: one pixel, at the pair alone.
  const Eigen::Vector3d sight = circle.centre.normalized();
  const double tanSight = (sight - sight.dot(n) * n).norm() / std::max(1e-9, std::abs(sight.dot(n)));
  const double tauCentre = openingThreshold(model.openingSigmas, model.noise, circle.centre.z());
  const double mu = f * std::clamp(1 - tauCentre * tanSight / (2 * circle.radius), 0.0, 1.0), m2 = mu;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), spread = Eigen::Matrix3d::Zero();
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  int inliers = 0;
  EdgeOnlyRimTerm term;
  term.pattern.assign(cluster.size(), 0.0);
  std::vector<Eigen::Vector3d> jacobians(cluster.size(), Eigen::Vector3d::Zero());
  std::vector<bool> on(cluster.size(), false);
  std::vector<double> residuals(cluster.size(), 0.0);
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    const int i = cluster[k];
    const RimPoint &q = rim[i];
    const Eigen::Vector3d d3 = q.p - circle.centre;
    const Eigen::Vector2d d(d3.dot(e1), d3.dot(e2));
    const double rho = d.norm();
    if (!(rho > 0) || std::abs(rho - circle.radius) > threshold)
      continue;
    const Eigen::Vector3d u = (d.x() * e1 + d.y() * e2) / rho;
    const Eigen::Vector3d ray = q.onEdge.normalized();
    const double along = std::abs(ray.dot(n));
    if (!(along > 0))
      continue;
    const double tanRadial = (ray - ray.dot(n) * n).dot(u) / along;
    const double tau = openingThreshold(model.openingSigmas, model.noise, q.onEdge.z());
    const double incidence = (ray - ray.dot(n) * n).dot(u); // the cosine at the bore's side, seen along the ray
    double delta = tanRadial > 0 && incidence >= std::cos(model.grazingLimit) ? -tau * tanRadial : 0.0;
    const bool flies = !(tanRadial > 0) || tau + 0.5 * circle.footprint / tanRadial > model.flyingJump;
    const double length = std::abs(q.toOpening.dot(u));
    double variance = 0;
    if (flies && f > 0) {
      delta += mu * length;
      variance = (m2 - mu * mu) * length * length;
    }
    const Eigen::Vector3d J(-d.x() / rho, -d.y() / rho, pinned ? 0.0 : -1.0);
    residuals[k] = rho - circle.radius;
    jacobians[k] = J;
    term.pattern[k] = delta;
    on[k] = true;
    A += J * J.transpose();
    shift += J * delta;
    spread += variance * J * J.transpose();
    ++inliers;
  }
  if (pinned)
    A(2, 2) = 1; // the radius's row is empty
  if (inliers <= (pinned ? 2 : 3)) {
    term.pattern.assign(cluster.size(), 0.0);
    return term;
  }
  const Eigen::Matrix3d inverse = A.inverse();
  if (!inverse.allFinite()) {
    term.pattern.assign(cluster.size(), 0.0);
    return term;
  }
  // The fit's Gauss-Newton step for residuals moved by delta is -A^{-1} sum J delta.
  const Eigen::Vector3d step = -inverse * shift;
  const Eigen::Vector2d bias = step.head<2>();
  for (std::size_t k = 0; k < cluster.size(); ++k)
    if (on[k])
      term.pattern[k] += jacobians[k].dot(step);
  const Eigen::Matrix2d S = (inverse * spread * inverse).topLeftCorner<2, 2>();
  // The fit's residual scale took the model's pattern for noise: what it added, s^2 less the scale of the residuals
  // less the pattern, times the centre's block of A^{-1} (the fit's weights are alike on a rim of pixel edges).
  double squares = 0, left = 0;
  for (std::size_t k = 0; k < cluster.size(); ++k)
    if (on[k]) {
      squares += residuals[k] * residuals[k];
      left += (residuals[k] - term.pattern[k]) * (residuals[k] - term.pattern[k]);
    }
  const int dof = pinned ? 2 : 3;
  const Eigen::Matrix2d scaleExcess = std::max(0.0, squares - left) / (inliers - dof) * inverse.topLeftCorner<2, 2>();

  Eigen::Matrix<double, 3, 2> E;
  E << e1, e2;
  term.covariance = E * (bias * bias.transpose() + S) * E.transpose();
  term.spread = E * S * E.transpose();
  term.fitScaleExcess = E * scaleExcess * E.transpose();
  term.centreShift = E * bias;
  term.radiusShift = pinned ? 0.0 : step.z();
  return term;
}

Eigen::Matrix3d edgeOnlyRimShare(const EdgeOnlyRimTerm &term, const Eigen::Matrix3d &sectors)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> beyond(term.spread - sectors);
  return term.covariance - term.spread - term.fitScaleExcess +
         beyond.eigenvectors() * beyond.eigenvalues().cwiseMax(0.0).asDiagonal() * beyond.eigenvectors().transpose();
}

} // namespace p2pvs
