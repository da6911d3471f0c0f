// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <vector>

#include <Eigen/Core>

#include "RimCircle.h"
#include "RimExtraction.h"

namespace p2pvs
{

/*!
  What the rim circle's centre covariance misses when its residuals are shared along the rim: a camera whose edge
  artefacts are declared (fattening undone, flying pixels gated) leaves the rim ragged over runs of neighbouring
  points, not point by point, and the fit's \f$\hat s^2 (J^T J)^{-1}\f$ divides their spread by the points' number.

  The rim's inliers (within thresholdPixels footprints of the circle, a measured point replaced by its pixel edge
  where only the edge is on it, as fitRimCircle() does) are cut into kRimSectors angular sectors g about the centre,
  and the cluster-robust sandwich of the same least squares (centre, and the radius unless held),
  \f[ \Sigma_s = \frac{G}{G-1} A^{-1} \Big(\sum_g s_g s_g^T\Big) A^{-1},\quad s_g = \sum_{i\in g} J_i r_i,\quad
      A = \sum_i J_i J_i^T, \f]
  is compared with the independent residuals' \f$\Sigma_0 = \hat s^2 A^{-1}\f$ on the same points: the centre gets
  the part of \f$\Sigma_s - \Sigma_0\f$ with positive eigenvalues, in the wall (camera frame, m^2, rank 2). A rim
  whose residuals are independent gets next to nothing. With pattern (one value a cluster point, in its order), each
  residual is taken less its pattern value first: a raggedness a model explains (EdgeOnlyRimTerm::pattern, whose own
  term covers it) is not shared noise.
*/
Eigen::Matrix3d rimSectorCovariance(const std::vector<RimPoint> &rim, const std::vector<int> &cluster,
                                    const Eigen::Vector3d &n, const RimCircle &circle, double thresholdPixels,
                                    const std::vector<double> *pattern = nullptr);

//! The sectors the rim's residuals are grouped by (each 22.5 degrees of the mouth).
constexpr int kRimSectors = 16;

} // namespace p2pvs
