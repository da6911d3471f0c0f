// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>

namespace p2pvs
{

//! How the hand-eye solution is checked.
struct HandEyeSettings {
  unsigned int bootstrap = 200; //!< bootstrap resamples of the poses for the uncertainty (0: none)
  unsigned int seed = 1;        //!< the bootstrap's seed
  /*!
    A pose is an outlier when its leave-one-out residual (rotation or translation) exceeds this many times the median
    of all poses' (`docs/calibration.md#warnings-and-errors`).
  */
  double outlierRatio = 5.0;
  /*!
    The robot's absolute accuracy as its user knows it (a datasheet, a laser-tracker check): the RMS over the
    workspace of the distance between the flange pose the controller reports and the true one (mm). 0 with
    robotAccuracyDeg 0: not given, the uncertainty is the bootstrap's alone.
  */
  double robotAccuracyMm = 0;
  double robotAccuracyDeg = 0; //!< the same for the flange's rotation angle (deg)
};

/*!
  A view's cMo noise as its corners explain it (ViewPose::translationSdMm, ViewPose::rotationSdDeg): the outlier rule
  judges a residual against it as well.
*/
struct PoseNoise {
  double translationMm = 0; //!< \f$ \sqrt{\mathrm{tr}\,\Sigma_{tt}} \f$ of cMo (mm)
  double rotationDeg = 0;   //!< \f$ \sqrt{\mathrm{tr}\,\Sigma_{\omega\omega}} \f$ of cMo (deg)
};

//! A named warning about the pose set (`docs/calibration.md#warnings-and-errors`).
struct CalibrationWarning {
  std::string name;    //!< "low_rotation_spread", "outlier_pose", "few_views", "target_not_found", ...
  std::string message; //!< the warning in words
  int index = -1;      //!< the view's dataset index, when it is about one view
};

/*!
  The consistency of one pose with the others, as ViSP prints it: the distance of the target's pose in the robot
  base, \f$ ^r\mathbf{M}_{o,i} = {}^r\mathbf{M}_{e,i}\; ^e\mathbf{M}_c\; ^c\mathbf{M}_{o,i} \f$, from their mean
  (vpRotationMatrix::mean, vpTranslationVector::mean).
*/
struct PoseResidual {
  int index = 0;                  //!< the view's dataset index
  double rotationDeg = 0;         //!< \f$ \|\theta u(\bar{R}^\top\, ^rR_{o,i})\| \f$ (deg)
  double translationMm = 0;       //!< \f$ \|^rt_{o,i} - \bar{t}\| \f$ (mm)
  double looRotationDeg = 0;      //!< the same, with eMc and the mean from the other poses only (deg; NaN: unsolvable)
  double looTranslationMm = 0;    //!< the same, with eMc and the mean from the other poses only (mm; NaN: unsolvable)
  double looRotationRatio = 0;    //!< looRotationDeg over the median of all poses' (NaN: unsolvable)
  double looTranslationRatio = 0; //!< looTranslationMm over the median of all poses'
  //! looRotationDeg / PoseNoise::rotationDeg over the median of the same for all poses (NaN: no noise given)
  double noiseRotationRatio = 0;
  //! looTranslationMm / PoseNoise::translationMm over the median of the same for all poses (NaN: no noise given)
  double noiseTranslationRatio = 0;
  bool outlier = false; //!< an outlier by the rule of `docs/calibration.md#warnings-and-errors`
};

/*!
  The uncertainty of eMc from a bootstrap over the poses. A deviation of another estimate \f$ ^e\hat{M}_c \f$ from
  eMc is the 6-vector \f[ \delta = \big(\hat{t} - t,\; \theta u(R^\top \hat{R})\big) \f] (m, rad; the rotation in
  the camera frame); `covariance` is the sample covariance of \f$\delta\f$ over the resamples.
*/
struct HandEyeUncertainty {
  unsigned int samples = 0; //!< resamples that could be solved
  vpMatrix covariance;      //!< 6x6 covariance of \f$\delta\f$ (m², m·rad, rad²); empty when samples < 7
  double translation95Mm =
      0; //!< largest semi-axis of the translation's 95% ellipsoid, \f$ \sqrt{7.815\,\lambda_{max}} \f$ (mm)
  double rotation95Deg = 0; //!< largest semi-axis of the rotation's 95% ellipsoid (deg)
  /*!
    With the robot's accuracy given (HandEyeSettings::robotAccuracyMm, robotAccuracyDeg): the systematic term
    \f$ \Sigma_{sys} = J\, \mathrm{diag}(\sigma_p^2 I_3, \sigma_\phi^2 I_3)\, J^\top \f$ of a flange error
    constant over the poses, \f$ \sigma_p = a_{mm}/\sqrt{3} \f$, \f$ \sigma_\phi = a_{deg}/\sqrt{3} \f$, with
    \f[ J = \begin{pmatrix} -I & [t]_\times \\ 0 & -R^\top \end{pmatrix} \f] (R, t of eMc); `covariance` is then
    the bootstrap's plus this. Empty when not given.
  */
  vpMatrix systematicCovariance;
  vpMatrix bootstrapCovariance;        //!< the bootstrap's covariance alone (empty when the accuracy is not given)
  double bootstrapTranslation95Mm = 0; //!< translation95Mm of the bootstrap's covariance alone (mm)
  double bootstrapRotation95Deg = 0;   //!< rotation95Deg of the bootstrap's covariance alone (deg)
  /*!
    \f$ \delta^\top \Sigma^{+} \delta \f$ of `other` against `eMc`; it is inside the 95% region below
    \f$ \chi^2_{6,0.95} = 12.59 \f$.
  */
  double mahalanobis2(const vpHomogeneousMatrix &eMc, const vpHomogeneousMatrix &other) const;
  //! True when `other` lies in the 6-D 95% region around eMc.
  bool contains(const vpHomogeneousMatrix &eMc, const vpHomogeneousMatrix &other) const;
};

//! How much the flange turned between the poses, the figure the rotation part of AX = XB needs.
struct RotationSpread {
  double maxRelativeAngleDeg = 0; //!< the largest rotation between two flange poses (deg)
  double maxAxisAngleDeg =
      0; //!< the largest angle between the axes of two such relative rotations of at least 2° (deg, 0..90)
};

//! The hand-eye calibration and its checks.
struct HandEyeResult {
  vpHomogeneousMatrix eMc;             //!< vpHandEyeCalibration::calibrate's solution: the camera in the flange frame
  int vispStatus = 0;                  //!< its return code: 0 ok, 1 its VVS did not converge
  vpHomogeneousMatrix eMcPark;         //!< cv::calibrateHandEye(CALIB_HAND_EYE_PARK) on the same poses
  double parkTranslationDiffMm = 0;    //!< \f$ \|t_{Park} - t\| \f$ (mm)
  double parkRotationDiffDeg = 0;      //!< \f$ \|\theta u(R^\top R_{Park})\| \f$ (deg)
  std::vector<PoseResidual> residuals; //!< one per pose, in input order
  double rmsRotationDeg = 0;           //!< RMS of the residuals' rotation (deg), ViSP's "mean residual"
  double rmsTranslationMm = 0;         //!< RMS of the residuals' translation (mm)
  HandEyeUncertainty uncertainty;      //!< bootstrap covariance and 95% region
  RotationSpread spread;               //!< the pose set's rotation spread
  std::vector<CalibrationWarning> warnings; //!< low_rotation_spread, outlier_pose, few_views, vvs_not_converged
};

//! Fewer views than this is an error ("too_few_views").
constexpr unsigned int kMinViews = 3;
//! Fewer views than this is a warning ("few_views"), ViSP's advice of 8 to 10.
constexpr unsigned int kFewViews = 8;
//! Below this largest relative rotation (deg), or axis angle, the pose set is rank-deficient (an error).
constexpr double kRankDeficientDeg = 2.0;
//! Below this largest relative rotation (deg) the set warns "low_rotation_spread".
constexpr double kLowRotationDeg = 20.0;
//! Below this largest angle between relative rotation axes (deg) the set warns "low_rotation_spread".
constexpr double kLowAxisAngleDeg = 30.0;

/*!
  Solves \f$ A_{ij} X = X B_{ij} \f$ for \f$ X = {}^e\mathbf{M}_c \f$, with
  \f$ A_{ij} = {}^r\mathbf{M}_{e,j}^{-1}\, ^r\mathbf{M}_{e,i} \f$ and
  \f$ B_{ij} = {}^c\mathbf{M}_{o,j}\, ^c\mathbf{M}_{o,i}^{-1} \f$, by vpHandEyeCalibration::calibrate (its printout
  silenced) and by OpenCV's Park method, then checks it: residuals per pose, leave-one-out residuals and outliers,
  a seeded bootstrap, the rotation spread and named warnings.

  \param cMo : the target in the camera frame, one per view.
  \param rMe : the flange in the robot base, one per view.
  \param indices : the views' dataset indices (for the residuals and the warnings).
  \param settings : bootstrap and outlier settings.
  \param noise : each view's cMo noise (PoseNoise), or empty: the outlier rule then uses the residuals alone.

  Throws CalibrationError: "too_few_views" (fewer than kMinViews), "rank_deficient" (the flange rotations are all
  about parallel axes, or none turns by kRankDeficientDeg, or ViSP returns -1).
*/
HandEyeResult solveHandEye(const std::vector<vpHomogeneousMatrix> &cMo, const std::vector<vpHomogeneousMatrix> &rMe,
                           const std::vector<int> &indices, const HandEyeSettings &settings = HandEyeSettings(),
                           const std::vector<PoseNoise> &noise = {});

/*!
  The covariance of eMc's deviation \f$\delta\f$ (HandEyeUncertainty) that a flange error constant over the poses
  causes, for a robot of the given accuracy (HandEyeUncertainty::systematicCovariance).
*/
vpMatrix systematicFlangeCovariance(const vpHomogeneousMatrix &eMc, double accuracyMm, double accuracyDeg);

//! The deviation \f$\delta\f$ of `other` from `eMc` (m, rad), as HandEyeUncertainty defines it.
vpColVector handEyeDeviation(const vpHomogeneousMatrix &eMc, const vpHomogeneousMatrix &other);

//! ViSP's residuals of a solution: the spread of \f$ ^r\mathbf{M}_{o,i} \f$ about its mean (in input order).
std::vector<PoseResidual> baseResiduals(const std::vector<vpHomogeneousMatrix> &cMo,
                                        const std::vector<vpHomogeneousMatrix> &rMe, const vpHomogeneousMatrix &eMc);

} // namespace p2pvs
