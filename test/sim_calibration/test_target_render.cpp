// SPDX-License-Identifier: GPL-2.0-or-later
// The calibration targets rendered in the D435's infrared image and found by the detectors the calibration uses:
// their corners must land where the simulator's truth projects them.
#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <p2pvs/calib/CalibrationTarget.h>
#include <p2pvs/calib/TargetDetection.h>
#include <p2pvs/sim/D435.h>
#include <p2pvs/sim/Infrared.h>
#include <p2pvs/sim/OsmesaRenderer.h>
#include <p2pvs/sim/PrintedBoard.h>

namespace p2pvs
{
namespace
{

//! A wall 1 m ahead of the world origin, facing it, with the target hung on it; no floor.
Scene sceneWith(const PrintedBoard &target, vpHomogeneousMatrix &wMo)
{
  Scene s;
  s.floor.enabled = false;
  s.wall.wMs = vpHomogeneousMatrix(0, 0, 1.0, 0, 0, 0);
  wMo = vpHomogeneousMatrix(0, 0, 1.0 - target.printed.thickness, 0, 0, 0);
  s.target = target.placed(wMo);
  return s;
}

//! A camera at distance d from the board centre, looking at it, tilted by `tilt` about an in-plane axis at azimuth
//! `azimuth`, rolled about its axis by `roll` (rad).
vpHomogeneousMatrix viewOf(double d, double tilt, double azimuth, double roll)
{
  vpRotationMatrix R(vpThetaUVector(tilt * std::cos(azimuth), tilt * std::sin(azimuth), 0));
  vpHomogeneousMatrix tiltM(vpTranslationVector(0, 0, 0), R);
  return tiltM * vpHomogeneousMatrix(0, 0, -d, 0, 0, 0) * vpHomogeneousMatrix(0, 0, 0, 0, 0, roll);
}

//! Pixel (u, v) of board point (x, y) seen from cMo, ViSP's convention (pixel centres at integers).
cv::Point2d project(const CameraModel &cam, const vpHomogeneousMatrix &cMo, double x, double y)
{
  const vpColVector p = cMo * vpColVector({x, y, 0.0, 1.0});
  const vpCameraParameters &k = cam.intrinsics;
  return {k.get_px() * p[0] / p[2] + k.get_u0(), k.get_py() * p[1] / p[2] + k.get_v0()};
}

struct Errors {
  double rms = 0, max = 0, meanU = 0, meanV = 0;
  size_t n = 0;
};

Errors compare(const std::vector<cv::Point2d> &found, const std::vector<cv::Point2d> &truth)
{
  Errors e;
  for (const cv::Point2d &f : found) {
    double best = 1e9;
    cv::Point2d d;
    for (const cv::Point2d &t : truth) {
      const double r = std::hypot(f.x - t.x, f.y - t.y);
      if (r < best) {
        best = r;
        d = f - t;
      }
    }
    e.rms += best * best;
    e.max = std::max(e.max, best);
    e.meanU += d.x;
    e.meanV += d.y;
    ++e.n;
  }
  e.rms = std::sqrt(e.rms / e.n);
  e.meanU /= e.n;
  e.meanV /= e.n;
  return e;
}

vpImage<unsigned char> toVisp(const cv::Mat &m)
{
  vpImage<unsigned char> I(static_cast<unsigned int>(m.rows), static_cast<unsigned int>(m.cols));
  for (int v = 0; v < m.rows; ++v)
    for (int u = 0; u < m.cols; ++u)
      I[v][u] = m.at<std::uint8_t>(v, u);
  return I;
}

// The views: head-on, and tilted and rolled as the planner's poses are.
const double kViews[][4] = {{0.55, 0.0, 0.0, 0.0}, {0.5, 30.0, 40.0, 20.0}, {0.62, 25.0, 200.0, -25.0}};

TEST(InfraredTarget, SupersampledCameraKeepsEachPixelsFootprint)
{
  const CameraModel c = d435Camera();
  const CameraModel f = InfraredCamera::supersampled(c, 4);
  // A point projecting to pixel centre (u, v) lands at the centre of the 4 x 4 fine pixels 4u ... 4u + 3.
  const double x = 0.1, y = -0.05, z = 0.7;
  const double u = c.intrinsics.get_px() * x / z + c.intrinsics.get_u0();
  const double uf = f.intrinsics.get_px() * x / z + f.intrinsics.get_u0();
  EXPECT_NEAR(uf, 4 * u + 1.5, 1e-9);
  const double v = c.intrinsics.get_py() * y / z + c.intrinsics.get_v0();
  const double vf = f.intrinsics.get_py() * y / z + f.intrinsics.get_v0();
  EXPECT_NEAR(vf, 4 * v + 1.5, 1e-9);
  EXPECT_EQ(f.width, 4 * c.width);
}

TEST(InfraredTarget, NoiseIsSeededAndOfTheStatedSize)
{
  vpHomogeneousMatrix wMo;
  const PrintedBoard target = makeChessboard({});
  const Scene scene = sceneWith(target, wMo);
  InfraredSettings s;
  s.seed = 7;
  InfraredCamera a(scene, d435Camera(), s), b(scene, d435Camera(), s);
  const vpHomogeneousMatrix wMc = wMo * viewOf(0.55, 0, 0, 0);
  const cv::Mat mean = a.captureMean(wMc), ia = a.capture(wMc), ib = b.capture(wMc);
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0.0) << "the same seed must give the same frame";
  EXPECT_GT(cv::norm(ia, a.capture(wMc), cv::NORM_INF), 0.0) << "the next frame must have new noise";
  // The noise's variance against the model's, over the flat wall and sky of the image's left column band.
  double sum = 0, expected = 0;
  int n = 0;
  for (int v = 0; v < mean.rows; ++v)
    for (int u = 0; u < 40; ++u) {
      const double m = mean.at<float>(v, u), d = ia.at<std::uint8_t>(v, u) - m;
      sum += d * d;
      expected += s.readNoise * s.readNoise + m / s.electronsPerDn + 1.0 / 12; // + the rounding's
      ++n;
    }
  EXPECT_NEAR(sum / expected, 1.0, 0.05);
}

TEST(InfraredTarget, ChessboardCornersWhereTheTruthProjectsThem)
{
  vpHomogeneousMatrix wMo;
  const PrintedBoard target = makeChessboard({});
  const Scene scene = sceneWith(target, wMo);
  const CameraModel cam = d435Camera();
  InfraredCamera ir(scene, cam);
  for (const auto &view : kViews) {
    const vpHomogeneousMatrix oMc = viewOf(view[0], vpMath::rad(view[1]), vpMath::rad(view[2]), vpMath::rad(view[3]));
    const cv::Mat image = ir.capture(wMo * oMc);
    std::vector<cv::Point2f> corners;
    ASSERT_TRUE(cv::findChessboardCornersSB(image, cv::Size(9, 6), corners, cv::CALIB_CB_ACCURACY))
        << "view tilted " << view[1] << " deg";
    std::vector<cv::Point2d> found(corners.begin(), corners.end()), truth;
    for (const auto &p : target.points)
      truth.push_back(project(cam, oMc.inverse(), p[0], p[1]));
    // OpenCV's classic detector refined by cornerSubPix: the rendering's own accuracy.
    std::vector<cv::Point2f> classic;
    ASSERT_TRUE(cv::findChessboardCorners(image, cv::Size(9, 6), classic));
    cv::cornerSubPix(image, classic, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 0.001));
    const Errors c = compare(std::vector<cv::Point2d>(classic.begin(), classic.end()), truth);
    std::cout << "chessboard, tilt " << view[1] << " deg, findChessboardCorners + cornerSubPix: rms " << c.rms
              << " px, max " << c.max << " px, mean (" << c.meanU << ", " << c.meanV << ") px\n";
    EXPECT_EQ(c.n, target.points.size());
    EXPECT_LT(c.rms, 0.08);
    EXPECT_LT(c.max, 0.2);
    EXPECT_LT(std::hypot(c.meanU, c.meanV), 0.03) << "a bias: the pixel-centre convention";
    const Errors e = compare(found, truth);
    std::cout << "chessboard, tilt " << view[1] << " deg, findChessboardCornersSB: " << e.n << " corners, rms " << e.rms
              << " px, max " << e.max << " px, mean (" << e.meanU << ", " << e.meanV << ") px\n";
    // The sector-based detector is less precise on tilted views (docs/calibration.md); found, and not far off.
    EXPECT_EQ(e.n, target.points.size());
    EXPECT_LT(e.rms, 0.25);
    EXPECT_LT(e.max, 0.6);
    // What `p2pvs calibrate` uses (detectTarget: SB's corners refined by cornerSubPix): the classic detector's
    // accuracy, SB's robustness.
    const TargetObservation obs = detectTarget(toVisp(image), chessboardTarget(9, 6, 0.03));
    ASSERT_TRUE(obs.found) << obs.reason;
    std::vector<cv::Point2d> used;
    for (const vpImagePoint &p : obs.pixels)
      used.emplace_back(p.get_u(), p.get_v());
    const Errors d = compare(used, truth);
    std::cout << "chessboard, tilt " << view[1] << " deg, detectTarget (SB + cornerSubPix): rms " << d.rms
              << " px, max " << d.max << " px, mean (" << d.meanU << ", " << d.meanV << ") px\n";
    EXPECT_EQ(d.n, target.points.size());
    EXPECT_LT(d.rms, 0.08);
    EXPECT_LT(d.max, 0.2);
    EXPECT_LT(std::hypot(d.meanU, d.meanV), 0.03);
  }
}

TEST(InfraredTarget, AprilTagCornersWhereTheTruthProjectsThem)
{
  vpHomogeneousMatrix wMo;
  const PrintedBoard target = makeAprilTagBoard({});
  const Scene scene = sceneWith(target, wMo);
  const CameraModel cam = d435Camera();
  InfraredCamera ir(scene, cam);
  vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11);
  detector.setAprilTagQuadDecimate(1.0);
  for (const auto &view : kViews) {
    const vpHomogeneousMatrix oMc = viewOf(view[0], vpMath::rad(view[1]), vpMath::rad(view[2]), vpMath::rad(view[3]));
    const vpHomogeneousMatrix cMo = oMc.inverse();
    vpImage<unsigned char> I = toVisp(ir.capture(wMo * oMc));
    ASSERT_TRUE(detector.detect(I));
    ASSERT_EQ(detector.getNbObjects(), target.tags.size()) << "view tilted " << view[1] << " deg";
    const std::vector<int> ids = detector.getTagsId();
    std::vector<cv::Point2d> found, truth;
    for (size_t i = 0; i < detector.getNbObjects(); ++i) {
      size_t t = 0;
      while (t < target.tags.size() && target.tags[t].id != ids[i])
        ++t;
      ASSERT_LT(t, target.tags.size()) << "tag " << ids[i] << " is not on the board";
      const std::vector<vpImagePoint> polygon = detector.getPolygon(i);
      ASSERT_EQ(polygon.size(), 4u);
      for (size_t k = 0; k < 4; ++k) {
        const auto &p = target.points[4 * t + k];
        truth.push_back(project(cam, cMo, p[0], p[1]));
        // The AprilTag library puts pixel centres at + 1/2 (docs/calibration.md): back to ViSP's convention.
        found.emplace_back(polygon[k].get_u() - 0.5, polygon[k].get_v() - 0.5);
        // The detector's corner k is the board's point 4 t + k.
        const cv::Point2d d = found.back() - truth.back();
        EXPECT_LT(std::hypot(d.x, d.y), 0.35) << "tag " << ids[i] << " corner " << k;
      }
    }
    const Errors e = compare(found, truth);
    std::cout << "apriltag board, tilt " << view[1] << " deg: " << e.n << " corners, rms " << e.rms << " px, max "
              << e.max << " px, mean (" << e.meanU << ", " << e.meanV << ") px\n";
    // The detector's own line fits are the larger part: a head-on view (edges along the pixel rows) is its worst.
    EXPECT_LT(e.rms, 0.2);
    EXPECT_LT(std::hypot(e.meanU, e.meanV), 0.03) << "a bias: the pixel-centre convention";
  }
}

TEST(InfraredTarget, NoTargetNoChange)
{
  // A scene without a target renders exactly as before the target existed: the same scene with one far behind the
  // camera (outside the view) gives the same pixels as the scene without.
  vpHomogeneousMatrix wMo;
  const PrintedBoard target = makeChessboard({});
  Scene with = sceneWith(target, wMo), without = with;
  without.target.reset();
  with.target->wMp = vpHomogeneousMatrix(0, 0, -5, 0, 0, 0);
  OsmesaRenderer a(with, d435Camera()), b(without, d435Camera());
  const vpHomogeneousMatrix wMc(0.05, 0.02, 0, 0.1, -0.05, 0.2);
  const IdealFrame fa = a.render(wMc), fb = b.render(wMc);
  EXPECT_EQ(fa.depth, fb.depth);
  EXPECT_EQ(fa.rgb, fb.rgb);
}

} // namespace
} // namespace p2pvs
