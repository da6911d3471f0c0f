// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>

namespace p2pvs
{

/*!
  What the detector is told of one hole of the part before it looks: where the hole should be in the camera, how
  well that is known, and its diameter (docs/detector.md#the-right-hole).

  The prediction comes from the part's believed pose (a fixture is never exact) and the robot's believed camera
  pose. Its uncertainty has two parts: a hard bound (the fixture's tolerance: the true mouth lies within
  centreBound of the predicted one) and a Gaussian part (centreCovariance: the robot's and the camera calibration's
  errors). Either may be zero.
*/
struct HolePrior {
  //! The predicted pose of the hole in the camera: origin at the mouth's centre, z_h into the part (m).
  vpHomogeneousMatrix cMh;
  double diameter = 0;    //!< the declared diameter (m)
  double centreBound = 0; //!< m; the true mouth is within this distance of the predicted one
  //! 3x3 covariance of the predicted mouth centre in the camera frame (m^2), on top of centreBound; 0x0: none.
  vpMatrix centreCovariance;
  std::string name; //!< for messages ("bolt 3"); may be empty
  //! A blind bore's declared depth, from the mouth's centre to the bottom along z_h (m); 0: through, or not known.
  double depth = 0;
  double chamferWidth = 0; //!< the declared entry chamfer's radial width (m); 0: none
  double chamferDepth = 0; //!< and its depth along z_h (m)
  //! How far the predicted axis may be turned off the true one (rad): the fixture's rotation tolerance.
  double axisBound = 0;
};

/*!
  The part's holes as priors (HoleDetectorParams::priors): the detector looks for holes of the target's diameter
  and returns the target only when exactly one opening fits the target's gate and that opening fits no other
  declared hole's gate; two openings in the target's gate, or one that could as well be another declared hole, are
  HoleDetectionFailure::Ambiguous; no opening in it is HoleDetectionFailure::NotInGate. Another hole is never
  returned as the target.
*/
struct HolePriors {
  std::vector<HolePrior> holes; //!< every declared hole of the part, the target among them
  std::size_t target = 0;       //!< index of the hole wanted in holes
  //! Std of how well a declared diameter holds (m): a reamed bore is within a few hundredths of a millimetre.
  double diameterSigma = 0.05e-3;
  /*!
    The position gate: an opening fits a hole's gate when its distance from the predicted centre, less
    centreBound, is within this Mahalanobis distance squared of the prediction's and the detection's covariances
    added (3 degrees of freedom). 16.27 is the chi-square quantile at 0.999.
  */
  double positionGate = 16.27;
  //! The diameter gate, in standard deviations of the declared and measured diameters combined (3.29: 0.999).
  double diameterGateSigmas = 3.29;
};

} // namespace p2pvs
