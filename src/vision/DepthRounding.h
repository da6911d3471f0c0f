// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <vector>

#include <Eigen/Core>

#include "VisionTypes.h"
#include <p2pvs/vision/HoleDetectorParams.h>

namespace p2pvs
{

/*!
  The mean depth error the depth's two roundings leave at a depth z: the disparity fx B / z, with its noise (std s,
  DepthNoiseModel::subpixel), rounded to a level k of the matcher's step Delta (DepthNoiseModel::disparityStep),
  whose depth fx B / (k Delta) is then written to the nearest unit u (DepthNoiseModel::quantisation). Level k is
  read with the probability P_k(d) of the noisy disparity falling in its cell, and its written depth is off by
  eps_k, so
  \f[ b(d) = \sum_k P_k(d)\, \varepsilon_k, \qquad
      \varepsilon_k = u \left\lfloor \frac{f_x B}{k \Delta\, u} + \frac12 \right\rfloor - \frac{f_x B}{k \Delta}. \f]
  The noise spreads the disparity over some 2 s / Delta levels (5 for the D4's 1/32 px and s = 0.08 px), too few
  for the eps_k of neighbouring levels, which step by the level spacing dZ = z^2 Delta / (fx B) modulo u, to average
  out: where dZ is near u/2, u or 3u/2 (0.6, 0.8, 1.0 m with the D435 at 848x480) they nearly repeat and b reaches
  0.1 to 0.2 mm (docs/detector.md#the-depths-two-roundings). Tabulated on the disparities of a depth range, in
  quarters of a level, from one kernel of the level probabilities (the noise's spread is ten quarters).
*/
class DepthRoundingBias
{
public:
  //! Over the depths [zNear, zFar] (m), and margin levels of disparity beyond either end.
  DepthRoundingBias(const DepthNoiseModel &noise, double zNear, double zFar, int margin);
  //! b (m) at depth z, with the disparity shifted by shift levels (|shift| <= margin).
  double at(double z, int shift) const;

private:
  double m_fxB = 0, m_step = 0;
  long m_first = 0; // the table's first entry, in quarter levels
  std::vector<double> m_table;
};

/*!
  The covariance the two roundings add to a plane's parameters theta (WallPlane) fitted by least squares on the
  points p_i (distances' Jacobian J_i, A = sum J_i^T J_i): a mean depth error b_i moves point i along its ray, its
  distance to the plane by b_i n^T p_i / z_i, and the plane by
  \f[ \theta_b = A^{-1} \sum_i J_i^\top \frac{n^\top p_i}{z_i}\, b(d_i). \f]
  Where on the pattern of levels the wall's depth falls is not known to within the pattern's scale (the noise's
  exact spread and the calibrated fx B move it; a frame's depth is known to a fraction of a level), so b is taken
  over the disparities shifted by every whole level within +-kRoundingShifts, each alike likely:
  \f[ \Sigma_q = \frac{1}{2S + 1} \sum_{m=-S}^{S} \theta_b(m)\, \theta_b(m)^\top. \f]
  On a wall at one depth this is the mean square of b round that depth, all in the offset; on a wall whose depth
  spans many levels the b_i average out and it vanishes. Zero without a disparity step (noise.disparityStep 0).
*/
Eigen::Matrix3d roundingOffsetCovariance(const WallPlane &plane, const Cloud &sample, const std::vector<int> &inliers,
                                         const Eigen::Matrix3d &Ainv, const DepthNoiseModel &noise);

//! The levels either side over which roundingOffsetCovariance() takes the pattern: S, a quarter pixel at 1/32 px.
constexpr int kRoundingShifts = 8;

} // namespace p2pvs
