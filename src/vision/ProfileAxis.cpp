// SPDX-License-Identifier: GPL-2.0-or-later
#include "ProfileAxis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "AxisBasis.h"
#include "DepthCloud.h"
#include "PixelFootprint.h"
#include "RimExtraction.h"

namespace p2pvs
{

namespace
{

//! The deepest points inside the mouth left out: within this many sigma_z and this much (m) of the deepest.
constexpr double kBottomMarginSigmas = 4;
constexpr double kBottomMargin = 2e-3;
//! The width (m) of the ring of the face about the mouth whose quadric the axis's crossing is taken on.
constexpr double kFaceRing = 8e-3;

//! The largest turn of the axis (rad) one step of the fit may make.
constexpr double kMaxTurn = 0.02;

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

/*!
  A point's residual e = rho - r(t) to the profile about the axis (c, a), and its Jacobian in the step
  (alpha_1, alpha_2, beta_1, beta_2, gamma): c + alpha_k f_k + gamma a, a + beta_k f_k (docs/detector.md).
*/
bool residual(const Eigen::Vector3d &p, const Eigen::Vector3d &c, const Eigen::Vector3d &a, const Eigen::Vector3d &f1,
              const Eigen::Vector3d &f2, const BoreProfile &profile, double &e, Vec5 &J)
{
  const Eigen::Vector3d w = p - c;
  const double t = a.dot(w);
  const Eigen::Vector3d rho = w - t * a;
  const double d = rho.norm();
  if (!(d > 0))
    return false;
  const Eigen::Vector3d u = rho / d;
  const double k = profile.slope(t);
  e = d - profile.at(t);
  const double u1 = u.dot(f1), u2 = u.dot(f2);
  J << -u1, -u2, -(t + k * d) * u1, -(t + k * d) * u2, k;
  return true;
}

/*!
  Where the axis (through p0, on the wall plane, along a) crosses the part's face round the mouth: the face as the
  quadric height over the wall plane h(x, y) = c0 + c1 x + c2 y + c3 x^2 + c4 x y + c5 y^2 (x, y along e1, e2 from
  p0) fitted to the wall's points of a ring about the axis beyond the chamfer, and the crossing s n.a = h(s e1.a,
  s e2.a) solved by Newton from s = 0. The wall plane is the frame's, some centimetres across: on a curved face
  (the bosses) it lies off the face at the mouth by up to a millimetre. Empty when the ring holds too few points.
*/
std::optional<Eigen::Vector3d> axisOnSurface(const Cloud &cloud, const std::vector<PixelClass> &labels,
                                             const CameraIntrinsics &K, const WallPlane &plane,
                                             const Eigen::Vector3d &p0, const Eigen::Vector3d &a,
                                             const BoreProfile &profile, double footprint, double sigmaZ)
{
  const double tilt = std::acos(std::clamp(std::abs(plane.n.dot(a)), 0.0, 1.0));
  // The mouth's widest reach on a face tilted to the axis: a chamfer's outer edge at (R + w) / (1 - tan(tilt)).
  const double inner = (profile.radius + profile.chamferWidth) / std::max(0.3, 1 - std::tan(tilt)) + 2 * footprint;
  const double outer = inner + kFaceRing;
  const double reachPx = outer * K.fx / std::max(p0.z(), 1e-3) + 2;
  const double uc = K.fx * p0.x() / p0.z() + K.cx, vc = K.fy * p0.y() / p0.z() + K.cy;
  const int u0 = std::max(0, static_cast<int>(uc - reachPx)),
            u1 = std::min(K.width - 1, static_cast<int>(uc + reachPx));
  const int v0 = std::max(0, static_cast<int>(vc - reachPx)),
            v1 = std::min(K.height - 1, static_cast<int>(vc + reachPx));
  std::vector<Eigen::Vector3d> ring;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * K.width + u;
      const pcl::PointXYZ &q = cloud[i];
      if (labels[i] != PixelClass::Wall || !std::isfinite(q.z))
        continue;
      const Eigen::Vector3d w = Eigen::Vector3d(q.x, q.y, q.z) - p0;
      const double rho = (w - a.dot(w) * a).norm();
      if (rho >= inner && rho <= outer)
        ring.push_back(w);
    }
  if (ring.size() < 30)
    return std::nullopt;
  const auto row = [&](double x, double y) {
    Eigen::Matrix<double, 1, 6> r;
    r << 1, x, y, x * x, x * y, y * y;
    return r;
  };
  Eigen::Matrix<double, 6, 1> coef = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<char> use(ring.size(), 1);
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::MatrixXd A(ring.size(), 6);
    Eigen::VectorXd h(ring.size());
    int m = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      if (!use[i])
        continue;
      A.row(m) = row(plane.e1.dot(ring[i]), plane.e2.dot(ring[i]));
      h(m++) = plane.n.dot(ring[i]);
    }
    if (m < 30)
      return std::nullopt;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A.topRows(m));
    if (qr.rank() < 6)
      return std::nullopt;
    coef = qr.solve(h.head(m));
    // Once more without what lies off the face by more than 3 sigma_z (the chamfer's reach, an edge's pixel).
    for (std::size_t i = 0; i < ring.size(); ++i)
      use[i] = std::abs(plane.n.dot(ring[i]) - row(plane.e1.dot(ring[i]), plane.e2.dot(ring[i])) * coef) <= 3 * sigmaZ;
  }
  const double ax = plane.e1.dot(a), ay = plane.e2.dot(a), an = plane.n.dot(a);
  double s = 0;
  for (int it = 0; it < 10; ++it) {
    const double x = s * ax, y = s * ay;
    const double g = s * an - row(x, y) * coef;
    const double dg =
        an - (coef(1) * ax + coef(2) * ay + 2 * coef(3) * x * ax + coef(4) * (x * ay + y * ax) + 2 * coef(5) * y * ay);
    if (!(std::abs(dg) > 1e-6))
      return std::nullopt;
    s -= g / dg;
  }
  if (!std::isfinite(s) || std::abs(s) > inner)
    return std::nullopt;
  return p0 + s * a;
}

} // namespace

std::optional<ProfileAxisFit> fitProfileAxis(const ProfileAxisInput &in, std::string &why)
{
  const std::size_t n = in.points.size();
  if (!(in.profile.radius > 0) || (in.profile.chamferWidth > 0 && !(in.profile.chamferDepth > 0))) {
    why = "no bore profile (radius, chamfer depth)";
    return std::nullopt;
  }
  if (!in.weights.empty() && in.weights.size() != n) {
    why = "one weight per point";
    return std::nullopt;
  }
  if (static_cast<int>(n) < in.minPoints) {
    why = "only " + std::to_string(n) + " mouth points";
    return std::nullopt;
  }
  // Without a chamfer the profile is the same all along the axis: the centre's slide along it is not fitted.
  const int p = in.profile.chamferWidth > 0 ? 5 : 4;
  const double L = in.profile.radius; // beta's scale: a turn of beta moves the mouth's points by about beta R
  Eigen::Vector3d c = in.centre, a = in.axis.normalized();
  const auto weight = [&](std::size_t i) { return in.weights.empty() ? 1.0 : in.weights[i]; };
  std::vector<char> keep(n, 1);
  // The points kept: those within max(trimSigmas sigma_i, limit) of the profile at (c, a), sigma_i = 1 / sqrt(w_i);
  // limit halves from trimStart at each step, so a start some millimetres off keeps the points it needs.
  const auto trim = [&](const Eigen::Vector3d &cc, const Eigen::Vector3d &aa, double limit) {
    const auto [f1, f2] = basisAcross(aa);
    int kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double e;
      Vec5 J;
      keep[i] = residual(in.points[i], cc, aa, f1, f2, in.profile, e, J) &&
                std::abs(e) <= std::max(in.trimSigmas / std::sqrt(weight(i)), limit);
      kept += keep[i];
    }
    return kept;
  };
  // The weighted cost of the points kept, and its normal equations.
  const auto normal = [&](const Eigen::Vector3d &cc, const Eigen::Vector3d &aa, Mat5 *H, Vec5 *g) {
    const auto [f1, f2] = basisAcross(aa);
    double cost = 0;
    if (H)
      H->setZero();
    if (g)
      g->setZero();
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i])
        continue;
      double e;
      Vec5 J;
      if (!residual(in.points[i], cc, aa, f1, f2, in.profile, e, J))
        continue;
      if (p == 4)
        J(4) = 0;
      J.segment<2>(2) /= L;
      const double w = weight(i);
      cost += w * e * e;
      if (H)
        H->selfadjointView<Eigen::Lower>().rankUpdate(J, w);
      if (g)
        *g += w * e * J;
    }
    if (H)
      *H = H->selfadjointView<Eigen::Lower>();
    return cost;
  };
  const auto apply = [&](const Vec5 &step, Eigen::Vector3d &cc, Eigen::Vector3d &aa) {
    const auto [f1, f2] = basisAcross(a);
    cc = c + step(0) * f1 + step(1) * f2 + step(4) * a;
    aa = (a + step(2) / L * f1 + step(3) / L * f2).normalized();
  };

  double lambda = 1e-3;
  int it = 0;
  bool converged = false;
  double lastStep = std::numeric_limits<double>::infinity(); // the last step's size (m, its turn scaled by L)
  for (; it < in.iterations && !converged; ++it) {
    if (trim(c, a, in.trimStart * std::pow(0.5, it)) < in.minPoints) {
      why = "only " + std::to_string(std::count(keep.begin(), keep.end(), 1)) + " mouth points near the profile";
      return std::nullopt;
    }
    Mat5 H;
    Vec5 g;
    const double cost = normal(c, a, &H, &g);
    if (p == 4)
      H(4, 4) = 1; // gamma is not a parameter: its row and column are zero but for this
    bool stepped = false;
    for (int tries = 0; tries < 12 && !stepped; ++tries) {
      Mat5 A = H;
      A.diagonal() += lambda * H.diagonal();
      Vec5 step = -A.ldlt().solve(g);
      if (!step.allFinite())
        break;
      // A trust region: a plane's cut fits the cylinder tilted as far the other way as well as the true one
      // (ProfileAxis.AnEllipseOfSemiAxesRAndROverCosTIsTheCutOfTheCylinderTiltedT), and a full Gauss-Newton step from
      // a start some degrees off can land nearer that mirror; a step turns the axis by kMaxTurn at most.
      const double turn = step.segment<2>(2).norm() / L;
      if (turn > kMaxTurn)
        step *= kMaxTurn / turn;
      Eigen::Vector3d c2, a2;
      apply(step, c2, a2);
      if (normal(c2, a2, nullptr, nullptr) <= cost) {
        c = c2;
        a = a2;
        lambda = std::max(1e-9, lambda / 3);
        stepped = true;
        lastStep = step.norm();
        converged = step.head<2>().norm() < 1e-9 && step.segment<2>(2).norm() < 1e-9 && std::abs(step(4)) < 1e-9;
      } else {
        lambda *= 4;
      }
    }
    if (!stepped)
      converged = true; // no step lowers the cost: a minimum to the precision of the arithmetic
  }
  const int kept = trim(c, a, 0);
  Mat5 H;
  const double cost = normal(c, a, &H, nullptr);
  double wsum = 0;
  for (std::size_t i = 0; i < n; ++i)
    wsum += keep[i] ? weight(i) : 0.0;
  if (kept <= p || !(wsum > 0)) {
    why = "only " + std::to_string(kept) + " mouth points near the profile";
    return std::nullopt;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H.topLeftCorner(p, p));
  const double lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
  ProfileAxisFit out;
  out.condition = lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
  out.kept = kept;
  out.iterations = it;
  out.rms = std::sqrt(cost / wsum);
  if (!(out.condition <= in.maxCondition)) {
    why = "the mouth does not determine the axis (condition number " + std::to_string(out.condition) + ")";
    return std::nullopt;
  }
  // The trimming may trade a point in and out at the end: a last step within a micrometre is a solution.
  if (!converged && !(lastStep < 1e-6)) {
    why = "the mouth's profile fit did not converge in " + std::to_string(in.iterations) + " steps";
    return std::nullopt;
  }
  if (a.dot(in.axis) < 0)
    a = -a;
  out.centre = c;
  out.axis = a;
  // sigma^2 (J^T W J)^-1 for weights known up to a factor, mapped from the step's scaled coordinates.
  const Eigen::MatrixXd C = cost / (kept - p) * H.topLeftCorner(p, p).inverse();
  const auto [f1, f2] = basisAcross(a);
  Eigen::Matrix<double, 6, 5> G = Eigen::Matrix<double, 6, 5>::Zero();
  G.block<3, 1>(0, 0) = f1;
  G.block<3, 1>(0, 1) = f2;
  G.block<3, 1>(3, 2) = f1 / L;
  G.block<3, 1>(3, 3) = f2 / L;
  G.block<3, 1>(0, 4) = a;
  out.covariance = G.leftCols(p) * C * G.leftCols(p).transpose();
  if (!out.covariance.allFinite()) {
    why = "non-finite covariance of the mouth's profile fit";
    return std::nullopt;
  }
  return out;
}

std::optional<BoreAxis> boreAxisFromMouth(const Cloud &cloud, const std::vector<PixelClass> &labels,
                                          const std::vector<RimPoint> &rim, const std::vector<int> &mouthRim,
                                          const CameraIntrinsics &K, const WallPlane &plane, const RimCircle &mouth,
                                          const Eigen::Vector3d &priorAxis, const BoreProfile &profile,
                                          const HoleDetectorParams &params, std::string &why)
{
  ProfileAxisInput in;
  in.profile = profile;
  in.axis = priorAxis.normalized();
  in.centre = mouth.centre;
  const double footprint = pixelFootprint(mouth.centre.z(), plane, K);
  const double sigmaZ = params.noise.sigma(mouth.centre.z()) + params.noise.quantisation;
  // The rim where the wall occludes what lies behind (no depth beyond, or far behind): the edge's ray at the depth
  // of its wall pixel, the lip of the mouth, to a pixel edge's quantisation across and the depth noise along.
  const double sigmaEdge = std::hypot(footprint / std::sqrt(12.0), 0.3 * sigmaZ);
  for (const int i : mouthRim) {
    const RimPoint &q = rim[static_cast<std::size_t>(i)];
    if (q.fromDepth)
      continue;
    // The wall pixel of the pair: of the two pixels the edge lies between, the one away from the opening.
    const bool across = std::abs(q.u - std::round(q.u)) > 0.25; // the pair is side by side along u
    int uw = static_cast<int>(std::lround(q.u)), vw = static_cast<int>(std::lround(q.v));
    int ua = uw, va = vw, ub = uw, vb = vw;
    if (across) {
      ua = static_cast<int>(std::floor(q.u));
      ub = ua + 1;
    } else {
      va = static_cast<int>(std::floor(q.v));
      vb = va + 1;
    }
    Eigen::Vector3d pa, pb;
    if (!plane.intersect(pixelRay(K, ua, va), pa) || !plane.intersect(pixelRay(K, ub, vb), pb))
      continue;
    const bool aIsWall = (pa - q.onEdge).dot(q.toOpening) < (pb - q.onEdge).dot(q.toOpening);
    uw = aIsWall ? ua : ub;
    vw = aIsWall ? va : vb;
    if (uw < 0 || vw < 0 || uw >= K.width || vw >= K.height)
      continue;
    const pcl::PointXYZ &w = cloud[static_cast<std::size_t>(vw) * K.width + uw];
    if (!std::isfinite(w.z) || !(w.z > 0))
      continue;
    in.points.push_back(pixelRay(K, q.u, q.v) * w.z);
    in.weights.push_back(1.0 / (sigmaEdge * sigmaEdge));
  }
  const int edges = static_cast<int>(in.points.size());
  // What is measured inside the mouth (the chamfer and the bore's side deeper than the wall's threshold; the bottom
  // and the face beyond, far off the profile, are trimmed), within reach of the rim circle.
  const double reach = std::max(1.5 * (profile.radius + profile.chamferWidth), mouth.radius + 3 * footprint);
  const int u0 = std::max(0, static_cast<int>(mouth.umin) - 2),
            u1 = std::min(K.width - 1, static_cast<int>(mouth.umax) + 2);
  const int v0 = std::max(0, static_cast<int>(mouth.vmin) - 2),
            v1 = std::min(K.height - 1, static_cast<int>(mouth.vmax) + 2);
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * K.width + u;
      const pcl::PointXYZ &q = cloud[i];
      if (labels[i] != PixelClass::Opening || !std::isfinite(q.z))
        continue;
      Eigen::Vector3d onWall;
      if (!plane.intersect(pixelRay(K, u, v), onWall) || (onWall - mouth.centre).norm() > reach)
        continue;
      const Eigen::Vector3d b(q.x, q.y, q.z);
      in.points.push_back(b);
      // The depth's error runs along the ray: across the axis it is sigma_z times the sine of their angle.
      const double sine = std::max(0.2, b.normalized().cross(in.axis).norm());
      const double s =
          std::hypot(sine * (params.noise.sigma(q.z) + params.noise.quantisation), footprint / std::sqrt(12.0));
      in.weights.push_back(1.0 / (s * s));
    }
  // A blind bore's bottom is a face across the axis, its edge on the bore's circle and its inside within the
  // trimming's reach of it, all on one side (measured: 0.6 to 0.9 mm inside, 30 to 60 points a frame against 8 to 36
  // on the side): the deepest points along the prior's axis are left out, the bottom's depth noise with them.
  if (in.points.size() > static_cast<std::size_t>(edges)) {
    std::vector<double> depths;
    for (std::size_t i = static_cast<std::size_t>(edges); i < in.points.size(); ++i)
      depths.push_back(in.axis.dot(in.points[i] - in.centre));
    std::vector<double> sorted = depths;
    const auto at = sorted.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), at, sorted.end());
    const double deepest = *at - kBottomMarginSigmas * sigmaZ - kBottomMargin;
    std::size_t k = static_cast<std::size_t>(edges);
    for (std::size_t i = static_cast<std::size_t>(edges); i < in.points.size(); ++i)
      if (depths[i - static_cast<std::size_t>(edges)] < deepest) {
        in.points[k] = in.points[i];
        in.weights[k++] = in.weights[i];
      }
    in.points.resize(k);
    in.weights.resize(k);
  }
  in.minPoints = kMouthAxisMinPoints;
  in.maxCondition = kMouthAxisMaxCondition;
  std::string fitWhy;
  const std::optional<ProfileAxisFit> fit = fitProfileAxis(in, fitWhy);
  if (!fit) {
    why = "the mouth's profile (" + std::to_string(edges) + " rim edges, " +
          std::to_string(in.points.size() - static_cast<std::size_t>(edges)) + " points inside): " + fitWhy;
    return std::nullopt;
  }
  BoreAxis b;
  b.axis = fit->axis;
  if (b.axis.dot(plane.n) < 0)
    b.axis = -b.axis;
  b.radius = profile.radius;
  b.points = static_cast<int>(in.points.size());
  b.inliers = fit->kept;
  b.mouth = fit->centre;
  if (!(profile.chamferWidth > 0) && std::abs(plane.n.dot(b.axis)) > 0.2) {
    b.mouth = fit->centre - plane.signedDistance(fit->centre) / plane.n.dot(b.axis) * b.axis;
    if (const std::optional<Eigen::Vector3d> onSurface =
            axisOnSurface(cloud, labels, K, plane, b.mouth, b.axis, profile, footprint, sigmaZ))
      b.mouth = *onSurface;
  }
  b.axisCovariance = fit->covariance.bottomRightCorner<3, 3>();
  b.mouthCovariance = fit->covariance.topLeftCorner<3, 3>();
  b.mouthAxisCovariance = fit->covariance.topRightCorner<3, 3>();
  // The bore's axis must run through the mouth found on the wall, as the cylinder's must (BoreAxis.cpp).
  const Eigen::Vector3d off = mouth.centre - b.mouth;
  if ((off - off.dot(b.axis) * b.axis).norm() > 0.3 * mouth.radius + profile.chamferWidth) {
    why = "the mouth's profile axis misses the rim";
    return std::nullopt;
  }
  return b;
}

} // namespace p2pvs
