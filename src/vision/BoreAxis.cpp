// SPDX-License-Identifier: GPL-2.0-or-later
#include "BoreAxis.h"

#include <algorithm>
#include <cmath>

#include <limits>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/common/common.h>
#include <pcl/features/normal_3d.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_cylinder.h>

#include "AxisBasis.h"
#include "DepthCloud.h"

namespace p2pvs
{

namespace
{

/*!
  PCL's cylinder model with the same inlier count, found faster. A point is an inlier when
  \f[ w\,\theta_i + (1 - w)\,\big|\,d(p_i, \text{axis}) - R\,\big| < t, \f]
  theta_i the angle between its normal and the radial direction (folded to [0, pi/2]), w the normal's weight. PCL
  computes theta_i with an arc cosine for every point that passes the distance term; but w theta_i < t already
  needs |cos theta_i| > cos(t / w), a few degrees, which most points of a wrong model miss. Those are dropped on
  the cosine alone, with a margin far above single-precision rounding; the others go through PCL's own
  arithmetic, so the count, and with it every RANSAC decision, is PCL's.
*/
class CountingCylinder : public pcl::SampleConsensusModelCylinder<pcl::PointXYZ, pcl::Normal>
{
public:
  using Base = pcl::SampleConsensusModelCylinder<pcl::PointXYZ, pcl::Normal>;
  explicit CountingCylinder(const Cloud::ConstPtr &cloud) : Base(cloud, false) {}

  std::size_t countWithinDistance(const Eigen::VectorXf &model, const double threshold) const override
  {
    if (!isModelValid(model))
      return 0;
    const double w = normal_distance_weight_;
    const double maxAngle = w > 0 ? threshold / w : std::numeric_limits<double>::infinity();
    const double cosFloor = maxAngle < 0.5 * M_PI ? std::cos(maxAngle) - 1e-5 : -1.0;
    const Eigen::Vector4f linePt(model[0], model[1], model[2], 0), lineDir(model[3], model[4], model[5], 0);
    const float ptDotDir = linePt.dot(lineDir);
    const float dirDotDir = 1.0f / lineDir.dot(lineDir);
    std::size_t count = 0;
    for (const int index : *indices_) {
      const pcl::PointXYZ &q = (*input_)[index];
      const Eigen::Vector4f pt(q.x, q.y, q.z, 0.0f);
      // PCL's pointToLineDistance, with the line's vectors built once.
      const float toAxis = std::sqrt((lineDir.cross3(linePt - pt)).squaredNorm() / lineDir.squaredNorm());
      const double weightedEuclid = (1.0 - w) * std::abs(toAxis - model[6]);
      if (weightedEuclid > threshold)
        continue;
      const float k = (pt.dot(lineDir) - ptDotDir) * dirDotDir;
      const Eigen::Vector4f toPoint = pt - (linePt + k * lineDir);
      const pcl::Normal &nq = (*normals_)[index];
      const Eigen::Vector4f n(nq.normal[0], nq.normal[1], nq.normal[2], 0.0f);
      // |cos| < cosFloor, squared, on the vectors as they are: no square root for the points it rules out.
      const double nr = n.dot(toPoint);
      if (cosFloor > 0 && nr * nr < cosFloor * cosFloor * n.squaredNorm() * toPoint.squaredNorm())
        continue;
      const Eigen::Vector4f radial = toPoint.normalized();
      double angle = std::abs(pcl::getAngle3D(n, radial));
      angle = std::min(angle, M_PI - angle);
      if (std::abs(w * angle + weightedEuclid) < threshold)
        ++count;
    }
    return count;
  }
};

//! A point's geometric residual to a cylinder, |rho| - R, and its Jacobian (derived at setCylinderCovariance).
struct CylinderResidual {
  double r = 0;
  Eigen::Matrix<double, 5, 1> J;
};

//! The residual of point p to the cylinder (c, a, R) in the basis (f1, f2) of basisAcross(a); none on the axis.
std::optional<CylinderResidual> cylinderResidual(const Eigen::Vector3d &p, const Eigen::Vector3d &c,
                                                 const Eigen::Vector3d &a, double R, const Eigen::Vector3d &f1,
                                                 const Eigen::Vector3d &f2)
{
  const Eigen::Vector3d w = p - c;
  const double s = a.dot(w);
  const Eigen::Vector3d rho = w - s * a;
  const double d = rho.norm();
  if (!(d > 0))
    return std::nullopt;
  const Eigen::Vector3d u = rho / d;
  CylinderResidual out;
  out.r = d - R;
  out.J << -u.dot(f1), -u.dot(f2), -s * u.dot(f1), -s * u.dot(f2), -1.0;
  return out;
}

/*!
  The least-squares cylinder through points (the geometric residuals r_i = |rho_i| - R of setCylinderCovariance,
  where their Jacobian is derived), by Gauss-Newton from the model `in` (PCL's 7 coefficients: a point on the axis,
  the axis, the radius) in double precision, on its five degrees of freedom. PCL's own refinement
  (optimizeModelCoefficients) runs Levenberg-Marquardt in single precision with numerical derivatives on all seven
  coefficients, two of which (the point's slide along the axis and the axis's length) are free, on the algebraic
  residuals d^2 - R^2. False when the points leave it undetermined.
*/
bool refineCylinder(const Cloud &points, const pcl::Indices &inliers, const Eigen::VectorXf &in, int iterations,
                    Eigen::VectorXf &out)
{
  if (inliers.size() < 6)
    return false;
  Eigen::Vector3d c = in.head<3>().cast<double>(), a = in.segment<3>(3).cast<double>().normalized();
  double R = in[6];
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const int i : inliers)
    mean += points[i].getVector3fMap().cast<double>();
  mean /= static_cast<double>(inliers.size());
  for (int it = 0; it < iterations; ++it) {
    c += a.dot(mean - c) * a; // the axis's point nearest the points: position and direction then decouple
    const auto [f1, f2] = basisAcross(a);
    Eigen::Matrix<double, 5, 5> JtJ = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> Jtr = Eigen::Matrix<double, 5, 1>::Zero();
    for (const int i : inliers) {
      const auto res = cylinderResidual(points[i].getVector3fMap().cast<double>(), c, a, R, f1, f2);
      if (!res)
        continue;
      JtJ.selfadjointView<Eigen::Lower>().rankUpdate(res->J);
      Jtr += res->J * res->r;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> solver(JtJ.selfadjointView<Eigen::Lower>());
    if (solver.info() != Eigen::Success)
      return false;
    const Eigen::Matrix<double, 5, 1> step = -solver.solve(Jtr);
    if (!step.allFinite())
      return false;
    c += step(0) * f1 + step(1) * f2;
    a = (a + step(2) * f1 + step(3) * f2).normalized();
    R += step(4);
    if (step.head<2>().norm() < 1e-8 && step.segment<2>(2).norm() < 1e-7 && std::abs(step(4)) < 1e-8)
      break;
  }
  out.resize(7);
  out << static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()), static_cast<float>(a.x()),
      static_cast<float>(a.y()), static_cast<float>(a.z()), static_cast<float>(R);
  return out.allFinite();
}

/*!
  What pcl::NormalEstimation with a k-d tree and k neighbours computes (PCL's own plane fit on the same neighbours,
  in the same order, turned towards the camera), with the neighbours found by a sweep along the cloud's widest
  axis: the few hundred points of a bore do not pay for building a tree. The neighbours are the k nearest by
  FLANN's single-precision squared distance, nearest first; only exact ties could be ordered otherwise.
*/
void boreNormals(const Cloud &cloud, int k, pcl::PointCloud<pcl::Normal> &out)
{
  const int n = static_cast<int>(cloud.size());
  out.resize(cloud.size());
  out.is_dense = true;
  if (n == 0)
    return;
  k = std::min(k, n);
  Eigen::Vector3f lo = cloud[0].getVector3fMap(), hi = lo;
  for (const pcl::PointXYZ &p : cloud) {
    lo = lo.cwiseMin(p.getVector3fMap());
    hi = hi.cwiseMax(p.getVector3fMap());
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  std::vector<int> order(cloud.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return cloud[a].data[axis] < cloud[b].data[axis]; });
  std::vector<int> rank(cloud.size());
  for (int r = 0; r < n; ++r)
    rank[order[r]] = r;

  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> plane; // only for its per-point fit
  std::vector<std::pair<float, int>> best;
  best.reserve(static_cast<std::size_t>(k) + 1);
  pcl::Indices neighbours(static_cast<std::size_t>(k));
  const auto distance2 = [&](int a, int b) {
    float d = 0, e;
    for (int c = 0; c < 3; ++c) {
      e = cloud[a].data[c] - cloud[b].data[c];
      d += e * e;
    }
    return d;
  };
  for (int i = 0; i < n; ++i) {
    best.clear();
    const auto offer = [&](int j) {
      const float d = distance2(i, j);
      if (static_cast<int>(best.size()) == k && !(d < best.back().first))
        return;
      const std::pair<float, int> e{d, j};
      best.insert(std::upper_bound(best.begin(), best.end(), e), e);
      if (static_cast<int>(best.size()) > k)
        best.pop_back();
    };
    const float x = cloud[i].data[axis];
    // Outwards from the point in both directions, until the gap along the axis alone exceeds the k-th distance.
    for (int lower = rank[i], upper = rank[i] + 1; lower >= 0 || upper < n;) {
      const float gl = lower >= 0 ? x - cloud[order[lower]].data[axis] : std::numeric_limits<float>::infinity();
      const float gu = upper < n ? cloud[order[upper]].data[axis] - x : std::numeric_limits<float>::infinity();
      const bool takeLower = gl <= gu;
      const float gap = takeLower ? gl : gu;
      if (static_cast<int>(best.size()) == k && gap * gap > best.back().first)
        break;
      offer(takeLower ? order[lower--] : order[upper++]);
    }
    for (int r = 0; r < k; ++r)
      neighbours[r] = best[r].second;
    pcl::Normal &o = out[i];
    if (!plane.computePointNormal(cloud, neighbours, o.normal_x, o.normal_y, o.normal_z, o.curvature)) {
      o.normal_x = o.normal_y = o.normal_z = o.curvature = std::numeric_limits<float>::quiet_NaN();
      out.is_dense = false;
      continue;
    }
    pcl::flipNormalTowardsViewpoint(cloud[i], 0.0f, 0.0f, 0.0f, o.normal_x, o.normal_y, o.normal_z);
  }
}

/*!
  The covariance of a cylinder (a point c on the axis, the unit axis a, the radius R) fitted to points p_i by least
  squares on r_i = |rho_i| - R, with w_i = p_i - c, s_i = a^T w_i and rho_i = w_i - s_i a. With f1, f2 orthogonal to
  a, moving c by alpha_k f_k and turning a to a + beta_k f_k changes the residual by
  \f[ \frac{\partial r_i}{\partial \alpha_k} = -\hat\rho_i^\top f_k, \qquad
       \frac{\partial r_i}{\partial \beta_k} = -s_i\, \hat\rho_i^\top f_k, \qquad
       \frac{\partial r_i}{\partial R} = -1, \f]
  and the covariance of (alpha, beta, R) is \f$ \hat\sigma^2 (J^\top J)^{-1} \f$ with
  \f$ \hat\sigma^2 = \sum r_i^2 / (N - 5) \f$. Mapped by (f1, f2): its beta block is the axis's, its alpha block
  that of the axis's crossing of the plane through c normal to a, and their off-diagonal block the two's.
*/
void setCylinderCovariance(BoreAxis &b, const Cloud &points, const std::vector<int> &inliers)
{
  const Eigen::Vector3d &c = b.mouth, &a = b.axis;
  const int n = static_cast<int>(inliers.size());
  if (n <= 5)
    return;
  const auto [f1, f2] = basisAcross(a);
  Eigen::Matrix<double, 5, 5> information = Eigen::Matrix<double, 5, 5>::Zero();
  double sum = 0;
  for (int i : inliers) {
    const auto res = cylinderResidual(points[i].getVector3fMap().cast<double>(), c, a, b.radius, f1, f2);
    if (!res)
      continue;
    information += res->J * res->J.transpose();
    sum += res->r * res->r;
  }
  const Eigen::Matrix<double, 5, 5> inverse = information.inverse();
  if (!inverse.allFinite())
    return;
  const Eigen::Matrix<double, 4, 4> C = sum / (n - 5) * inverse.topLeftCorner<4, 4>();
  Eigen::Matrix<double, 3, 2> F;
  F << f1, f2;
  b.axisCovariance = F * C.block<2, 2>(2, 2) * F.transpose();
  b.mouthCovariance = F * C.block<2, 2>(0, 0) * F.transpose();
  b.mouthAxisCovariance = F * C.block<2, 2>(0, 2) * F.transpose();
}

} // namespace

std::optional<BoreAxis> fitBoreAxis(const Cloud &cloud, const std::vector<PixelClass> &labels,
                                    const CameraIntrinsics &K, const WallPlane &plane, const RimCircle &mouth,
                                    const HoleDetectorParams &params, std::string &why)
{
  Cloud::Ptr bore(new Cloud);
  const int u0 = std::max(0, static_cast<int>(mouth.umin)),
            u1 = std::min(K.width - 1, static_cast<int>(mouth.umax) + 1);
  const int v0 = std::max(0, static_cast<int>(mouth.vmin)),
            v1 = std::min(K.height - 1, static_cast<int>(mouth.vmax) + 1);
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * K.width + u;
      if (labels[i] != PixelClass::Opening || !std::isfinite(cloud[i].z))
        continue;
      Eigen::Vector3d onWall;
      if (!plane.intersect(pixelRay(K, u, v), onWall) || (onWall - mouth.centre).norm() > mouth.radius)
        continue;
      bore->push_back(cloud[i]);
    }
  // A few hundred points pin a cylinder down as well as a thousand, for a third of the time.
  if (bore->size() > static_cast<std::size_t>(params.boreMaxPoints)) {
    const std::size_t step = (bore->size() + params.boreMaxPoints - 1) / params.boreMaxPoints;
    std::size_t k = 0;
    for (std::size_t i = 0; i < bore->size(); i += step)
      (*bore)[k++] = (*bore)[i];
    bore->resize(k);
  }
  BoreAxis b;
  b.points = static_cast<int>(bore->size());
  if (b.points < params.boreMinPoints) {
    why = "only " + std::to_string(b.points) + " bore points";
    return std::nullopt;
  }

  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  boreNormals(*bore, 16, *normals);

  // The bottom (and any face turned towards the camera) is no part of the bore's side: drop what faces along
  // the wall normal, so the cylinder sees mostly its own points.
  Cloud::Ptr side(new Cloud);
  pcl::PointCloud<pcl::Normal>::Ptr sideNormals(new pcl::PointCloud<pcl::Normal>);
  for (std::size_t i = 0; i < bore->size(); ++i) {
    const Eigen::Vector3d nb((*normals)[i].normal_x, (*normals)[i].normal_y, (*normals)[i].normal_z);
    if (nb.allFinite() && std::abs(nb.dot(plane.n)) < 0.7) {
      side->push_back((*bore)[i]);
      sideNormals->push_back((*normals)[i]);
    }
  }
  if (static_cast<int>(side->size()) < params.boreMinPoints / 2) {
    why = "only " + std::to_string(side->size()) + " points on the bore's side";
    return std::nullopt;
  }

  const double zHole = mouth.centre.z();
  const double rExpected = 0.5 * params.expectedDiameter;
  // What pcl::SACSegmentationFromNormals does for a cylinder (RANSAC, the model refined on its inliers, which are
  // then selected again), on a model that counts inliers faster, refined by least squares on the geometric
  // residuals: PCL's refinement of the algebraic ones, on the part of the bore's side a view shows, put the axis's
  // crossing of the wall, the mouth of a tilted bore, 0.4 to 0.75 mm off on the servo's views (test_tilted_rendered).
  const auto model = std::make_shared<CountingCylinder>(side);
  model->setInputNormals(sideNormals);
  model->setRadiusLimits(rExpected * (1 - params.diameterTolerance), rExpected * (1 + params.diameterTolerance));
  model->setNormalDistanceWeight(0.1);
  model->setAxis(plane.n.cast<float>());
  model->setEpsAngle(params.boreMaxTiltDeg * M_PI / 180.0);
  const double threshold = params.boreSigmas * params.noise.sigma(zHole) + params.noise.quantisation;
  // RANSAC, not MSAC: PCL 1.13's MSAC keeps a first sample whose model breaks the radius (or axis) limits as
  // its best, with a zero penalty, and then finds nothing.
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, threshold);
  ransac.setMaxIterations(200);
  ransac.setProbability(0.99);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  if (ransac.computeModel(0)) {
    ransac.getInliers(inliers.indices);
    Eigen::VectorXf coarse(model->getModelSize()), refined(model->getModelSize());
    ransac.getModelCoefficients(coarse);
    if (!refineCylinder(*side, inliers.indices, coarse, 10, refined))
      refined = coarse;
    coefficients.values.assign(refined.data(), refined.data() + refined.size());
    model->selectWithinDistance(refined, threshold, inliers.indices);
  }
  if (coefficients.values.size() != 7) {
    why = "no cylinder through the bore";
    return std::nullopt;
  }
  b.axis = Eigen::Vector3d(coefficients.values[3], coefficients.values[4], coefficients.values[5]);
  b.radius = coefficients.values[6];
  b.inliers = static_cast<int>(inliers.indices.size());
  if (!b.axis.allFinite() || b.axis.norm() < 1e-9 || !std::isfinite(b.radius)) {
    why = "degenerate cylinder";
    return std::nullopt;
  }
  b.axis.normalize();
  if (b.axis.dot(plane.n) < 0)
    b.axis = -b.axis;
  if (b.inliers < params.boreMinPoints / 3 || b.inliers < 0.2 * side->size()) {
    why = "the cylinder (radius " + std::to_string(b.radius * 1000) + " mm, axis " + std::to_string(b.axis.x()) + " " +
          std::to_string(b.axis.y()) + " " + std::to_string(b.axis.z()) + ") holds " + std::to_string(b.inliers) +
          " of " + std::to_string(side->size()) + " side points";
    return std::nullopt;
  }
  // The bore's axis must run through the mouth found on the wall.
  const Eigen::Vector3d onAxis(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  const Eigen::Vector3d off = mouth.centre - onAxis;
  if ((off - off.dot(b.axis) * b.axis).norm() > 0.3 * mouth.radius) {
    why = "the cylinder's axis misses the mouth";
    return std::nullopt;
  }
  if (std::abs(b.radius - mouth.radius) > params.diameterTolerance * rExpected) {
    why = "bore radius " + std::to_string(b.radius * 1000) + " mm does not match the mouth";
    return std::nullopt;
  }
  // Where the axis meets the wall (b.axis is within boreMaxTiltDeg of n, so n^T a > 0).
  b.mouth = onAxis - plane.signedDistance(onAxis) / plane.n.dot(b.axis) * b.axis;
  setCylinderCovariance(b, *side, inliers.indices);
  return b;
}

} // namespace p2pvs
