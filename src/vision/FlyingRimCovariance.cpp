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
  m.fatteningRadius = params.fattening.radiusPixels;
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
  const double f = model.flyingFraction, r = model.fatteningRadius;
  // A flying pixel's depth is drawn between the wall's and the far surface's: on the hidden side, the bore's far side
  // across the mouth, 2R / tan(alpha) behind the wall. It reads far (a jump behind the wall, and the undoing opens
  // the (2r + 1)^2 square about it) with probability p; else it is only an opening pixel.
  const Eigen::Vector3d sight = circle.centre.normalized();
  const double tanSight = (sight - sight.dot(n) * n).norm() / std::max(1e-9, std::abs(sight.dot(n)));
  const double p = std::clamp(1 - model.flyingJump * tanSight / (2 * circle.radius), 0.0, 1.0);
  // A pair is moved out by the largest of the bumps that reach it: 1 + r where a wall pixel within r along the rim
  // flew far, else 1 where a fattened pixel did, else 1 where the wall pixel flew to an opening depth short of far.
  const double w = 2 * r + 1, far = p * f;
  const double wall = 1 - std::pow(1 - far, w), fattened = (1 - wall) * (1 - std::pow(1 - far, w));
  const double near = (1 - wall) * (1 - fattened) * (1 - p) * f;
  const double mu = r > 0 ? (1 + r) * wall + fattened + near : f;
  const double m2 = r > 0 ? (1 + r) * (1 + r) * wall + fattened + near : f;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), spread = Eigen::Matrix3d::Zero();
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  int inliers = 0;
  EdgeOnlyRimTerm term;
  term.pattern.assign(cluster.size(), 0.0);
  std::vector<Eigen::Vector3d> jacobians(cluster.size(), Eigen::Vector3d::Zero());
  std::vector<bool> on(cluster.size(), false);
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
    const double tau = model.openingSigmas * model.noise.sigma(q.onEdge.z()) + model.noise.quantisation;
    const double incidence = (ray - ray.dot(n) * n).dot(u); // the cosine at the bore's side, seen along the ray
    double delta = tanRadial > 0 && incidence >= std::cos(model.grazingLimit) ? -tau * tanRadial : 0.0;
    const bool flies = !(tanRadial > 0) || tau + 0.5 * circle.footprint / tanRadial > model.flyingJump;
    const double length = std::abs(q.toOpening.dot(u));
    double variance = 0;
    if (flies && f > 0) {
      delta += mu * length;
      variance = w * (m2 - mu * mu) * length * length;
    }
    const Eigen::Vector3d J(-d.x() / rho, -d.y() / rho, pinned ? 0.0 : -1.0);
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

  Eigen::Matrix<double, 3, 2> E;
  E << e1, e2;
  term.covariance = E * (bias * bias.transpose() + S) * E.transpose();
  term.spread = E * S * E.transpose();
  term.centreShift = E * bias;
  term.radiusShift = pinned ? 0.0 : step.z();
  return term;
}

Eigen::Matrix3d edgeOnlyRimShare(const EdgeOnlyRimTerm &term, const Eigen::Matrix3d &sectors)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> beyond(term.spread - sectors);
  return term.covariance - term.spread +
         beyond.eigenvectors() * beyond.eigenvalues().cwiseMax(0.0).asDiagonal() * beyond.eigenvectors().transpose();
}

} // namespace p2pvs
