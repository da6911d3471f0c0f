// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <vector>

namespace p2pvs
{

/*!
  How far the wall's inliers that are not the wall pulled the least-squares plane's offset: a metal wall's
  mirrored depths, read behind it by millimetres to centimetres (docs/d435.md#materials), fall within the inlier
  distance (3 sigma_z at the wall's far depth, centimetres on a whole frame) all on one side, and the mean of the
  inliers' distances follows them, by the share of such points times their mean distance.

  The wall's own points are symmetric about it with the noise model's spread sigma_i. A redescending M-estimate of
  their centre (Tukey's biweight on r_i / sigma_i, cut at kWallPullCut, iterated from the residuals' median) gives
  points beyond two of their sigmas no weight, and so follows the wall, not the points off it; its distance from
  the least squares' centre (0: the residuals are the distances to the fitted plane),
  \f[ \delta = \hat\mu_{Tukey}(r) - \bar r, \f]
  is the pull, as far as it lies beyond two sigmas (on the project's machined preset, points 5 to 50 mm behind the
  wall, within some 20% of the pull in draws of such mixtures). On a wall without such points delta is the
  difference of two estimates of the same centre, of variance (1 / e - 1) sum(sigma_i^2) / N^2 (e, the biweight's
  efficiency at the cut, about 0.5: kWallPullSpread = 1 / e - 1); what the plane's offset takes is the square
  beyond that,
  \f[ b^2 = \max\!\Big(0,\ \delta^2 - \kappa \sum_i \sigma_i^2 / N^2\Big)
           + \lambda \sum_i \sigma_i^2 / N^2, \f]
  so that a wall the noise alone explains gets little beyond lambda. The second term is the pull the biweight cannot
  see: wrong depths within its cut (a bead-blasted wall's 2 to 10 mm at 1 m, 0.5 to 2.6 sigma) weigh almost as the
  wall's own points, and a share of a percent of them moves the mean by less than delta's own noise; lambda
  (kWallPullUnseen) is the square of what remained, in units of the mean's standard deviation
  (docs/detector.md#a-mirroring-walls-inliers). Returns b (m).
*/
double inlierPull(const std::vector<double> &residuals, const std::vector<double> &sigma2);

//! The biweight's cut, in the noise model's sigmas.
constexpr double kWallPullCut = 2.0;
//! The variance of the biweight's centre less the mean's, in units of the mean's, on Gaussian noise (1 / e - 1).
constexpr double kWallPullSpread = 1.1;
/*!
  The square of the one-sided pull the biweight does not see, in units of the mean's variance sum(sigma_i^2) / N^2:
  on the bead-blasted wall's frontal views from 1.0 to 0.4 m (test_rendered_nees.cpp's 60, and 8 more sets of 60
  noise seeds) the offset's error was +0.66 of its standard deviation on average (+0.49 to +0.82 a set), its variance
  about that 1.01 of the model's: 0.66^2 = 0.44 of bias squared (0.68^2 = 0.46 on the test's own 60 views, where
  delta found none on 31).
*/
constexpr double kWallPullUnseen = 0.45;

} // namespace p2pvs
