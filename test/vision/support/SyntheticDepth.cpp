// SPDX-License-Identifier: GPL-2.0-or-later
#include "SyntheticDepth.h"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <visp3/core/vpMath.h>

namespace p2pvs::test
{
namespace
{
constexpr double kBaseline = 0.05;
constexpr double kSubpixel = 0.08;

Eigen::Matrix3d rotation(const vpHomogeneousMatrix &M)
{
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      R(r, c) = M[r][c];
  return R;
}
Eigen::Vector3d translation(const vpHomogeneousMatrix &M)
{
  return {M[0][3], M[1][3], M[2][3]};
}
} // namespace

double castRay(const SyntheticScene &scene, const Eigen::Vector3d &o, const Eigen::Vector3d &d, bool *inHole)
{
  const double inf = std::numeric_limits<double>::infinity();
  if (inHole)
    *inHole = false;
  if (o.z() >= 0 || d.z() <= 0)
    return inf;
  const double tWall = -o.z() / d.z();
  const Eigen::Vector3d p = o + tWall * d;
  for (const SyntheticHole &h : scene.holes) {
    const Eigen::Vector3d q = p - h.centre;
    if ((q - q.dot(h.axis) * h.axis).norm() >= h.radius)
      continue;
    // Inside the mouth: the ray is inside the infinite cylinder at tWall, so it leaves it at the larger root.
    const Eigen::Vector3d m = o - h.centre;
    const Eigen::Vector3d mr = m - m.dot(h.axis) * h.axis, dr = d - d.dot(h.axis) * h.axis;
    const double A = dr.squaredNorm(), B = 2 * mr.dot(dr), C = mr.squaredNorm() - h.radius * h.radius;
    const double disc = B * B - 4 * A * C;
    const double tSide = (A > 1e-15 && disc >= 0) ? (-B + std::sqrt(disc)) / (2 * A) : inf;
    const double da = d.dot(h.axis);
    const double tBottom = da > 1e-12 ? (h.depth - m.dot(h.axis)) / da : inf;
    if (inHole)
      *inHole = true;
    return std::min(tSide, tBottom);
  }
  return tWall;
}

std::vector<std::uint16_t> renderDepth(const SyntheticScene &scene, const vpHomogeneousMatrix &wMc,
                                       const CameraIntrinsics &K, const SensorEffects &effects)
{
  const Eigen::Matrix3d R = rotation(wMc);
  const Eigen::Vector3d o = translation(wMc);
  const Eigen::Vector3d right = o + R.col(0) * kBaseline;
  std::mt19937 rng(effects.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<std::uint16_t> depth(static_cast<std::size_t>(K.width) * K.height, 0);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d rc((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      bool inHole = false;
      const double z = castRay(scene, o, R * rc, &inHole);   // rc has z = 1, so t is the depth
      const double noise = effects.noise ? gauss(rng) : 0.0; // drawn for every pixel: the stream stays aligned
      if (!std::isfinite(z) || z <= 0)
        continue;
      if (effects.leftBand && u - K.fx * kBaseline / z < 0)
        continue;
      if (effects.shadow && inHole) {
        const Eigen::Vector3d x = o + z * (R * rc);
        const double tRight = castRay(scene, right, x - right);
        if (tRight < 1 - 1e-4 / (x - right).norm())
          continue;
      }
      const double sigma = z * z * kSubpixel / (K.fx * kBaseline);
      const double mm = std::round((z + sigma * noise) * 1000.0);
      depth[static_cast<std::size_t>(v) * K.width + u] = static_cast<std::uint16_t>(std::clamp(mm, 0.0, 65535.0));
    }
  return depth;
}

vpHomogeneousMatrix holePose(const SyntheticHole &hole)
{
  const Eigen::Vector3d z = hole.axis.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  vpHomogeneousMatrix M;
  for (int r = 0; r < 3; ++r) {
    M[r][0] = x(r);
    M[r][1] = y(r);
    M[r][2] = z(r);
    M[r][3] = hole.centre(r);
  }
  return M;
}

vpHomogeneousMatrix scanPose(double d, double l, double thetaDeg, double phiDeg)
{
  const vpHomogeneousMatrix T(l, 0, -d, 0, 0, 0);
  const vpHomogeneousMatrix Ry(0, 0, 0, 0, vpMath::rad(thetaDeg), 0);
  const vpHomogeneousMatrix Rx(0, 0, 0, vpMath::rad(phiDeg), 0, 0);
  return T * Ry * Rx;
}

bool holeInView(const SyntheticHole &hole, const vpHomogeneousMatrix &wMc, const CameraIntrinsics &K, double margin)
{
  const vpHomogeneousMatrix cMh = wMc.inverse() * holePose(hole);
  for (int k = 0; k < 72; ++k) {
    const double a = k * 2 * M_PI / 72;
    const vpColVector ph{hole.radius * std::cos(a), hole.radius * std::sin(a), 0, 1};
    const vpColVector pc = cMh * ph;
    if (pc[2] <= 0.17)
      return false;
    const double u = K.fx * pc[0] / pc[2] + K.cx, v = K.fy * pc[1] / pc[2] + K.cy;
    const double band = K.fx * kBaseline / pc[2];
    if (u < band + margin || u > K.width - 1 - margin || v < margin || v > K.height - 1 - margin)
      return false;
  }
  return true;
}

void poseErrors(const vpHomogeneousMatrix &detected, const vpHomogeneousMatrix &truth, double &centre, double &axisDeg)
{
  centre = (detected.getTranslationVector() - truth.getTranslationVector()).frobeniusNorm();
  double dot = 0;
  for (int r = 0; r < 3; ++r)
    dot += detected[r][2] * truth[r][2];
  axisDeg = vpMath::deg(std::acos(std::clamp(dot, -1.0, 1.0)));
}

} // namespace p2pvs::test
