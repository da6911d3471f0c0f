// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <vector>

#include <Eigen/Core>

#include "RimCircle.h"
#include "RimExtraction.h"
#include <p2pvs/vision/HoleDetectorParams.h>

namespace p2pvs
{

//! What the camera declares about a rim taken from pixel edges only (HoleDetectorParams::flyingPixels).
struct EdgeOnlyRimModel {
  double openingSigmas = 3;  //!< the labels' threshold behind the wall, in sigma_z (HoleDetectorParams::openingSigmas)
  DepthNoiseModel noise;     //!< sigma_z and the quantisation at a depth (the threshold's)
  double flyingFraction = 0; //!< the share of depth-edge pixels that fly (HoleDetectorParams::flyingFraction)
  double flyingJump = 0.02;  //!< m; a step this deep or more makes its pixels fly (HoleDetectorParams::flyingJump)
  //! rad; beyond this incidence a surface reads no depth (HoleDetectorParams::grazingLimit)
  double grazingLimit = 1.5707963267948966;
};

//! The model the detector's parameters declare.
EdgeOnlyRimModel edgeOnlyRimModel(const HoleDetectorParams &params);

//! What edgeOnlyRimTerm() finds: the centre's covariance term and the model's mean moves of the circle.
struct EdgeOnlyRimTerm {
  //! \f$ \beta \beta^T + S \f$ in the wall (camera frame, m^2, rank 2); zero when too few points are on the circle
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  //! S alone, the bumps' spread (camera frame, m^2, rank 2): the share of covariance that a rim sector term, which
  //! sees the same runs of bumped points in the residuals, also estimates
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  /*!
    What the circle fit's own covariance \f$ \hat s^2 A^{-1} \f$ (RimCircle::centreCovariance) took for noise that
    is the model's pattern: \f$ \max(0, \sum r_k^2 - \sum (r_k - p_k)^2) / (N - 3)\, [A^{-1}]_{cc} \f$ over the
    points on the circle (camera frame, m^2, rank 2; N - 2 with the radius held). The pattern is covered by
    \f$ \beta\beta^T \f$ and the sectors; counted in the residual scale too it is counted twice.
  */
  Eigen::Matrix3d fitScaleExcess = Eigen::Matrix3d::Zero();
  Eigen::Vector3d centreShift = Eigen::Vector3d::Zero(); //!< the model's mean move of the centre, in the wall (m)
  //! The model's mean change of the free radius (m; 0 when the radius is held): a radius off the hole's by this much
  //! is the model's, not a distortion it leaves unexplained.
  double radiusShift = 0;
  //! For each point of the cluster (in its order), the residual the model leaves it on the fitted circle,
  //! \f$ \delta_k + \mu \ell_k + J_k^T \Delta x \f$ with \f$ \Delta x \f$ the fit's step; 0 off the circle: the part of
  //! the rim's raggedness that is the model's, not shared noise (rimSectorCovariance's pattern).
  std::vector<double> pattern;
};

/*!
  The two ways an edge-only rim leaves the circle's centre off, which the residuals cannot show (a displacement of
  the rim that is a harmonic of order one moves the centre and leaves no residual), as a mean and a spread.

  - **The seen half's crease.** Where the bore's side is seen behind the mouth (the ray through a point just inside
    the rim goes on outwards, in the wall, as it goes deeper: \f$ \tan\alpha_r = (t \cdot u) / |r \cdot n| > 0 \f$,
    t the ray's part in the wall, u the outward radial unit vector), a pixel whose ray meets the bore's side less
    than the labels' threshold \f$ \tau = k \sigma_z + q \f$ behind the wall is labelled Wall: the label edge lies
    \f$ \tau \tan\alpha_r \f$ inside the mouth there. Its radial shift is \f$ \delta_k = -\tau \tan\alpha_r \f$,
    unless the bore's side is seen there beyond the grazing limit (its incidence cosine, \f$ t \cdot u \f$ for the
    unit ray, below the limit's): it reads no depth, is an opening pixel, and the label edge is the mouth's.
  - **The flying pixels' bumps.** Where the step at the edge is deeper than the flying jump (the hidden half, where
    the wall hides the bore, and near the seen half's ends: \f$ \tau + F / (2\tan\alpha_r) > \f$ jump), the wall
    pixel of a pair flies with probability f and reads a depth drawn between the wall's and the far surface's, the
    bore's far side 2R / tan(alpha) behind the wall: beyond the threshold, with probability
    \f$ 1 - \tau \tan\alpha / (2R) \f$, it is an opening pixel and moves its pair out by one pixel. With the wall
    on three or four of its sides it opens nothing round it (unfattenOpenings with flyingPixels), and a flown
    fattened pixel changes nothing. So the bump along the pair has mean and second moment
    \f$ \mu = m_2 = f (1 - \tau \tan\alpha / (2R)) \f$ pixels; radially it is that times the pair's length along
    u, \f$ \ell_k = |p_k \cdot u| \f$.

  With the least squares of the fit (its Jacobian \f$ J_k = (-u_k, -1) \f$, or without the radius when it is
  held), \f$ A = \sum J_k J_k^T \f$, the centre's bias and spread are
  \f[ \beta = [A^{-1} \textstyle\sum_k J_k (\delta_k + \mu \ell_k)]_{c}, \qquad
      S = [A^{-1} (\textstyle\sum_k J_k J_k^T (m_2 - \mu^2) \ell_k^2) A^{-1}]_{cc}, \f]
  over the rim's points within thresholdPixels footprints of the circle; the term is
  \f$ \beta \beta^T + S \f$ in the wall (camera frame, m^2, rank 2). The bias is not taken off the centre (the pose
  is the detector's); the covariance covers it. A frontal view (\f$ \alpha \to 0 \f$, bumps all round) gets the
  spread only.
*/
EdgeOnlyRimTerm edgeOnlyRimTerm(const std::vector<RimPoint> &rim, const std::vector<int> &cluster,
                                const Eigen::Vector3d &n, const RimCircle &circle, double thresholdPixels,
                                const EdgeOnlyRimModel &model);

/*!
  What term adds to a covariance that holds the rim's sector term (rimSectorCovariance, on the residuals less
  term.pattern): the mean move \f$ \beta\beta^T \f$ whole, and the bumps' spread S only where it exceeds the
  sectors' (the part of \f$ S - \Sigma_{sectors} \f$ with positive eigenvalues): the sectors see the same runs of
  bumped points in the residuals, and the two would count them twice. Less term.fitScaleExcess, the share of the
  pattern the circle fit's residual scale holds.
*/
Eigen::Matrix3d edgeOnlyRimShare(const EdgeOnlyRimTerm &term, const Eigen::Matrix3d &sectors);

} // namespace p2pvs
