// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/calib/TargetDetection.h>

namespace p2pvs
{

/*!
  The smallest ratio of the planar ambiguity's second solution's reprojection RMS to the best one's for which a view
  is kept (`docs/calibration.md#the-planar-ambiguity`). A planar target seen nearly face-on, or small in the image, has
  two poses, mirrored about the line of sight, that both fit the corners; picking the wrong one is a
  degrees-large error in cMo. With n corners and a noise of \f$\sigma\f$ px the second solution is worse by
  \f$\Delta\chi^2 = n\,(r^2 - 1)\f$ with \f$ r = e_2 / e_1 \f$: at r = 1.5 that is 20 for the 16 corners of a
  4-tag board, a likelihood ratio below \f$e^{-10}\f$, and still \f$e^{-2.5}\f$ for the 4 corners of a single tag.
*/
constexpr double kAmbiguityRatio = 1.5;

//! The reprojection RMS (px) below which a fit counts as exact, so that the ratio does not divide by nothing.
constexpr double kReprojectionFloorPx = 0.02;

//! The target's pose in one view and how well it explains the image.
struct ViewPose {
  bool ok = false;           //!< a pose was estimated and it is not ambiguous
  std::string refusal;       //!< "ambiguous" or "pose_failed" when not ok
  std::string message;       //!< the reason in words
  vpHomogeneousMatrix cMo;   //!< the board in the camera frame
  double rmsPx = 0;          //!< reprojection RMS of cMo (px)
  double secondRmsPx = 0;    //!< reprojection RMS of the planar ambiguity's other solution (px; 0: none)
  double ambiguityRatio = 0; //!< \f$ e_2 / \max(e_1, 0.02) \f$; infinite when the target is not planar
  unsigned int points = 0;   //!< the number of corners used
  /*!
    The standard deviation of cMo that the corners' own noise explains: with
    \f$ \sigma = \max(e, 0.02) \sqrt{n / (2n - 6)} \f$ px per coordinate (the 2n coordinates' residuals less the pose's
    6) and J the Jacobian of the n corners' pixels with respect to \f$ (\delta t, \delta\omega) \f$ (cMo's translation
    and a rotation \f$ \exp(\delta\omega)\,R \f$ in the camera frame), \f$ \Sigma = \sigma^2 (J^\top J)^{-1} \f$; this
    is \f$ \sqrt{\mathrm{tr}\,\Sigma_{tt}} \f$ (mm; 0 when not computed).
  */
  double translationSdMm = 0;
  double rotationSdDeg = 0; //!< \f$ \sqrt{\mathrm{tr}\,\Sigma_{\omega\omega}} \f$ of the same (deg)
};

/*!
  Estimates cMo from one observation: vpPose by DEMENTHON and LAGRANGE, the one of lower residual refined by
  VIRTUAL_VS (as ViSP's tutorial-chessboard-pose does); the points are converted to normalised coordinates with the
  camera's model (vpPixelMeterConversion), distortion included. The reprojection error is
  \f[ e = \sqrt{\tfrac{1}{n}\sum_k \|\mathbf{u}_k - \pi(^c\mathbf{M}_o\, ^o\mathbf{P}_k)\|^2} \f] in pixels. The planar
  ambiguity's two solutions come from cv::solvePnPGeneric(SOLVEPNP_IPPE); the one farther from cMo is the second,
  and the view is refused when \f$ e_2 / \max(e_1, 0.02\,\mathrm{px}) < \f$ `ambiguityRatio`.
*/
ViewPose estimateViewPose(const TargetObservation &obs, const vpCameraParameters &cam,
                          double ambiguityRatio = kAmbiguityRatio);

//! Reprojection RMS (px) of the observation's points through cMo and the camera.
double reprojectionRms(const TargetObservation &obs, const vpCameraParameters &cam, const vpHomogeneousMatrix &cMo);

} // namespace p2pvs
