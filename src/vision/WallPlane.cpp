// SPDX-License-Identifier: GPL-2.0-or-later
#include "WallPlane.h"

#include "DepthRounding.h"
#include "WallPull.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <limits>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/sac_model_plane.h>

namespace p2pvs
{

namespace
{

/*!
  The plane's covariance widened where its residuals say it is less certain than the noise model: a
  cluster-robust sandwich over square tiles g of the wall (tiles a side over the inliers' extent in (e1, e2)),
  \f[ \Sigma_r = \frac{G}{G - 1} A^{-1} \Big(\sum_g s_g s_g^\top\Big) A^{-1}, \qquad s_g = \sum_{i \in g} J_i^\top r_i,
  \f] which holds whatever the residuals' correlation within a tile (another surface's points caught by the inlier
  distance at the edge of the view, the depth step's moire on a smooth wall). With the model's covariance
  \f$ \Sigma_m = L L^\top \f$ and the eigenvalues lambda of \f$ L^{-1} \Sigma_r L^{-\top} \f$, each is replaced by
  max(1, lambda - 1): where the residuals agree with the model (lambda about 1, with its sampling scatter over a few
  dozen tiles) it is unchanged; it grows only where they show more than twice the model's variance.
*/
void widenByResidualTiles(WallPlane &plane, const Cloud &sample, const std::vector<int> &inliers,
                          const Eigen::Matrix3d &Ainv, int tiles)
{
  if (inliers.size() < 50)
    return;
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[2] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  std::vector<Eigen::Vector2d> at(inliers.size());
  for (size_t k = 0; k < inliers.size(); ++k) {
    const Eigen::Vector3d q = sample[inliers[k]].getVector3fMap().cast<double>() - plane.centroid;
    at[k] = {plane.e1.dot(q), plane.e2.dot(q)};
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], at[k][a]);
      hi[a] = std::max(hi[a], at[k][a]);
    }
  }
  const double side = std::max(hi[0] - lo[0], hi[1] - lo[1]) / tiles;
  if (!(side > 0))
    return;
  std::vector<Eigen::Vector3d> score(static_cast<size_t>(tiles) * tiles, Eigen::Vector3d::Zero());
  std::vector<int> count(score.size(), 0);
  for (size_t k = 0; k < inliers.size(); ++k) {
    const Eigen::Vector3d p = sample[inliers[k]].getVector3fMap().cast<double>();
    const int a = std::clamp(static_cast<int>((at[k][0] - lo[0]) / side), 0, tiles - 1);
    const int b = std::clamp(static_cast<int>((at[k][1] - lo[1]) / side), 0, tiles - 1);
    const size_t g = static_cast<size_t>(a) * tiles + b;
    score[g] += plane.heightJacobian(p).transpose() * plane.signedDistance(p);
    ++count[g];
  }
  Eigen::Matrix3d meat = Eigen::Matrix3d::Zero();
  int groups = 0;
  for (size_t g = 0; g < score.size(); ++g)
    if (count[g] > 0) {
      meat += score[g] * score[g].transpose();
      ++groups;
    }
  if (groups < 8)
    return; // too few tiles for their scatter to say anything
  const Eigen::Matrix3d robust = groups / (groups - 1.0) * Ainv * meat * Ainv;
  const Eigen::LLT<Eigen::Matrix3d> llt(plane.covariance);
  if (llt.info() != Eigen::Success || !robust.allFinite())
    return;
  const Eigen::Matrix3d L = llt.matrixL();
  const Eigen::Matrix3d Linv = L.inverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Linv * robust * Linv.transpose());
  if (eig.info() != Eigen::Success)
    return;
  const Eigen::Vector3d widened = (eig.eigenvalues().array() - 1.0).max(1.0);
  const Eigen::Matrix3d V = eig.eigenvectors();
  plane.covariance = L * V * widened.asDiagonal() * V.transpose() * L.transpose();
}

/*!
  The covariance of the plane's parameters theta (WallPlane) from its inliers p_i. The fit is unweighted least
  squares on the distances to the plane, h(p_i) = J_i theta + eps_i with J_i = heightJacobian(p_i), so
  \f[ \Sigma_\theta = A^{-1} \Big(\sum_i \sigma_i^2 J_i^\top J_i\Big) A^{-1}, \qquad A = \sum_i J_i^\top J_i. \f]
  A point's depth error (the noise model's sigma_z(z) and the depth step's q^2 / 12) moves it along its ray, p/z per
  unit of depth, so its distance to the plane by n.p / z times that:
  \f[ \sigma_i^2 = \big(\sigma_z(z_i)^2 + q^2/12\big) \, (n^\top p_i / z_i)^2. \f]
  When the residuals are larger than the model says (a real sensor noisier than its datasheet, a wall that is not
  flat), every sigma_i is scaled by their ratio, so the covariance is never below what the fit itself shows.
*/
void setPlaneCovariance(WallPlane &plane, const Cloud &sample, const std::vector<int> &inliers,
                        const DepthNoiseModel &noise, int tiles)
{
  // Any in-plane basis does; the camera's x projected on the wall keeps the parameters alike from frame to frame.
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - plane.n.x() * plane.n;
  if (e1.norm() < 1e-3)
    e1 = Eigen::Vector3d::UnitY() - plane.n.y() * plane.n;
  plane.e1 = e1.normalized();
  plane.e2 = plane.n.cross(plane.e1);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero();
  double model = 0, residual = 0;
  std::vector<double> distances, variances;
  distances.reserve(inliers.size());
  variances.reserve(inliers.size());
  for (int i : inliers) {
    const Eigen::Vector3d p = sample[i].getVector3fMap().cast<double>();
    const Eigen::RowVector3d J = plane.heightJacobian(p);
    const double s = noise.sigma(p.z());
    const double along = plane.n.dot(p) / p.z();
    const double var = (s * s + noise.quantisation * noise.quantisation / 12) * along * along;
    A += J.transpose() * J;
    B += var * J.transpose() * J;
    model += var;
    const double d = plane.signedDistance(p);
    residual += d * d;
    distances.push_back(d);
    variances.push_back(var);
  }
  plane.inlierPull = inlierPull(distances, variances);
  const Eigen::Matrix3d Ainv = A.inverse();
  if (!(model > 0) || !Ainv.allFinite()) {
    plane.covariance = Eigen::Matrix3d::Zero();
    return;
  }
  plane.covariance = std::max(1.0, residual / model) * Ainv * B * Ainv;
  if (tiles > 0)
    widenByResidualTiles(plane, sample, inliers, Ainv, tiles);
  // The two roundings' offset is the same at every point of a wall at one depth: the residuals cannot show it.
  if (noise.disparityStep > 0)
    plane.covariance += roundingOffsetCovariance(plane, sample, inliers, Ainv, noise);
}

/*!
  PCL's MSAC (pcl::MEstimatorSampleConsensus) on its plane model, step for step: the same samples from the model's
  generator, the same models, the same penalty \f$ \sum_i \min(|d_i|, t) \f$ summed in the same order, the same
  stopping rule. Two shortcuts: the penalty is summed on four lanes at once (PCL sums it point by point; the two
  differ by double-precision rounding only, which decides between two models only when their penalties agree to
  some 1e-15), and as it only grows, a model is dropped as soon as its partial sum reaches the
  best penalty so far. Returns the best model's inliers
  (distance at most t) and coefficients; false when no model was found.
*/
bool planeMsac(pcl::SampleConsensusModelPlane<pcl::PointXYZ> &model, const Cloud &sample, double threshold,
               int maxIterations, double probability, pcl::Indices &inliers, Eigen::VectorXf &best)
{
  int iterations = 0;
  double bestPenalty = std::numeric_limits<double>::max();
  double k = 1.0;
  const double logProbability = std::log(1.0 - probability);
  const std::size_t n = sample.size();
  const double oneOverIndices = 1.0 / static_cast<double>(n);
  pcl::Indices selection;
  Eigen::VectorXf coefficients(model.getModelSize());
  // The points by coordinate, for a loop the compiler vectorises.
  std::vector<float> xs(n), ys(n), zs(n), distances(n), bestDistances(n);
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = sample[i].x;
    ys[i] = sample[i].y;
    zs[i] = sample[i].z;
  }
  bool found = false;
  unsigned skipped = 0;
  const unsigned maxSkip = static_cast<unsigned>(maxIterations) * 10;
  constexpr std::size_t kBlock = 256; // points summed between two looks at the cutoff
  while (iterations < k && skipped < maxSkip) {
    model.getSamples(iterations, selection);
    if (selection.empty())
      break;
    if (!model.computeModelCoefficients(selection, coefficients)) {
      ++skipped;
      continue;
    }
    const float c0 = coefficients[0], c1 = coefficients[1], c2 = coefficients[2], c3 = coefficients[3];
    double penalty = 0;
    std::size_t i = 0;
    while (i < n && penalty < bestPenalty) {
      const std::size_t end = std::min(n, i + kBlock);
      for (std::size_t j = i; j < end; ++j) // PCL's Eigen::Vector4f dot product sums (x0 + x2) + (x1 + x3)
        distances[j] = std::abs((c0 * xs[j] + c2 * zs[j]) + (c1 * ys[j] + c3));
      double lane[4] = {0, 0, 0, 0}; // four sums in flight instead of one chain of dependent additions
      std::size_t j = i;
      for (; j + 4 <= end; j += 4)
        for (int l = 0; l < 4; ++l)
          lane[l] += std::min(static_cast<double>(distances[j + l]), threshold);
      for (; j < end; ++j)
        lane[0] += std::min(static_cast<double>(distances[j]), threshold);
      penalty += (lane[0] + lane[1]) + (lane[2] + lane[3]);
      i = end;
    }
    if (i == n && penalty < bestPenalty) {
      bestPenalty = penalty;
      best = coefficients;
      found = true;
      std::swap(bestDistances, distances);
      int count = 0;
      for (const float d : bestDistances)
        count += d <= threshold;
      const double w = static_cast<double>(count) * oneOverIndices;
      double outliers = 1.0 - std::pow(w, static_cast<double>(selection.size()));
      outliers = std::max(std::numeric_limits<double>::epsilon(), outliers);
      outliers = std::min(1.0 - std::numeric_limits<double>::epsilon(), outliers);
      k = logProbability / std::log(outliers);
    }
    ++iterations;
    if (iterations > maxIterations)
      break;
  }
  if (!found)
    return false;
  inliers.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (bestDistances[i] <= threshold)
      inliers.push_back(static_cast<int>(i));
  return true;
}

} // namespace

std::optional<WallPlane> fitWallPlane(const Cloud &cloud, const HoleDetectorParams &params, std::string &why)
{
  const int stride = std::max(1, params.planeStride);
  Cloud::Ptr sample(new Cloud);
  sample->reserve(cloud.size() / (stride * stride) + 1);
  for (unsigned v = stride / 2; v < cloud.height; v += stride)
    for (unsigned u = stride / 2; u < cloud.width; u += stride) {
      const pcl::PointXYZ &p = cloud.at(u, v);
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
        sample->push_back(p);
    }
  if (sample->size() < 50) {
    why = "only " + std::to_string(sample->size()) + " valid points in the plane sample";
    return std::nullopt;
  }

  std::vector<float> z(sample->size());
  std::transform(sample->begin(), sample->end(), z.begin(), [](const pcl::PointXYZ &p) { return p.z; });
  const auto far = z.begin() + static_cast<long>(0.9 * (z.size() - 1));
  std::nth_element(z.begin(), far, z.end());
  const double zFar = *far;
  const double threshold = params.planeSigmas * params.noise.sigma(zFar) + params.noise.quantisation;

  // What pcl::SACSegmentation does for a plane by MSAC with optimised coefficients: the model refined on the
  // MSAC inliers, and the inliers selected again (distance below the threshold) on the refined model.
  pcl::SampleConsensusModelPlane<pcl::PointXYZ> model(sample, false);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  Eigen::VectorXf coarse(model.getModelSize()), refined(model.getModelSize());
  if (planeMsac(model, *sample, threshold, params.planeMaxIterations, 0.999, inliers.indices, coarse)) {
    model.optimizeModelCoefficients(inliers.indices, coarse, refined);
    coefficients.values.assign(refined.data(), refined.data() + refined.size());
    model.selectWithinDistance(refined, threshold, inliers.indices);
  }
  const double fraction = static_cast<double>(inliers.indices.size()) / sample->size();
  if (coefficients.values.size() != 4 || fraction < params.planeMinInlierFraction) {
    why = "the best plane holds " + std::to_string(static_cast<int>(100 * fraction)) + "% of the points";
    return std::nullopt;
  }

  WallPlane plane;
  plane.n = Eigen::Vector3d(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  plane.offset = coefficients.values[3];
  const double norm = plane.n.norm();
  if (!(norm > 0) || !std::isfinite(plane.offset)) {
    why = "degenerate plane coefficients";
    return std::nullopt;
  }
  plane.n /= norm;
  plane.offset /= norm;
  // PCL's own refit on the inliers (setOptimizeCoefficients) works in single precision (covariance and eigen33); on
  // a search window's patch of wall at 0.8 to 1 m its normal was found 0.1 to 0.2 deg from the double-precision
  // least squares on the same inliers (test_window.cpp), several times the depth noise's share, and the latter
  // agreed with the truth and the full frame. So the plane is refitted here, centred, in double precision:
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : inliers.indices)
    centroid += (*sample)[i].getVector3fMap().cast<double>();
  centroid /= static_cast<double>(inliers.indices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i : inliers.indices) {
    const Eigen::Vector3d d = (*sample)[i].getVector3fMap().cast<double>() - centroid;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  if (eigen.info() == Eigen::Success && eigen.eigenvectors().col(0).allFinite()) {
    const Eigen::Vector3d n = eigen.eigenvectors().col(0).normalized();
    plane.n = n.dot(plane.n) < 0 ? -n : n;
    plane.offset = -plane.n.dot(centroid);
  }
  if (plane.offset > 0) { // the camera (origin) must be on the negative side: n points into the wall
    plane.n = -plane.n;
    plane.offset = -plane.offset;
  }
  plane.zFar = zFar;
  plane.inliers = static_cast<int>(inliers.indices.size());
  double sum = 0;
  for (int i : inliers.indices) {
    const double d = plane.signedDistance((*sample)[i].getVector3fMap().cast<double>());
    sum += d * d;
  }
  plane.rms = std::sqrt(sum / std::max<std::size_t>(1, inliers.indices.size()));
  plane.centroid = centroid;
  setPlaneCovariance(plane, *sample, inliers.indices, params.noise, params.planeResidualTiles);
  return plane;
}

} // namespace p2pvs
