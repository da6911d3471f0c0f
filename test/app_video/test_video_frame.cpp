// SPDX-License-Identifier: GPL-2.0-or-later
// The video's pieces without encoding: the overlay lands where vpFeaturePointToPlane::overlay says, the robot's
// primitives sit on its link frames, the outside view holds what it must.
#include <gtest/gtest.h>

#include <cmath>

#include <p2pvs/sim/KinematicRobot.h>
#include <p2pvs/sim/Kr120Robot.h>

#include <p2pvs/config/Kr120Config.h>
#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/RunSpec.h>
#include <p2pvs/loop/ServoLoop.h>
#include <p2pvs/sim/DepthIo.h>

#include "video/DepthPanel.h"
#include "video/FrameComposer.h"
#include "video/HoleOverlay.h"
#include "video/OutsideView.h"
#include "video/RobotDrawing.h"
#include "video/VideoRecorder.h"

using namespace p2pvs;

namespace
{

cv::Vec3b pixel(const cv::Mat &m, const cv::Point2d &p)
{
  return m.at<cv::Vec3b>(cvRound(p.y), cvRound(p.x));
}

bool is(const cv::Vec3b &px, const cv::Scalar &c)
{
  return px[0] == c[0] && px[1] == c[1] && px[2] == c[2];
}

CycleRecord recordAt(const RunSpec &c, const vpHomogeneousMatrix &cMhMeasured, bool detected)
{
  CycleRecord r;
  r.t = 1.0;
  r.servoActive = true;
  r.detected = detected;
  r.cMhTrue = c.initialCMh;
  r.cMhMeasured = cMhMeasured;
  r.e = vpColVector(5, 0.01);
  r.eTrue = vpColVector(5, 0.01);
  r.toolTwist = vpColVector(6, 0.0);
  r.measuredTwist = vpColVector(6, 0.0);
  return r;
}

struct Composed {
  cv::Mat frame;
  VideoLayout layout;
  vpFeaturePointToPlane::Overlay overlay;
  double scale;
  CameraModel panelCamera;
};

Composed composeOne(const RunSpec &c, const CycleRecord &r, const DepthImage *depth = nullptr,
                    const CameraModel *depthCamera = nullptr, const HoleDetection *detection = nullptr,
                    const HolePriors *priors = nullptr)
{
  const Rig rig = makeRig(c);
  const Scene scene = videoScene(c, rig);
  const CameraModel cam = depthCamera ? *depthCamera : d435Camera();
  FrameComposer composer({640, 360}, c, scene, vpHomogeneousMatrix(0, 0, -3, 0, 0, 0), cam, "test");
  VideoFrameInput in;
  in.record = &r;
  in.robot = robotPrimitives(rig, c.cMt);
  in.wMc = c.wMh * r.cMhTrue.inverse();
  in.depth = depth;
  in.depthCamera = depthCamera;
  in.detection = detection;
  in.priors = priors;
  const cv::Mat frame = composer.compose(in).clone();
  return {frame, composer.layout(), composer.lastOverlay(), composer.lastOverlayScale(), composer.panelCamera()};
}

//! A D435 frame that reads `mm` millimetres at every pixel.
DepthImage uniformDepth(const CameraModel &cam, std::uint16_t mm)
{
  DepthImage depth;
  depth.width = cam.width;
  depth.height = cam.height;
  depth.mm.assign(size_t(cam.width) * cam.height, mm);
  return depth;
}

} // namespace

TEST(VideoFrame, TheOverlayIsDrawnWhereTheFeatureSays)
{
  const RunSpec c = loadRunSpecFile("config/paper_experiment.yaml");
  // A measurement well off the goal, so the measured and the desired axes are apart in the image.
  const vpHomogeneousMatrix measured(0.2, -0.05, 0.7, 0, 0, 0);
  const CycleRecord r = recordAt(c, measured, true);
  const Composed out = composeOne(c, r);
  ASSERT_EQ(out.frame.size(), cv::Size(640, 360));

  // The feature's own overlay, computed here from the same poses and the panel's camera.
  vpFeaturePointToPlane f;
  f.setAxisLength(c.axisLength);
  f.buildFrom(measured, c.desiredCMh);
  const vpFeaturePointToPlane::Overlay o = f.overlay(out.panelCamera.intrinsics);
  ASSERT_EQ(o.points.size(), 2u);
  ASSERT_EQ(o.desiredAxis.size(), 1u);
  EXPECT_DOUBLE_EQ(out.scale, 1.0);
  ASSERT_EQ(out.overlay.points.size(), 2u);
  const cv::Point2d origin = out.layout.camera.tl();
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(out.overlay.points[i].get_u(), o.points[i].get_u(), 1e-9);
    const cv::Point2d p = origin + overlayPixel(o.points[i], 1.0);
    ASSERT_TRUE(out.layout.camera.contains(cv::Point(cvRound(p.x), cvRound(p.y)))) << "point " << i;
    // The ring around the point: its pixels at the ring's radius are the overlay colour, in every direction.
    for (const cv::Point2d dir : {cv::Point2d(1, 0), cv::Point2d(-1, 0), cv::Point2d(0, 1), cv::Point2d(0, -1)}) {
      const cv::Point2d q = p + pointRing(out.layout.camera.width) * dir;
      EXPECT_TRUE(is(pixel(out.frame, q), kMeasuredOverlay))
          << "point " << i << " ring at " << q << ": " << pixel(out.frame, q);
    }
  }
  // The desired axis: the ring at its end next to p1, on the side away from the measured points, is magenta.
  const cv::Point2d foot = origin + overlayPixel(o.desiredAxis.front().first, 1.0);
  const cv::Point2d p1 = origin + overlayPixel(o.points[0], 1.0);
  ASSERT_GT(cv::norm(foot - p1), 2.0 * (pointRing(out.layout.camera.width) + desiredRing(out.layout.camera.width)))
      << "the test needs the axes apart";
  const cv::Point2d away = foot + desiredRing(out.layout.camera.width) * (foot - p1) / cv::norm(foot - p1);
  EXPECT_TRUE(is(pixel(out.frame, away), kDesiredOverlay)) << away << ": " << pixel(out.frame, away);
}

TEST(VideoFrame, TheOverlayIsScaledFromTheLoopsOwnD435Frame)
{
  const RunSpec c = loadRunSpecFile("config/paper_experiment.yaml");
  const CameraModel cam = d435Camera();
  const DepthImage depth = uniformDepth(cam, 700);
  const Composed out = composeOne(c, recordAt(c, c.initialCMh, true), &depth, &cam);
  vpFeaturePointToPlane f;
  f.setAxisLength(c.axisLength);
  f.buildFrom(c.initialCMh, c.desiredCMh);
  const vpFeaturePointToPlane::Overlay o = f.overlay(cam.intrinsics);
  EXPECT_NEAR(out.scale, double(out.layout.camera.width) / cam.width, 1e-12);
  for (const auto &ip : o.points) {
    const cv::Point2d p = cv::Point2d(out.layout.camera.tl()) + overlayPixel(ip, out.scale) +
                          cv::Point2d(-pointRing(out.layout.camera.width), 0);
    EXPECT_TRUE(is(pixel(out.frame, p), kMeasuredOverlay)) << p;
  }
}

TEST(VideoFrame, NoMeasurementNoOverlay)
{
  const RunSpec c = loadRunSpecFile("config/paper_experiment.yaml");
  const Composed out = composeOne(c, recordAt(c, c.initialCMh, false));
  EXPECT_TRUE(out.overlay.points.empty());
  vpFeaturePointToPlane f;
  f.setAxisLength(c.axisLength);
  f.buildFrom(c.initialCMh, c.desiredCMh);
  for (const auto &ip : f.overlay(out.panelCamera.intrinsics).points) {
    const cv::Point2d p = cv::Point2d(out.layout.camera.tl()) + overlayPixel(ip, 1.0) +
                          cv::Point2d(-pointRing(out.layout.camera.width), 0);
    EXPECT_FALSE(is(pixel(out.frame, p), kMeasuredOverlay)) << p;
  }
}

TEST(VideoFrame, AFrameComposedIntoAGivenBufferIsTheComposersOwnPixelForPixel)
{
  // The recorder composes into the encoder's recycled buffers, which hold an older frame: every pixel must be
  // drawn. Two composers given the same inputs, one into its own frame, one into buffers of random pixels.
  const RunSpec c = loadRunSpecFile("config/paper_experiment_full.yaml");
  const Rig rig = makeRig(c);
  const Scene scene = videoScene(c, rig);
  const vpHomogeneousMatrix wMv(0, 0, -3, 0, 0, 0);
  FrameComposer own({640, 360}, c, scene, wMv, d435Camera(), "test"),
      given({640, 360}, c, scene, wMv, d435Camera(), "test");
  cv::RNG rng(7);
  for (int k = 0; k < 3; ++k) {
    CycleRecord r = recordAt(c, c.initialCMh, k != 1);
    r.t = 0.5 + k;
    r.e = vpColVector(5, 0.01 * (k + 1));
    VideoFrameInput in;
    in.record = &r;
    in.robot = robotPrimitives(rig, c.cMt);
    in.wMc = c.wMh * (c.initialCMh * vpHomogeneousMatrix(0.01 * k, 0, 0, 0, 0, 0)).inverse();
    cv::Mat buffer(360, 640, CV_8UC3);
    rng.fill(buffer, cv::RNG::UNIFORM, 0, 256);
    given.compose(in, buffer);
    EXPECT_EQ(cv::norm(own.compose(in), buffer, cv::NORM_INF), 0.0) << "frame " << k;
  }
}

TEST(VideoFrame, TheDepthPanelShowsTheWallAndTheHole)
{
  // Head-on at 0.6 m: the panel's centre sees into the bore (deeper, so redder), the corner the wall.
  RunSpec c = loadRunSpecFile("config/paper_experiment.yaml");
  c.initialCMh = vpHomogeneousMatrix(0, 0, 0.6, 0, 0, 0);
  const Composed out = composeOne(c, recordAt(c, c.initialCMh, false));
  const vpCameraParameters &K = out.panelCamera.intrinsics;
  const cv::Point2d centre = cv::Point2d(out.layout.camera.tl()) + cv::Point2d(K.get_u0(), K.get_v0());
  const cv::Vec3b hole = pixel(out.frame, centre);
  const cv::Vec3b wall = pixel(out.frame, centre + cv::Point2d(40, 30));
  EXPECT_NE(hole, cv::Vec3b(0, 0, 0));
  EXPECT_NE(wall, cv::Vec3b(0, 0, 0));
  EXPECT_GT(int(hole[2]) - int(hole[0]), int(wall[2]) - int(wall[0])) << "hole " << hole << " wall " << wall;
}

TEST(VideoRobot, TheKr120sShapesSitOnItsLinkFrames)
{
  const Kr120Params p = loadKr120ParamsFile("config/kr120r2500pro.yaml");
  ASSERT_FALSE(p.shapes.empty());
  const vpHomogeneousMatrix cMt(0, 0.15, 0, 0, 0, 0);
  const Kr120Model model(p, cMt);
  const JointVector q = p.home;
  const auto wMl = model.linkFrames(q);
  // Link frames agree with the model's own kinematics: link_6 carries the flange.
  const vpHomogeneousMatrix wMflange = wMl[5] * p.l6Mflange;
  EXPECT_LT((wMflange.getTranslationVector() - model.wMflange(q).getTranslationVector()).frobeniusNorm(), 1e-9);
  const std::vector<Primitive> prims = kr120Primitives(p, wMl);
  ASSERT_EQ(prims.size(), p.shapes.size());
  for (size_t i = 0; i < prims.size(); ++i) {
    const Kr120Shape &s = p.shapes[i];
    const vpHomogeneousMatrix expected = (s.link == 0 ? p.wMb : wMl[size_t(s.link - 1)]) * s.lMs;
    EXPECT_LT((prims[i].wMp.getTranslationVector() - expected.getTranslationVector()).frobeniusNorm(), 1e-12);
    EXPECT_EQ(prims[i].shape == Primitive::Shape::Cylinder, s.cylinder);
  }
  // The tool primitives end at the tool tip.
  const auto tool = toolPrimitives(model.wMc(q), model.wMt(q), nullptr);
  ASSERT_EQ(tool.size(), 3u);
  const Primitive &nozzle = tool[1];
  const vpTranslationVector tip =
      (nozzle.wMp * vpHomogeneousMatrix(0, 0, 0.5 * nozzle.sizeZ, 0, 0, 0)).getTranslationVector();
  EXPECT_LT((tip - model.wMt(q).getTranslationVector()).frobeniusNorm(), 1e-9);
}

TEST(VideoOutsideView, TheFittedViewpointShowsEveryPoint)
{
  const CameraModel cam = pinholeCamera(640, 400, kOutsideFov);
  const std::vector<vpTranslationVector> pts = {{0, 0, 0}, {0, 0, 2.5}, {2.4, -0.6, 0}, {2.4, 0.6, 1.1}, {1.5, 0, 1}};
  const vpHomogeneousMatrix wMv = fitOutsideView(pts, vpColVector({0, 0, 1}), vpColVector({1, 0, 0}), cam, 0.85);
  const vpHomogeneousMatrix vMw = wMv.inverse();
  double uMin = 1e9, uMax = -1e9, vMin = 1e9, vMax = -1e9;
  for (const auto &p : pts) {
    const vpTranslationVector q = vMw * p;
    ASSERT_GT(q[2], 0.3);
    const double u = cam.intrinsics.get_u0() + cam.intrinsics.get_px() * q[0] / q[2];
    const double v = cam.intrinsics.get_v0() + cam.intrinsics.get_py() * q[1] / q[2];
    uMin = std::min(uMin, u), uMax = std::max(uMax, u), vMin = std::min(vMin, v), vMax = std::max(vMax, v);
  }
  EXPECT_GE(uMin, 0.07 * 640 - 1);
  EXPECT_LE(uMax, 0.93 * 640 + 1);
  EXPECT_GE(vMin, 0.07 * 400 - 1);
  EXPECT_LE(vMax, 0.93 * 400 + 1);
  // Tight: some point touches the fill limit, so the scene is not lost in the distance.
  EXPECT_TRUE(uMin < 0.08 * 640 || uMax > 0.92 * 640 || vMin < 0.08 * 400 || vMax > 0.92 * 400);
  // The world's up is the image's up.
  EXPECT_LT(wMv[2][1], 0.0);
}

namespace
{
//! A config's run, its video scene and the outside view fitted to it at a picture size: what the outside-view
//! tests draw in.
struct OutsideViewCase {
  OutsideViewCase(const std::string &config, unsigned int width, unsigned int height)
      : c(loadRunSpecFile(config)), rig(makeRig(c)), scene(videoScene(c, rig)),
        cam(pinholeCamera(width, height, kOutsideFov)), view(scene, cam, videoViewpoint(c, rig, scene, cam))
  {
  }
  const RunSpec c;
  const Rig rig;
  const Scene scene;
  const CameraModel cam;
  OutsideView view;
};

// The outside view against one render of the scene and the robot together: the same picture, but where that render
// let one of the robot's back faces win a depth tie along a silhouette (it reads no depth there, and black): the
// view culls the robot's back faces and shows the front face. Returns the pixels that differ.
size_t expectOneRenderOfBoth(OutsideView &view, const Scene &scene, const CameraModel &cam,
                             const std::vector<Primitive> &robot, cv::Mat &out)
{
  view.render(robot, out);
  Scene both = scene;
  both.extras = robot;
  OsmesaRenderer one(both, cam);
  const IdealFrame f = one.render(view.wMv(), true);
  const cv::Mat want = colourToMat(f);
  OsmesaRenderer sceneOnly(scene, cam);
  const cv::Mat without = colourToMat(sceneOnly.render(view.wMv(), true));
  const cv::Mat got = out.clone();
  size_t differ = 0, atBackFace = 0;
  for (int v = 0; v < want.rows; ++v)
    for (int u = 0; u < want.cols; ++u)
      if (want.at<cv::Vec3b>(v, u) != got.at<cv::Vec3b>(v, u)) {
        ++differ;
        atBackFace += f.depth[size_t(v) * f.width + size_t(u)] == 0.0f;
      }
  EXPECT_EQ(differ, atBackFace);
  cv::Mat diff;
  cv::compare(want.reshape(1), without.reshape(1), diff, cv::CMP_NE);
  const int robotPixels = cv::countNonZero(diff);
  EXPECT_GT(robotPixels, 300) << "the test needs the robot in the picture";
  EXPECT_LT(differ, size_t(robotPixels / 200));
  return differ;
}
} // namespace

TEST(VideoOutsideView, TheRobotLaidOverTheKeptSceneIsOneRenderOfBoth)
{
  OutsideViewCase t("config/paper_experiment.yaml", 480, 300);
  [[maybe_unused]] auto &[c, rig, scene, cam, view] = t;
  cv::Mat frame(320, 500, CV_8UC3, cv::Scalar(1, 2, 3));
  cv::Mat out = frame(cv::Rect(10, 10, 480, 300));
  // Two robot poses: the second frame must not keep anything of the first.
  for (const vpHomogeneousMatrix &shift : {vpHomogeneousMatrix(), vpHomogeneousMatrix(0.1, 0.05, 0.2, 0, 0, 0)}) {
    const std::vector<Primitive> tool =
        toolPrimitives(c.wMh * (c.initialCMh * shift).inverse(), c.wMh * (c.initialCMh * shift).inverse() * c.cMt);
    expectOneRenderOfBoth(view, scene, cam, tool, out);
  }
}

TEST(VideoOutsideView, TheKr120LaidOverTheKeptSceneIsOneRenderOfBoth)
{
  OutsideViewCase t("config/paper_experiment_full.yaml", 704, 446);
  auto &[c, rig, scene, cam, view] = t;
  cv::Mat out(446, 704, CV_8UC3);
  expectOneRenderOfBoth(view, scene, cam, robotPrimitives(rig, c.cMt), out);
}

TEST(VideoOutsideView, TheRobotsWindowHoldsEveryPixelItCovers)
{
  OutsideViewCase t("config/paper_experiment_full.yaml", 480, 300);
  [[maybe_unused]] auto &[c, rig, scene, cam, view] = t;
  const vpHomogeneousMatrix wMv = view.wMv();
  const std::vector<Primitive> robot = robotPrimitives(rig, c.cMt);
  const ImageWindow w = view.window(robot);
  ASSERT_FALSE(w.empty());
  EXPECT_FALSE(w == ImageWindow::all(cam.width, cam.height)) << "the fitted view shows the arm inside the picture";
  // Ground truth: the robot rendered alone over the whole picture; every pixel it covers is inside the window.
  Scene only;
  only.wall.wMs = wMv * vpHomogeneousMatrix(0, 0, -10, 0, 0, 0);
  only.wall.width = only.wall.height = only.wall.thickness = 0.001;
  only.floor.enabled = false;
  only.extras = robot;
  OsmesaRenderer alone(only, cam);
  const IdealFrame f = alone.render(wMv, false);
  unsigned int covered = 0, outside = 0;
  for (unsigned int v = 0; v < f.height; ++v)
    for (unsigned int u = 0; u < f.width; ++u)
      if (f.depth[size_t(v) * f.width + u] > 0) {
        ++covered;
        outside += !(u >= w.u0 && u < w.u1() && v >= w.v0 && v < w.v1());
      }
  EXPECT_GT(covered, 1000u);
  EXPECT_EQ(outside, 0u);
  EXPECT_TRUE(view.window({}).empty());
  // A shape reaching behind the viewpoint may cover anything: the whole picture.
  Primitive behind = robot.front();
  behind.wMp = wMv * vpHomogeneousMatrix(0, 0, 0.01, 0, 0, 0);
  EXPECT_TRUE(view.window({behind}) == ImageWindow::all(cam.width, cam.height));
}

TEST(VideoOutsideView, ARobotAtRestGivesTheSamePictureAndAMoveIsShown)
{
  OutsideViewCase t("config/paper_experiment.yaml", 480, 300);
  [[maybe_unused]] auto &[c, rig, scene, cam, view] = t;
  const vpHomogeneousMatrix wMv = view.wMv();
  const auto toolAt = [&](double dx) {
    const vpHomogeneousMatrix wMc = c.wMh * (c.initialCMh * vpHomogeneousMatrix(dx, 0, 0, 0, 0, 0)).inverse();
    return toolPrimitives(wMc, wMc * c.cMt);
  };
  cv::Mat first(300, 480, CV_8UC3), again(300, 480, CV_8UC3), moved(300, 480, CV_8UC3);
  view.render(toolAt(0), first);
  view.render(toolAt(1e-7), again); // 0.1 micrometre: far below a pixel
  EXPECT_EQ(view.reused(), 1u);
  EXPECT_EQ(cv::norm(first, again, cv::NORM_INF), 0.0);
  view.render(toolAt(0.02), moved); // 2 cm: several pixels
  EXPECT_EQ(view.reused(), 1u);
  EXPECT_GT(cv::norm(first, moved, cv::NORM_L1), 0.0);
  // And the moved picture is the one a render of both gives.
  Scene both = scene;
  both.extras = toolAt(0.02);
  OsmesaRenderer one(both, cam);
  EXPECT_EQ(cv::norm(colourToMat(one.render(wMv, true)), moved, cv::NORM_INF), 0.0);
}

TEST(VideoFrame, AWindowedD435FrameIsCompletedAsTheWholeFrameShowsIt)
{
  // Head-on at 0.6 m: the loop's D435 frame of one instant, its search window alone and the whole image (the same
  // noise). The panel of the window keeps the loop's pixels there; elsewhere the composer's own D435 frame at the
  // panel's size reads the whole frame's depths, with noise of the same size in metres and the same invalid bands.
  RunSpec c = loadRunSpecFile("config/paper_experiment.yaml");
  c.initialCMh = vpHomogeneousMatrix(0, 0, 0.6, 0, 0, 0);
  const Rig rig = makeRig(c);
  const Scene scene = videoScene(c, rig);
  const CameraModel cam = d435Camera();
  const D435Settings settings;
  SimulatedD435 d435(scene, cam, settings);
  const vpHomogeneousMatrix wMc = c.wMh * c.initialCMh.inverse();
  D435Capture windowed, whole;
  const ImageWindow window{300, 140, 240, 190};
  d435.capture(wMc, CaptureRequest{window, NoiseFrame::Next, false}, windowed);
  d435.capture(wMc, CaptureRequest{std::nullopt, NoiseFrame::Same, false}, whole);
  ASSERT_TRUE(windowed.depth.window.has_value());

  FrameComposer composer({1280, 720}, c, scene, vpHomogeneousMatrix(0, 0, -3, 0, 0, 0), cam, "test", &settings);
  const CycleRecord r = recordAt(c, c.initialCMh, false);
  VideoFrameInput in;
  in.record = &r;
  in.wMc = wMc;
  in.depthCamera = &cam;
  in.depth = &whole.depth;
  const cv::Mat fromWhole = composer.compose(in)(composer.layout().camera).clone();
  in.depth = &windowed.depth;
  const cv::Mat fromWindow = composer.compose(in)(composer.layout().camera).clone();
  const DepthImage &own = composer.panelDepth();
  ASSERT_EQ(int(own.width), fromWindow.cols);
  ASSERT_EQ(int(own.height), fromWindow.rows);

  // Panel pixel (x, y) shows the loop's pixel (x / s, y / s) rounded down, as the nearest resize reads it.
  const double s = double(fromWindow.cols) / cam.width;
  const auto source = [&](int i) { return static_cast<unsigned int>(std::floor(i / s)); };
  // Within the window, one pixel in from its edge (the steps look at the neighbours): the loop's own pixels. Below
  // the caption band.
  int inside = 0, differ = 0;
  for (int y = 20; y < fromWindow.rows; ++y)
    for (int x = 0; x < fromWindow.cols; ++x) {
      const unsigned int u = source(x), v = source(y);
      if (u > window.u0 + 1 && u + 2 < window.u1() && v > window.v0 + 1 && v + 2 < window.v1()) {
        ++inside;
        differ += fromWindow.at<cv::Vec3b>(y, x) != fromWhole.at<cv::Vec3b>(y, x);
      }
    }
  EXPECT_GT(inside, 10000);
  EXPECT_EQ(differ, 0);

  // Elsewhere: the same depths within the noise, whose spread in metres is the loop's (the difference of two
  // independent draws: sqrt(2) sigma), and no depth where the whole frame has none.
  const double sigma = d435::axialNoise(0.6, cam.intrinsics.get_px(), settings.subpixel, settings.baseline);
  double sum = 0, sum2 = 0;
  int compared = 0, far = 0, validity = 0, outside = 0;
  for (int y = 0; y < fromWindow.rows; ++y)
    for (int x = 0; x < fromWindow.cols; ++x) {
      const unsigned int u = source(x), v = source(y);
      if (u >= window.u0 && u < window.u1() && v >= window.v0 && v < window.v1())
        continue;
      ++outside;
      const int a = own.at(unsigned(x), unsigned(y)), b = whole.depth.at(u, v);
      if ((a == 0) != (b == 0)) {
        ++validity;
        continue;
      }
      // The wall at 0.6 m (the bore and the floor are other depths).
      if (a == 0 || std::abs(b - 600) > 10)
        continue;
      const double d = 0.001 * (a - b);
      ++compared;
      sum += d;
      sum2 += d * d;
      far += std::abs(d) > 6 * sigma + 0.001;
    }
  ASSERT_GT(compared, outside / 2) << "the test needs the wall";
  const double mean = sum / compared, spread = std::sqrt(sum2 / compared - mean * mean);
  EXPECT_LT(std::abs(mean), 0.2 * sigma + 0.0002);
  // Millimetre steps add 1/sqrt(6) mm of spread to the difference of two rounded draws.
  const double want = std::sqrt(2 * sigma * sigma + 0.001 * 0.001 / 6);
  EXPECT_NEAR(spread, want, 0.15 * want) << "sigma " << sigma;
  EXPECT_LT(far, compared / 1000);
  // The left band and the edges of the invalid regions may move by a pixel of the panel.
  EXPECT_LT(validity, outside / 100);
}

// A part's holes on the depth panel (docs/parts.md): the target's predicted mouth drawn as its circle, projected from
// the prior's pose through the camera, where the panel shows that pixel; nothing of it without priors.
TEST(VideoFrame, TheTargetsPredictedMouthIsDrawnWhereThePriorProjects)
{
  const RunSpec c = loadRunSpecFile("config/paper_experiment.yaml");
  const CameraModel cam = d435Camera();
  const DepthImage depth = uniformDepth(cam, 700);
  HolePriors priors;
  HolePrior target, other;
  target.cMh = vpHomogeneousMatrix(0.05, 0.02, 0.7, 0, 0, 0);
  target.diameter = 0.05;
  target.name = "target";
  other.cMh = vpHomogeneousMatrix(-0.1, 0.02, 0.7, 0, 0, 0);
  other.diameter = 0.05;
  other.name = "other";
  priors.holes = {target, other};
  priors.target = 0;
  HoleDetection none; // nothing found: only the priors are drawn
  none.failure = HoleDetectionFailure::NoHoleSizedOpening;
  const CycleRecord r = recordAt(c, c.initialCMh, false);
  const Composed with = composeOne(c, r, &depth, &cam, &none, &priors);
  const Composed without = composeOne(c, r, &depth, &cam);
  const double s = double(with.layout.camera.width) / cam.width;
  const vpCameraParameters &K = cam.intrinsics;
  const cv::Point2d centre =
      cv::Point2d(with.layout.camera.tl()) + cv::Point2d((K.get_px() * 0.05 / 0.7 + K.get_u0() + 0.5) * s - 0.5,
                                                         (K.get_py() * 0.02 / 0.7 + K.get_v0() + 0.5) * s - 0.5);
  const double radius = K.get_px() * 0.025 / 0.7 * s;
  // Anti-aliased over the depth's colour: some pixel within one of where the circle passes has the overlay's hue
  // (blue and red strong, green none), which no colour of the depth's turbo map has.
  auto magentaNear = [](const cv::Mat &m, const cv::Point2d &p) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Vec3b px = pixel(m, p + cv::Point2d(dx, dy));
        if (px[0] > 150 && px[2] > 150 && px[1] < 40 && std::abs(int(px[0]) - int(px[2])) < 30)
          return true;
      }
    return false;
  };
  for (const cv::Point2d dir : {cv::Point2d(1, 0), cv::Point2d(-1, 0), cv::Point2d(0, 1), cv::Point2d(0, -1)}) {
    const cv::Point2d q = centre + radius * dir;
    EXPECT_TRUE(magentaNear(with.frame, q)) << q << ": " << pixel(with.frame, q);
    EXPECT_FALSE(magentaNear(without.frame, q)) << q;
  }
  // Its centre is the depth's colour, not the ring's.
  EXPECT_FALSE(magentaNear(with.frame, centre));
}
