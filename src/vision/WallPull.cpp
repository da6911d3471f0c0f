// SPDX-License-Identifier: GPL-2.0-or-later
#include "WallPull.h"

#include <algorithm>
#include <cmath>

namespace p2pvs
{

double inlierPull(const std::vector<double> &residuals, const std::vector<double> &sigma2)
{
  const std::size_t n = residuals.size();
  if (n < 50 || sigma2.size() != n)
    return 0;
  double mean = 0, meanVar = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mean += residuals[i];
    meanVar += sigma2[i];
  }
  const double N = static_cast<double>(n);
  mean /= N;
  meanVar /= N * N; // the variance of the mean of the residuals, by the noise model
  // From the median, which a share eps of points on one side moves by some 1.25 eps sigma only: the biweight then
  // starts on the wall's points, not between them and the others.
  std::vector<double> sorted = residuals;
  const auto mid = sorted.begin() + static_cast<long>(n / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  double centre = *mid;
  std::vector<double> inverseCut(n); // 1 / (cut sigma_i), 0 for a point without noise
  for (std::size_t i = 0; i < n; ++i)
    inverseCut[i] = sigma2[i] > 0 ? 1 / (kWallPullCut * std::sqrt(sigma2[i])) : 0.0;
  for (int iteration = 0; iteration < 30; ++iteration) {
    double sw = 0, swr = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = (residuals[i] - centre) * inverseCut[i];
      if (!(inverseCut[i] > 0) || std::abs(z) >= 1)
        continue;
      const double w = (1 - z * z) * (1 - z * z) * inverseCut[i] * inverseCut[i]; // and by the point's noise
      sw += w;
      swr += w * residuals[i];
    }
    if (!(sw > 0))
      return 0;
    const double next = swr / sw;
    const bool settled = std::abs(next - centre) < 1e-2 * std::sqrt(meanVar);
    centre = next;
    if (settled)
      break;
  }
  const double delta = centre - mean;
  return std::sqrt(std::max(0.0, delta * delta - kWallPullSpread * meanVar) + kWallPullUnseen * meanVar);
}

} // namespace p2pvs
