// SPDX-License-Identifier: GPL-2.0-or-later
#include "RimCircle.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <utility>

#include <Eigen/Eigenvalues>
#include <pcl/ModelCoefficients.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "PixelFootprint.h"

namespace p2pvs
{

namespace
{

/*!
  The centre's covariance from the weighted fit's information I = sum w J^T J and the residuals' scale
  \f$ \hat s^2 = \sum w r^2 / (N - 3) \f$: the centre block of \f$ \hat s^2 I^{-1} \f$ (the radius marginalised
  out), mapped from the plane's 2-D coordinates (e1, e2) to the camera frame.
*/
Eigen::Matrix3d circleCentreCovariance(const Eigen::Matrix3d &information, double weightedSquares, int inliers,
                                       const Eigen::Vector3d &e1, const Eigen::Vector3d &e2)
{
  if (inliers <= 3)
    return Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d inverse = information.inverse();
  if (!inverse.allFinite())
    return Eigen::Matrix3d::Zero();
  const Eigen::Matrix2d c2 = weightedSquares / (inliers - 3) * inverse.topLeftCorner<2, 2>();
  Eigen::Matrix<double, 3, 2> E;
  E << e1, e2;
  return E * c2 * E.transpose();
}

/*!
  The variance (m^2) of a rim point's distance to the mouth's circle, along the circle's normal `normal` there. A
  point measured in depth on the bore's side moves along its ray with the depth's error (sigmaZ2, noise and
  quantisation): on the wall, by the ray's in-plane part per unit depth. A pixel edge's point lies anywhere on the
  pair's segment (a uniform error over its length along the normal), and, the grid's error being the same in every
  frame at a pose, it counts as a point of rimEdgePixels pixel footprints (HoleDetectorParams).
*/
double radialVariance(const RimPoint &q, bool fromDepth, const Eigen::Vector3d &normal, const WallPlane &plane,
                      double sigmaZ2, double footprint, const HoleDetectorParams &params)
{
  constexpr double kFloorPixels = 0.02; // a point never weighs more than one this precise
  double v = 0;
  if (fromDepth) {
    Eigen::Vector3d ray = q.onEdge / q.onEdge.z();
    ray -= ray.dot(plane.n) * plane.n;
    const double a = ray.dot(normal);
    v = a * a * sigmaZ2;
  } else {
    const double a = q.toOpening.dot(normal), grid = params.rimEdgePixels * footprint;
    v = a * a / 12 + grid * grid;
  }
  return v + kFloorPixels * kFloorPixels * footprint * footprint;
}

RimFit rejected(RimCheck check, std::string why)
{
  RimFit f;
  f.failed = check;
  f.why = std::move(why);
  return f;
}
} // namespace

RimFit fitRimCircle(const std::vector<RimPoint> &rim, const std::vector<int> &cluster, const WallPlane &plane,
                    const CameraIntrinsics &K, const HoleDetectorParams &params, bool radiusPrior)
{
  RimCircle c;
  c.points = static_cast<int>(cluster.size());
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  c.umin = c.vmin = 1e9f;
  c.umax = c.vmax = -1e9f;
  for (int i : cluster) {
    origin += rim[i].p;
    c.umin = std::min(c.umin, rim[i].u);
    c.umax = std::max(c.umax, rim[i].u);
    c.vmin = std::min(c.vmin, rim[i].v);
    c.vmax = std::max(c.vmax, rim[i].v);
  }
  origin /= static_cast<double>(cluster.size());
  c.footprint = pixelFootprint(origin.z(), plane, K); // the rim's points, and so their centroid, lie on the wall

  // In-plane basis; 2-D coordinates about the rim's centroid keep the circle model well conditioned.
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - plane.n.x() * plane.n;
  if (e1.norm() < 1e-6)
    e1 = Eigen::Vector3d::UnitY() - plane.n.y() * plane.n;
  e1.normalize();
  const Eigen::Vector3d e2 = plane.n.cross(e1);
  Cloud::Ptr flat(new Cloud);
  flat->resize(cluster.size());
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    const Eigen::Vector3d d = rim[cluster[k]].p - origin;
    (*flat)[k] = pcl::PointXYZ(static_cast<float>(d.dot(e1)), static_cast<float>(d.dot(e2)), 0.f);
  }

  const double rExpected = 0.5 * params.expectedDiameter;
  const double rMin = rExpected * (1 - params.diameterTolerance), rMax = rExpected * (1 + params.diameterTolerance);

  // A rim much longer or thinner than a hole's (the left band's edge, a crease) is no hole, and it would
  // only feed the circle model collinear samples.
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const pcl::PointXYZ &q : *flat)
    scatter += Eigen::Vector2d(q.x, q.y) * Eigen::Vector2d(q.x, q.y).transpose();
  scatter /= static_cast<double>(flat->size());
  const Eigen::Vector2d spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvalues().cwiseMax(0.0).cwiseSqrt();
  // A full circle of radius r has a spread of r / sqrt(2) along every direction.
  const double slack = 2 * c.footprint;
  if (spread(1) > (rMax + slack) / std::sqrt(2.0) * 1.2 || spread(0) < rMin / std::sqrt(2.0) * 0.5) {
    return rejected(RimCheck::Shape, "rim spread " + std::to_string(spread(0) * 1000) + " x " +
                                         std::to_string(spread(1) * 1000) + " mm is not a hole's");
  }
  const double threshold = params.circleThresholdPixels * c.footprint;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_CIRCLE2D);
  // RANSAC, not MSAC: PCL 1.13's MSAC keeps a first sample whose model breaks the radius (or axis) limits as
  // its best, with a zero penalty, and then finds nothing.
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(threshold);
  seg.setRadiusLimits(rMin, rMax);
  seg.setMaxIterations(300);
  seg.setProbability(0.999);
  seg.setInputCloud(flat);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (coefficients.values.size() != 3 || inliers.indices.empty()) {
    return rejected(RimCheck::Circle, "no circle of the expected size through the rim");
  }
  Eigen::Vector2d centre2(coefficients.values[0], coefficients.values[1]);
  c.radius = coefficients.values[2];
  if (!std::isfinite(c.radius) || !centre2.allFinite() || c.radius < rMin || c.radius > rMax) {
    return rejected(RimCheck::Radius,
                    "circle radius " + std::to_string(c.radius * 1000) + " mm outside the expected range");
  }
  // A point measured in depth that is off the consensus circle while its pixel edge is on it shows no bore side at
  // the mouth (the deeper side of a bore drilled at an angle, which the wall's normal projects off the mouth, a
  // stray): the edge's point stands for it.
  std::vector<bool> fromDepth(cluster.size());
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    const RimPoint &q = rim[cluster[k]];
    fromDepth[k] = q.fromDepth;
    if (!q.fromDepth)
      continue;
    const Eigen::Vector3d d = q.p - origin, o = q.onEdge - origin;
    const Eigen::Vector2d atDepth(d.dot(e1), d.dot(e2)), atEdge(o.dot(e1), o.dot(e2));
    if (std::abs((atDepth - centre2).norm() - c.radius) > threshold &&
        std::abs((atEdge - centre2).norm() - c.radius) <= threshold) {
      (*flat)[k] = pcl::PointXYZ(static_cast<float>(atEdge.x()), static_cast<float>(atEdge.y()), 0.f);
      fromDepth[k] = false;
    }
  }
  // The refinement: Gauss-Newton on the inliers, each weighted by its radial variance (radialVariance).
  const double sigmaZ2 = std::pow(params.noise.sigma(origin.z()), 2) + std::pow(params.noise.quantisation, 2) / 12;
  const auto residualOf = [&](std::size_t k, const Eigen::Vector2d &centre, double radius, Eigen::Vector2d &d) {
    d = Eigen::Vector2d((*flat)[k].x, (*flat)[k].y) - centre;
    return d.norm() - radius;
  };
  const auto weightOf = [&](std::size_t k, const Eigen::Vector2d &d) {
    const Eigen::Vector3d normal = (d.x() * e1 + d.y() * e2) / d.norm();
    return 1 / radialVariance(rim[cluster[k]], fromDepth[k], normal, plane, sigmaZ2, c.footprint, params);
  };
  // The weighted Gauss-Newton normal equations of the circle (centre, radius) on the points within the threshold of
  // it: the residual |q - c| - r changes by -u^T dc - dr, u the unit vector from the centre to q. With huber, a
  // point off by more than two standard deviations of its error model (a stray bore point, a noise flip) weighs as
  // one at two, so that it does not steer the circle by its weight.
  struct NormalEquations {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    double squares = 0; //!< sum of w r^2
    int n = 0;
  };
  const auto normalEquations = [&](const Eigen::Vector2d &centre, double radius, bool huber) {
    constexpr double kHuber = 2;
    NormalEquations e;
    for (std::size_t k = 0; k < cluster.size(); ++k) {
      Eigen::Vector2d d;
      const double residual = residualOf(k, centre, radius, d);
      if (!(d.norm() > 0) || std::abs(residual) > threshold)
        continue;
      double w = weightOf(k, d);
      const double z = std::abs(residual) * std::sqrt(w);
      if (huber && z > kHuber)
        w *= kHuber / z;
      const Eigen::Vector3d J(-d.x() / d.norm(), -d.y() / d.norm(), -1.0);
      e.A += w * J * J.transpose();
      e.g += w * residual * J;
      e.squares += w * residual * residual;
      ++e.n;
    }
    return e;
  };
  constexpr int kSectors = 16;
  const auto sectorOf = [](const Eigen::Vector2d &d) {
    return std::clamp(static_cast<int>((std::atan2(d.y(), d.x()) + M_PI) / (2 * M_PI) * kSectors), 0, kSectors - 1);
  };
  // The radius prior (radiusPrior): its information on the radius, when the consensus circle's radius agrees with
  // the expected one within three standard deviations of both (the consensus circle's own from its inliers).
  double priorWeight = 0;
  {
    const double sigmaPrior = 0.5 * params.diameterSigma;
    const NormalEquations e = normalEquations(centre2, c.radius, false);
    const Eigen::Matrix3d inverse = e.A.inverse();
    const double varianceRadius = e.n > 3 && inverse.allFinite() ? e.squares / (e.n - 3) * inverse(2, 2) : 0;
    const double radiusSpread = std::sqrt(sigmaPrior * sigmaPrior + varianceRadius);
    if (radiusPrior && params.diameterSigma > 0 && std::abs(c.radius - rExpected) <= 3 * radiusSpread)
      priorWeight = 1 / (sigmaPrior * sigmaPrior);
    c.radiusExcess = std::max(0.0, std::abs(c.radius - rExpected) - 2 * radiusSpread);
  }
  {
    Eigen::Vector2d centre = centre2;
    double radius = c.radius;
    for (int iteration = 0; iteration < 10; ++iteration) {
      NormalEquations e = normalEquations(centre, radius, true);
      e.A(2, 2) += priorWeight;
      e.g(2) += priorWeight * (radius - rExpected);
      const Eigen::Vector3d step = -e.A.ldlt().solve(e.g);
      if (!step.allFinite())
        break;
      centre += step.head<2>();
      radius += step.z();
      if (step.norm() < 1e-9)
        break;
    }
    // Kept only when it stays a circle of the hole's size near the consensus one, and still explains the rim: as
    // many of its points on it, as far round (a few points of small variance can pull a circle off the rest).
    const auto support = [&](const Eigen::Vector2d &at, double r) {
      int n = 0;
      std::uint32_t sectors = 0;
      for (std::size_t k = 0; k < cluster.size(); ++k) {
        Eigen::Vector2d d;
        if (std::abs(residualOf(k, at, r, d)) > threshold)
          continue;
        ++n;
        sectors |= 1u << sectorOf(d);
      }
      return std::make_pair(n, std::bitset<16>(sectors).count());
    };
    if (centre.allFinite() && std::isfinite(radius) && radius >= rMin && radius <= rMax &&
        (centre - centre2).norm() < threshold) {
      const auto before = support(centre2, c.radius), after = support(centre, radius);
      const bool kept = !(after.second < before.second || after.first < 0.95 * before.first);
      if (!kept) {
        centre = centre2;
        radius = c.radius;
      }
      centre2 = centre;
      c.radius = radius;
      c.radiusPinned = kept && priorWeight > 0;
    }
  }
  c.centre = origin + centre2.x() * e1 + centre2.y() * e2;

  // Our own residuals on the refined circle: PCL's inliers belong to the sampled model, before refinement.
  bool sector[kSectors] = {};
  int inward = 0;
  double sum = 0;
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    Eigen::Vector2d d;
    const double residual = residualOf(k, centre2, c.radius, d);
    if (std::abs(residual) > threshold)
      continue;
    ++c.inliers;
    sum += residual * residual;
    sector[sectorOf(d)] = true;
    if (rim[cluster[k]].toOpening.dot(c.centre - rim[cluster[k]].p) > 0)
      ++inward;
  }
  // The refined circle's information, with the prior's on the radius.
  const NormalEquations fitted = normalEquations(centre2, c.radius, false);
  Eigen::Matrix3d information = fitted.A;
  information(2, 2) += priorWeight;
  const double weightedSquares = fitted.squares + priorWeight * std::pow(c.radius - rExpected, 2);
  c.rms = c.inliers ? std::sqrt(sum / c.inliers) : 0;
  const double systematicPixels =
      priorWeight > 0 ? std::min(params.rimSystematicPixels,
                                 params.rimSystematicPixelsWithDiameter *
                                     std::pow(c.centre.norm() / params.rimSystematicRange, params.rimSystematicPower))
                      : params.rimSystematicPixels;
  const double systematic = systematicPixels * c.footprint;
  c.centreCovariance = circleCentreCovariance(information, weightedSquares, c.inliers, e1, e2) +
                       systematic * systematic * (Eigen::Matrix3d::Identity() - plane.n * plane.n.transpose());
  {
    const Eigen::Matrix3d inverse = information.inverse();
    const double fitVariance =
        c.inliers > 3 && inverse.allFinite() ? weightedSquares / (c.inliers - 3) * inverse(2, 2) : 0;
    c.radiusVariance = fitVariance + systematic * systematic;
  }
  const int covered = static_cast<int>(std::count(sector, sector + kSectors, true));
  const double circumferencePixels = 2 * M_PI * c.radius / c.footprint;
  if (c.inliers < params.minRimFraction * circumferencePixels)
    return rejected(RimCheck::Length, "only " + std::to_string(c.inliers) + " rim points on the circle, " +
                                          std::to_string(static_cast<int>(circumferencePixels)) + " pixels round");
  if (covered < params.minCoverageSectors)
    return rejected(RimCheck::Coverage,
                    "the rim covers " + std::to_string(covered) + " of " + std::to_string(kSectors) + " sectors");
  if (inward < 0.5 * c.inliers)
    return rejected(RimCheck::Inside, "the opening is not inside the circle (an island, not a hole)");
  RimFit f;
  f.circle = c;
  return f;
}

} // namespace p2pvs
