// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/calib/HandEye.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <random>
#include <set>

#include <opencv2/calib3d.hpp>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>
#include <visp3/vision/vpHandEyeCalibration.h>

#include <p2pvs/calib/CalibrationError.h>

#include "QuietStdout.h"

namespace p2pvs
{

namespace
{

constexpr double kChi2_3_95 = 7.8147; // chi-square quantiles at 0.95, 3 and 6 degrees of freedom
constexpr double kChi2_6_95 = 12.5916;

int vispSolve(const std::vector<vpHomogeneousMatrix> &cMo, const std::vector<vpHomogeneousMatrix> &rMe,
              vpHomogeneousMatrix &eMc)
{
  QuietStdout quiet;
  try {
    return vpHandEyeCalibration::calibrate(cMo, rMe, eMc);
  } catch (const vpException &) {
    return -1;
  }
}

double angleDeg(const vpRotationMatrix &R)
{
  const vpThetaUVector tu(R);
  return vpMath::deg(std::sqrt(tu.sumSquare()));
}

vpHomogeneousMatrix parkSolve(const std::vector<vpHomogeneousMatrix> &cMo, const std::vector<vpHomogeneousMatrix> &rMe)
{
  std::vector<cv::Mat> Rg, tg, Rt, tt;
  auto split = [](const vpHomogeneousMatrix &M, std::vector<cv::Mat> &R, std::vector<cv::Mat> &t) {
    cv::Mat r(3, 3, CV_64F), v(3, 1, CV_64F);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        r.at<double>(i, j) = M[i][j];
      v.at<double>(i) = M[i][3];
    }
    R.push_back(r);
    t.push_back(v);
  };
  for (size_t i = 0; i < cMo.size(); ++i) {
    split(rMe[i], Rg, tg); // OpenCV's gripper2base is ViSP's rMe
    split(cMo[i], Rt, tt); // target2cam is cMo
  }
  cv::Mat R, t;
  cv::calibrateHandEye(Rg, tg, Rt, tt, R, t, cv::CALIB_HAND_EYE_PARK);
  vpHomogeneousMatrix M;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      M[i][j] = R.at<double>(i, j);
    M[i][3] = t.at<double>(i);
  }
  return M;
}

RotationSpread rotationSpread(const std::vector<vpHomogeneousMatrix> &rMe)
{
  RotationSpread s;
  std::vector<vpColVector> axes;
  for (size_t i = 0; i < rMe.size(); ++i)
    for (size_t j = i + 1; j < rMe.size(); ++j) {
      const vpThetaUVector tu(rMe[j].getRotationMatrix().t() * rMe[i].getRotationMatrix());
      const double theta = std::sqrt(tu.sumSquare());
      s.maxRelativeAngleDeg = std::max(s.maxRelativeAngleDeg, vpMath::deg(theta));
      if (vpMath::deg(theta) >= kRankDeficientDeg) {
        vpColVector u(3);
        for (unsigned k = 0; k < 3; ++k)
          u[k] = tu[k] / theta;
        // The axis in the base frame, so that the motions of different pairs compare.
        axes.push_back(vpColVector(rMe[j].getRotationMatrix() * u));
      }
    }
  for (size_t a = 0; a < axes.size(); ++a)
    for (size_t b = a + 1; b < axes.size(); ++b) {
      const double c = std::min(1.0, std::fabs(vpColVector::dotProd(axes[a], axes[b])));
      s.maxAxisAngleDeg = std::max(s.maxAxisAngleDeg, vpMath::deg(std::acos(c)));
    }
  return s;
}

double median(std::vector<double> v)
{
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

//! Indices whose value exceeds `ratio` times the median (and a floor, so that noise-free data flags nothing).
std::vector<size_t> outliers(const std::vector<double> &v, double ratio, double floor)
{
  const double m = median(v);
  std::vector<size_t> out;
  for (size_t i = 0; i < v.size(); ++i)
    if (std::isfinite(v[i]) && v[i] > ratio * m && v[i] > floor)
      out.push_back(i);
  return out;
}

//! sqrt(chi2(3, 0.95) lambda_max) of the 3x3 block of S at (off, off).
double largestSemiAxis(const vpMatrix &S6, unsigned off)
{
  vpMatrix S(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      S[i][j] = 0.5 * (S6[off + i][off + j] + S6[off + j][off + i]);
  const vpColVector ev = S.eigenValues();
  double m = 0;
  for (unsigned i = 0; i < ev.size(); ++i)
    m = std::max(m, ev[i]);
  return std::sqrt(kChi2_3_95 * m);
}

HandEyeUncertainty bootstrap(const std::vector<vpHomogeneousMatrix> &cMo, const std::vector<vpHomogeneousMatrix> &rMe,
                             const vpHomogeneousMatrix &eMc, const HandEyeSettings &settings)
{
  HandEyeUncertainty u;
  const size_t n = cMo.size();
  std::mt19937 rng(settings.seed);
  std::uniform_int_distribution<size_t> pick(0, n - 1);
  std::vector<vpColVector> deltas;
  for (unsigned b = 0; b < settings.bootstrap; ++b) {
    std::vector<vpHomogeneousMatrix> c, r;
    std::set<size_t> distinct;
    for (size_t k = 0; k < n; ++k) {
      const size_t i = pick(rng);
      distinct.insert(i);
      c.push_back(cMo[i]);
      r.push_back(rMe[i]);
    }
    if (distinct.size() < kMinViews || rotationSpread(r).maxAxisAngleDeg < kRankDeficientDeg)
      continue;
    vpHomogeneousMatrix X;
    if (vispSolve(c, r, X) < 0)
      continue;
    deltas.push_back(handEyeDeviation(eMc, X));
  }
  u.samples = static_cast<unsigned>(deltas.size());
  if (deltas.size() < 7)
    return u;
  vpColVector mean(6, 0.0);
  for (const vpColVector &d : deltas)
    mean += d;
  mean /= static_cast<double>(deltas.size());
  u.covariance.resize(6, 6, true);
  for (const vpColVector &d : deltas) {
    const vpColVector e = d - mean;
    for (unsigned i = 0; i < 6; ++i)
      for (unsigned j = 0; j < 6; ++j)
        u.covariance[i][j] += e[i] * e[j];
  }
  u.covariance /= static_cast<double>(deltas.size() - 1);
  u.translation95Mm = 1000 * largestSemiAxis(u.covariance, 0);
  u.rotation95Deg = vpMath::deg(largestSemiAxis(u.covariance, 3));
  return u;
}

//! Adds the robot's stated accuracy to the bootstrap's uncertainty as a systematic flange error.
void addRobotAccuracy(HandEyeUncertainty &u, const vpHomogeneousMatrix &eMc, const HandEyeSettings &settings)
{
  u.systematicCovariance = systematicFlangeCovariance(eMc, settings.robotAccuracyMm, settings.robotAccuracyDeg);
  u.bootstrapCovariance = u.covariance;
  u.bootstrapTranslation95Mm = u.translation95Mm;
  u.bootstrapRotation95Deg = u.rotation95Deg;
  u.covariance =
      u.bootstrapCovariance.getRows() == 6 ? u.bootstrapCovariance + u.systematicCovariance : u.systematicCovariance;
  u.translation95Mm = 1000 * largestSemiAxis(u.covariance, 0);
  u.rotation95Deg = vpMath::deg(largestSemiAxis(u.covariance, 3));
}

} // namespace

vpMatrix systematicFlangeCovariance(const vpHomogeneousMatrix &eMc, double accuracyMm, double accuracyDeg)
{
  // A flange error D = (R_D = exp(phi), p) constant over the poses: the reported poses are rMe D, and
  // rMe D X' cMo = rMo holds with X' = D^-1 eMc: t' = t - p + [t]x phi, R^T R' = exp(-R^T phi).
  const vpRotationMatrix R = eMc.getRotationMatrix();
  const vpTranslationVector t = eMc.getTranslationVector();
  vpMatrix J(6, 6, 0.0);
  for (unsigned i = 0; i < 3; ++i) {
    J[i][i] = -1;
    for (unsigned j = 0; j < 3; ++j)
      J[3 + i][3 + j] = -R[j][i];
  }
  J[0][4] = -t[2], J[0][5] = t[1];
  J[1][3] = t[2], J[1][5] = -t[0];
  J[2][3] = -t[1], J[2][4] = t[0];
  // The stated figure is the RMS length of a 3-vector: per axis, isotropic, its variance is a^2 / 3.
  const double sp = 1e-3 * accuracyMm / std::sqrt(3.0), sr = vpMath::rad(accuracyDeg) / std::sqrt(3.0);
  vpMatrix F(6, 6, 0.0);
  for (unsigned i = 0; i < 3; ++i) {
    F[i][i] = sp * sp;
    F[3 + i][3 + i] = sr * sr;
  }
  return J * F * J.t();
}

vpColVector handEyeDeviation(const vpHomogeneousMatrix &eMc, const vpHomogeneousMatrix &other)
{
  vpColVector d(6);
  const vpTranslationVector dt = other.getTranslationVector() - eMc.getTranslationVector();
  const vpThetaUVector tu(eMc.getRotationMatrix().t() * other.getRotationMatrix());
  for (unsigned i = 0; i < 3; ++i) {
    d[i] = dt[i];
    d[3 + i] = tu[i];
  }
  return d;
}

double HandEyeUncertainty::mahalanobis2(const vpHomogeneousMatrix &eMc, const vpHomogeneousMatrix &other) const
{
  if (covariance.getRows() != 6)
    return std::numeric_limits<double>::infinity();
  const vpColVector d = handEyeDeviation(eMc, other);
  const vpMatrix P = covariance.pseudoInverse(1e-12);
  return vpColVector::dotProd(d, P * d);
}

bool HandEyeUncertainty::contains(const vpHomogeneousMatrix &eMc, const vpHomogeneousMatrix &other) const
{
  return mahalanobis2(eMc, other) < kChi2_6_95;
}

std::vector<PoseResidual> baseResiduals(const std::vector<vpHomogeneousMatrix> &cMo,
                                        const std::vector<vpHomogeneousMatrix> &rMe, const vpHomogeneousMatrix &eMc)
{
  std::vector<vpRotationMatrix> R;
  std::vector<vpTranslationVector> t;
  for (size_t i = 0; i < cMo.size(); ++i) {
    const vpHomogeneousMatrix rMo = rMe[i] * eMc * cMo[i];
    R.push_back(rMo.getRotationMatrix());
    t.push_back(rMo.getTranslationVector());
  }
  const vpRotationMatrix Rm = vpRotationMatrix::mean(R);
  const vpTranslationVector tm = vpTranslationVector::mean(t);
  std::vector<PoseResidual> out(cMo.size());
  for (size_t i = 0; i < cMo.size(); ++i) {
    out[i].rotationDeg = angleDeg(Rm.t() * R[i]);
    out[i].translationMm = 1000 * (t[i] - tm).frobeniusNorm();
  }
  return out;
}

HandEyeResult solveHandEye(const std::vector<vpHomogeneousMatrix> &cMo, const std::vector<vpHomogeneousMatrix> &rMe,
                           const std::vector<int> &indices, const HandEyeSettings &settings,
                           const std::vector<PoseNoise> &noise)
{
  const size_t n = cMo.size();
  if (n != rMe.size() || n != indices.size() || (!noise.empty() && noise.size() != n))
    throw std::invalid_argument("solveHandEye: cMo, rMe and indices differ in size");
  if (n < kMinViews)
    throw CalibrationError("too_few_views", "only " + std::to_string(n) +
                                                " usable view(s); the hand-eye calibration "
                                                "needs at least " +
                                                std::to_string(kMinViews) + " (ViSP advises 8 to 10)");
  HandEyeResult res;
  res.spread = rotationSpread(rMe);
  if (res.spread.maxRelativeAngleDeg < kRankDeficientDeg || res.spread.maxAxisAngleDeg < kRankDeficientDeg)
    throw CalibrationError("rank_deficient",
                           "the flange rotations are all about parallel axes (largest rotation between two poses " +
                               std::to_string(res.spread.maxRelativeAngleDeg) + "°, largest angle between their axes " +
                               std::to_string(res.spread.maxAxisAngleDeg) +
                               "°): AX = XB has no unique solution; turn the flange about at least two different axes");
  res.vispStatus = vispSolve(cMo, rMe, res.eMc);
  if (res.vispStatus < 0)
    throw CalibrationError("rank_deficient", "vpHandEyeCalibration::calibrate found the system rank-deficient (return "
                                             "-1): the flange rotations do not span enough axes");
  if (res.vispStatus == 1)
    res.warnings.push_back({"vvs_not_converged", "vpHandEyeCalibration's VVS refinement did not converge (return 1)"});
  res.eMcPark = parkSolve(cMo, rMe);
  res.parkTranslationDiffMm =
      1000 * (res.eMcPark.getTranslationVector() - res.eMc.getTranslationVector()).frobeniusNorm();
  res.parkRotationDiffDeg = angleDeg(res.eMc.getRotationMatrix().t() * res.eMcPark.getRotationMatrix());

  res.residuals = baseResiduals(cMo, rMe, res.eMc);
  double sr = 0, st = 0;
  for (size_t i = 0; i < n; ++i) {
    res.residuals[i].index = indices[i];
    sr += res.residuals[i].rotationDeg * res.residuals[i].rotationDeg;
    st += res.residuals[i].translationMm * res.residuals[i].translationMm;
  }
  res.rmsRotationDeg = std::sqrt(sr / n);
  res.rmsTranslationMm = std::sqrt(st / n);

  // Leave-one-out: a bad pose pulls eMc and the mean towards itself; judged by the others alone it stands out.
  std::vector<double> looR(n, std::numeric_limits<double>::quiet_NaN()), looT = looR;
  if (n >= kMinViews + 2)
    for (size_t i = 0; i < n; ++i) {
      std::vector<vpHomogeneousMatrix> c, r;
      for (size_t j = 0; j < n; ++j)
        if (j != i) {
          c.push_back(cMo[j]);
          r.push_back(rMe[j]);
        }
      vpHomogeneousMatrix X;
      if (rotationSpread(r).maxAxisAngleDeg < kRankDeficientDeg || vispSolve(c, r, X) < 0)
        continue;
      std::vector<vpRotationMatrix> R;
      std::vector<vpTranslationVector> t;
      for (size_t k = 0; k < c.size(); ++k) {
        const vpHomogeneousMatrix rMo = r[k] * X * c[k];
        R.push_back(rMo.getRotationMatrix());
        t.push_back(rMo.getTranslationVector());
      }
      const vpHomogeneousMatrix rMo = rMe[i] * X * cMo[i];
      looR[i] = angleDeg(vpRotationMatrix::mean(R).t() * rMo.getRotationMatrix());
      looT[i] = 1000 * (rMo.getTranslationVector() - vpTranslationVector::mean(t)).frobeniusNorm();
    }
  // Residuals against what each view's own corner noise explains: a far, tilted or blurred view has a larger
  // residual without being wrong, and is judged by that too (docs/calibration.md#warnings-and-errors).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> zR(n, nan), zT(n, nan);
  if (!noise.empty())
    for (size_t i = 0; i < n; ++i) {
      if (noise[i].rotationDeg > 0)
        zR[i] = looR[i] / noise[i].rotationDeg;
      if (noise[i].translationMm > 0)
        zT[i] = looT[i] / noise[i].translationMm;
    }
  const double mR = median(looR), mT = median(looT), mzR = median(zR), mzT = median(zT);
  for (size_t i = 0; i < n; ++i) {
    PoseResidual &p = res.residuals[i];
    p.looRotationDeg = looR[i];
    p.looTranslationMm = looT[i];
    p.looRotationRatio = looR[i] / mR;
    p.looTranslationRatio = looT[i] / mT;
    p.noiseRotationRatio = zR[i] / mzR;
    p.noiseTranslationRatio = zT[i] / mzT;
  }
  std::set<size_t> flagged;
  auto judge = [&](const std::vector<double> &loo, const std::vector<double> &z, double floor) {
    // Without a view's noise (none given, or not usable) its residual alone decides.
    const bool withNoise = std::isfinite(median(z));
    const std::vector<size_t> byNoise = outliers(z, settings.outlierRatio, 0.0);
    for (size_t i : outliers(loo, settings.outlierRatio, floor))
      if (!withNoise || !std::isfinite(z[i]) || std::find(byNoise.begin(), byNoise.end(), i) != byNoise.end())
        flagged.insert(i);
  };
  judge(looR, zR, 1e-4);
  judge(looT, zT, 1e-3);
  for (size_t i : flagged) {
    res.residuals[i].outlier = true;
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "view %d: its target pose in the base is %.3f° and %.3f mm off the other views' (leave-one-out; "
                  "median %.3f° and %.3f mm): check that the robot had settled and the pose file is this view's",
                  indices[i], looR[i], looT[i], median(looR), median(looT));
    res.warnings.push_back({"outlier_pose", msg, indices[i]});
  }

  if (res.spread.maxRelativeAngleDeg < kLowRotationDeg || res.spread.maxAxisAngleDeg < kLowAxisAngleDeg) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "largest rotation between two poses %.1f° (want >= %.0f°), largest angle between rotation axes %.1f° "
                  "(want >= %.0f°): tilt the flange more, about several axes",
                  res.spread.maxRelativeAngleDeg, kLowRotationDeg, res.spread.maxAxisAngleDeg, kLowAxisAngleDeg);
    res.warnings.push_back({"low_rotation_spread", msg});
  }
  if (n < kFewViews)
    res.warnings.push_back({"few_views", std::to_string(n) + " usable views; ViSP advises 8 to 10 or more"});

  if (settings.bootstrap > 0)
    res.uncertainty = bootstrap(cMo, rMe, res.eMc, settings);
  if (settings.robotAccuracyMm > 0 || settings.robotAccuracyDeg > 0)
    addRobotAccuracy(res.uncertainty, res.eMc, settings);
  return res;
}

} // namespace p2pvs
