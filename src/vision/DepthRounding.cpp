// SPDX-License-Identifier: GPL-2.0-or-later
#include "DepthRounding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace p2pvs
{

namespace
{

constexpr int kQuarters = 4; // table entries per level

double normalCdf(double x)
{
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

} // namespace

DepthRoundingBias::DepthRoundingBias(const DepthNoiseModel &noise, double zNear, double zFar, int margin)
    : m_fxB(noise.fx * noise.baseline), m_step(noise.disparityStep)
{
  const double u = noise.quantisation, s = noise.subpixel;
  if (!(m_step > 0) || !(u > 0) || !(s > 0) || !(zNear > 0) || !(zFar >= zNear) || !(m_fxB > 0))
    return;
  const int reach = static_cast<int>(std::ceil(6 * s / m_step)) + 1; // levels the noise reaches either side
  // P_{n+k}(d) for d a quarter j of the way from level n to n + 1: the noisy disparity in level n + k's cell.
  std::array<std::vector<double>, kQuarters> kernel;
  for (int j = 0; j < kQuarters; ++j)
    for (int k = -reach; k <= reach; ++k) {
      const double t = static_cast<double>(j) / kQuarters;
      kernel[static_cast<std::size_t>(j)].push_back(normalCdf((k + 0.5 - t) * m_step / s) -
                                                    normalCdf((k - 0.5 - t) * m_step / s));
    }
  const long nLo = static_cast<long>(std::floor(m_fxB / zFar / m_step)) - margin - 1;
  const long nHi = static_cast<long>(std::ceil(m_fxB / zNear / m_step)) + margin + 1;
  std::vector<double> eps(static_cast<std::size_t>(nHi - nLo + 1 + 2 * reach));
  for (std::size_t i = 0; i < eps.size(); ++i) {
    const long k = nLo - reach + static_cast<long>(i);
    const double z = k > 0 ? m_fxB / (static_cast<double>(k) * m_step) : 0.0;
    eps[i] = k > 0 ? u * std::floor(z / u + 0.5) - z : 0.0;
  }
  m_first = nLo * kQuarters;
  m_table.resize(static_cast<std::size_t>((nHi - nLo) * kQuarters + 1));
  for (std::size_t e = 0; e < m_table.size(); ++e) {
    const long n = nLo + static_cast<long>(e) / kQuarters;
    const std::vector<double> &p = kernel[e % kQuarters];
    double b = 0;
    for (int k = -reach; k <= reach; ++k)
      b += p[static_cast<std::size_t>(k + reach)] * eps[static_cast<std::size_t>(n - nLo + k + reach)];
    m_table[e] = b;
  }
}

double DepthRoundingBias::at(double z, int shift) const
{
  if (m_table.empty() || !(z > 0))
    return 0;
  const double x = (m_fxB / z / m_step + shift) * kQuarters - static_cast<double>(m_first);
  const double lo = std::floor(x);
  const long i = static_cast<long>(lo);
  if (i < 0 || i + 1 >= static_cast<long>(m_table.size()))
    return 0;
  const double f = x - lo;
  return (1 - f) * m_table[static_cast<std::size_t>(i)] + f * m_table[static_cast<std::size_t>(i + 1)];
}

Eigen::Matrix3d roundingOffsetCovariance(const WallPlane &plane, const Cloud &sample, const std::vector<int> &inliers,
                                         const Eigen::Matrix3d &Ainv, const DepthNoiseModel &noise)
{
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  if (!(noise.disparityStep > 0) || inliers.empty())
    return S;
  // b is taken at the plane's depth on each inlier's ray, not at its measured depth: the noise that spreads the
  // measured depths is what b is the mean over.
  const auto planeDepth = [&](const Eigen::Vector3d &p) {
    const double np = plane.n.dot(p);
    return np > 0 ? p.z() * -plane.offset / np : 0.0;
  };
  double zNear = std::numeric_limits<double>::max(), zFar = 0;
  for (int i : inliers) {
    const double z = planeDepth(sample[i].getVector3fMap().cast<double>());
    if (z > 0) {
      zNear = std::min(zNear, z);
      zFar = std::max(zFar, z);
    }
  }
  if (!(zFar > 0))
    return S;
  const DepthRoundingBias bias(noise, zNear, zFar, kRoundingShifts);
  std::array<Eigen::Vector3d, 2 * kRoundingShifts + 1> g;
  g.fill(Eigen::Vector3d::Zero());
  for (int i : inliers) {
    const Eigen::Vector3d p = sample[i].getVector3fMap().cast<double>();
    const double z = planeDepth(p);
    if (!(z > 0))
      continue;
    const Eigen::Vector3d w = plane.heightJacobian(p).transpose() * (plane.n.dot(p) / p.z());
    for (int m = -kRoundingShifts; m <= kRoundingShifts; ++m)
      g[static_cast<std::size_t>(m + kRoundingShifts)] += w * bias.at(z, m);
  }
  for (const Eigen::Vector3d &gm : g) {
    const Eigen::Vector3d theta = Ainv * gm;
    S += theta * theta.transpose();
  }
  return S / static_cast<double>(g.size());
}

} // namespace p2pvs
