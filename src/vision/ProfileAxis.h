// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "BoreAxis.h"
#include "RimCircle.h"
#include "RimExtraction.h"
#include "VisionTypes.h"

namespace p2pvs
{

/*!
  A drilled hole's surface of revolution of known size (docs/detector.md#the-axis-from-the-mouth): the radius at
  axial depth t below the mouth centre (t along the axis, into the part),
  \f[ r(t) = R + w\,(1 - t/h) \quad (t < h), \qquad r(t) = R \quad (t \ge h), \f]
  the bore of radius R under an entry chamfer w wide and h deep (the cone r + c - t of scripts/make_parts.py for
  w = h = c), and a plain cylinder of radius R when w = 0.
*/
struct BoreProfile {
  double radius = 0;        //!< R, the declared bore radius (m)
  double chamferWidth = 0;  //!< w, radial (m); 0: no chamfer
  double chamferDepth = 0;  //!< h, axial (m); used when chamferWidth > 0
  double at(double t) const //!< r(t) (m)
  {
    return chamferWidth > 0 && t < chamferDepth ? radius + chamferWidth * (1 - t / chamferDepth) : radius;
  }
  double slope(double t) const //!< r'(t)
  {
    return chamferWidth > 0 && t < chamferDepth ? -chamferWidth / chamferDepth : 0.0;
  }
};

//! What fitProfileAxis is given.
struct ProfileAxisInput {
  std::vector<Eigen::Vector3d> points; //!< camera frame (m): the mouth's rim and what is seen of the bore and chamfer
  std::vector<double> weights;         //!< one per point, 1 / sigma_i^2 (m^-2); empty: all 1
  BoreProfile profile;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(); //!< start: the mouth centre (on the axis, at t = 0)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  //!< start: the axis, into the part (unit)
  double trimSigmas = 3;     //!< at the end, points beyond this many of their sigma_i of residual are left out
  double trimStart = 4e-3;   //!< m: the residual limit at the first step, halved at each, down to trimSigmas sigma_i
  int iterations = 30;       //!< Levenberg-Marquardt steps at most
  double maxCondition = 1e4; //!< refused beyond this condition number of the scaled normal equations
  int minPoints = 12;        //!< refused below this many points kept
};

//! A known-profile axis fitted by fitProfileAxis.
struct ProfileAxisFit {
  Eigen::Vector3d centre; //!< the mouth centre: the axis's point at t = 0 (camera frame, m)
  Eigen::Vector3d axis;   //!< unit, into the part
  //! Covariance of (centre, axis) (6 x 6, camera frame): the centre's rank 3 with a chamfer (rank 2 without: its
  //! slide along the axis is then free and not counted), the axis's rank 2, from the residuals.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double rms = 0;       //!< weighted residual rms of the points kept (m)
  int kept = 0;         //!< points within the trimming
  double condition = 0; //!< of the scaled normal equations at the solution
  int iterations = 0;
};

/*!
  The axis (direction and a point) of a known profile fitted to points by Levenberg-Marquardt on the geometric
  residuals e_i = rho_i - r(t_i), rho_i the point's distance from the axis, with the radius fixed; points whose
  residual is beyond max(trimSigmas sigma_i, a limit halving from trimStart) are left out, again at each step. Empty,
  with why, when the points do not determine it (too few, a condition number beyond maxCondition: a known-radius
  cylinder crossing a plane nearly square to it) or it does not converge.
*/
std::optional<ProfileAxisFit> fitProfileAxis(const ProfileAxisInput &in, std::string &why);

//! fitProfileAxis's refusal on the detector's frames: the scaled normal equations' condition number beyond this.
constexpr double kMouthAxisMaxCondition = 1e4;
//! The fewest mouth points (rim edges and points inside) the detector's profile fit is run on.
constexpr int kMouthAxisMinPoints = 20;

/*!
  The bore's axis from its mouth (docs/detector.md#the-axis-from-the-mouth): the profile fitted to the mouth's lip
  where the wall occludes the bore (the rim edges of mouthRim, indices into rim, that are not measured bore points:
  each edge's ray at its wall pixel's depth) and to the points measured inside the mouth (labelled Opening, within
  reach of the rim circle: the chamfer and the bore's side; the bottom and the face beyond are trimmed), started from
  the prior's axis (priorAxis, camera frame, into the part) and the rim circle's centre. As a BoreAxis whose mouth
  is the fit's centre (with a chamfer; without, the axis's crossing of the wall plane) and whose covariances are the
  fit's. Empty, with why, where fitProfileAxis refuses.
*/
std::optional<BoreAxis> boreAxisFromMouth(const Cloud &cloud, const std::vector<PixelClass> &labels,
                                          const std::vector<RimPoint> &rim, const std::vector<int> &mouthRim,
                                          const CameraIntrinsics &K, const WallPlane &plane, const RimCircle &mouth,
                                          const Eigen::Vector3d &priorAxis, const BoreProfile &profile,
                                          const HoleDetectorParams &params, std::string &why);

} // namespace p2pvs
