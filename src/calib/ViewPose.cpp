// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/calib/ViewPose.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpPoint.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/vision/vpPose.h>

namespace p2pvs
{

namespace
{

double rotationAngle(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  const vpThetaUVector tu(a.getRotationMatrix().t() * b.getRotationMatrix());
  return std::sqrt(tu.sumSquare());
}

vpHomogeneousMatrix fromCv(const cv::Mat &rvec, const cv::Mat &tvec)
{
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  vpHomogeneousMatrix M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      M[r][c] = R.at<double>(r, c);
    M[r][3] = tvec.at<double>(r);
  }
  return M;
}

//! The corners' noise propagated to cMo (ViewPose::translationSdMm, rotationSdDeg).
void poseNoise(const TargetObservation &obs, const vpCameraParameters &cam, ViewPose &out)
{
  const size_t n = obs.pixels.size();
  if (n < 4)
    return;
  // The floor keeps an exact (synthetic) fit from claiming no noise at all.
  const double sigma = std::max(out.rmsPx, kReprojectionFloorPx) * std::sqrt(static_cast<double>(n) / (2.0 * n - 6.0));
  const vpRotationMatrix R = out.cMo.getRotationMatrix();
  const vpTranslationVector t = out.cMo.getTranslationVector();
  vpMatrix JtJ(6, 6, 0.0);
  for (size_t k = 0; k < n; ++k) {
    const vpColVector X({obs.boardPoints[k][0], obs.boardPoints[k][1], obs.boardPoints[k][2]});
    const vpColVector RX = R * X;
    const vpColVector p = RX + vpColVector(t);
    if (p[2] <= 0)
      return;
    // d(pixel)/d(p), then d(p)/d(dt, dw) = [I, -[RX]x].
    vpMatrix Jp(2, 3, 0.0);
    Jp[0][0] = cam.get_px() / p[2];
    Jp[0][2] = -cam.get_px() * p[0] / (p[2] * p[2]);
    Jp[1][1] = cam.get_py() / p[2];
    Jp[1][2] = -cam.get_py() * p[1] / (p[2] * p[2]);
    vpMatrix D(3, 6, 0.0);
    for (unsigned i = 0; i < 3; ++i)
      D[i][i] = 1;
    D[0][4] = RX[2], D[0][5] = -RX[1];
    D[1][3] = -RX[2], D[1][5] = RX[0];
    D[2][3] = RX[1], D[2][4] = -RX[0];
    const vpMatrix J = Jp * D;
    JtJ += J.t() * J;
  }
  const vpMatrix S = JtJ.pseudoInverse(1e-15) * (sigma * sigma);
  out.translationSdMm = 1000 * std::sqrt(std::max(0.0, S[0][0] + S[1][1] + S[2][2]));
  out.rotationSdDeg = vpMath::deg(std::sqrt(std::max(0.0, S[3][3] + S[4][4] + S[5][5])));
}

} // namespace

double reprojectionRms(const TargetObservation &obs, const vpCameraParameters &cam, const vpHomogeneousMatrix &cMo)
{
  double sum = 0;
  for (size_t k = 0; k < obs.pixels.size(); ++k) {
    vpPoint P(obs.boardPoints[k][0], obs.boardPoints[k][1], obs.boardPoints[k][2]);
    P.project(cMo);
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(cam, P.get_x(), P.get_y(), u, v);
    const double du = u - obs.pixels[k].get_u(), dv = v - obs.pixels[k].get_v();
    sum += du * du + dv * dv;
  }
  return obs.pixels.empty() ? 0 : std::sqrt(sum / static_cast<double>(obs.pixels.size()));
}

ViewPose estimateViewPose(const TargetObservation &obs, const vpCameraParameters &cam, double ambiguityRatio)
{
  ViewPose out;
  out.points = static_cast<unsigned int>(obs.pixels.size());
  if (obs.pixels.size() < 4) {
    out.refusal = "pose_failed";
    out.message = "fewer than 4 target points";
    return out;
  }
  vpPose pose;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> normalised;
  for (size_t k = 0; k < obs.pixels.size(); ++k) {
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(cam, obs.pixels[k].get_u(), obs.pixels[k].get_v(), x, y);
    vpPoint P(obs.boardPoints[k][0], obs.boardPoints[k][1], obs.boardPoints[k][2]);
    P.set_x(x);
    P.set_y(y);
    pose.addPoint(P);
    object.emplace_back(obs.boardPoints[k][0], obs.boardPoints[k][1], obs.boardPoints[k][2]);
    normalised.emplace_back(x, y);
  }
  vpHomogeneousMatrix best;
  double bestResidual = std::numeric_limits<double>::infinity();
  for (vpPose::vpPoseMethodType m : {vpPose::DEMENTHON, vpPose::LAGRANGE}) {
    try {
      vpHomogeneousMatrix M;
      if (pose.computePose(m, M)) {
        const double r = pose.computeResidual(M);
        if (std::isfinite(r) && r < bestResidual) {
          bestResidual = r;
          best = M;
        }
      }
    } catch (const vpException &) {
    }
  }
  if (!std::isfinite(bestResidual)) {
    out.refusal = "pose_failed";
    out.message = "vpPose found no pose (DEMENTHON and LAGRANGE failed)";
    return out;
  }
  try {
    pose.computePose(vpPose::VIRTUAL_VS, best);
  } catch (const vpException &e) {
    out.refusal = "pose_failed";
    out.message = std::string("vpPose VIRTUAL_VS failed: ") + e.getStringMessage();
    return out;
  }
  out.cMo = best;
  out.rmsPx = reprojectionRms(obs, cam, best);
  out.ambiguityRatio = std::numeric_limits<double>::infinity();
  try {
    std::vector<cv::Mat> rvecs, tvecs;
    const int n = cv::solvePnPGeneric(object, normalised, cv::Mat::eye(3, 3, CV_64F), cv::Mat(), rvecs, tvecs, false,
                                      cv::SOLVEPNP_IPPE);
    double farthest = -1;
    for (int s = 0; s < n; ++s) {
      const vpHomogeneousMatrix M = fromCv(rvecs[s], tvecs[s]);
      const double d = rotationAngle(M, best);
      if (d > farthest) {
        farthest = d;
        out.secondRmsPx = reprojectionRms(obs, cam, M);
      }
    }
    if (n >= 2)
      out.ambiguityRatio = out.secondRmsPx / std::max(out.rmsPx, kReprojectionFloorPx);
  } catch (const cv::Exception &) {
    // IPPE needs coplanar points; a non-planar target has no such ambiguity.
  }
  if (out.ambiguityRatio < ambiguityRatio) {
    out.refusal = "ambiguous";
    out.message = "the planar ambiguity's second pose fits nearly as well (reprojection " +
                  std::to_string(out.secondRmsPx) + " px against " + std::to_string(out.rmsPx) + " px, ratio " +
                  std::to_string(out.ambiguityRatio) + " < " + std::to_string(ambiguityRatio) + ")";
    return out;
  }
  poseNoise(obs, cam, out);
  out.ok = true;
  return out;
}

} // namespace p2pvs
