// SPDX-License-Identifier: GPL-2.0-or-later
// The sensor's foreground fattening (D435Settings::edgeSmearing) undone on the rim (HoleDetectorParams::fattening,
// docs/detector.md#edge-fattening), on frames of the project's renderer and D435 model against the renderer's truth:
// the rim points of a fattened frame lie on the true mouth, and the mouth's centre on the break map's tilted views,
// where the free circle (the axis unknown) traded its centre against its radius, is within the map's millimetre.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <p2pvs/sim/SimulatedD435.h>
#include <p2pvs/vision/HoleDetector.h>

#include "DepthCloud.h"
#include "RimExtraction.h"
#include "WallPlane.h"
#include "support/RenderedWall.h"
#include "support/RimResiduals.h"
#include "support/SyntheticDepth.h"

using namespace p2pvs;

namespace
{

//! At the servo's goal view (0.6 m ahead, 0.15 m aside: the bore's side is seen behind the lower half of the mouth),
//! shifted by sub-pixel steps frame to frame, with the sensor fattening by radius px: the rim points' mean distance
//! to the true mouth on the half the wall hides the bore behind (hidden: the fattened one) and on the half where the
//! bore's side is seen (nothing fattened).
test::HalfResiduals residualsAtTheGoal(int radius, bool undo, int frames)
{
  const Scene scene = test::renderedWall();
  const CameraIntrinsics K = test::detectorIntrinsics(d435Camera());
  HoleDetectorParams params;
  params.fattening.radiusPixels = undo ? radius : 0;
  D435Settings settings;
  settings.edgeSmearing = true;
  settings.smearRadius = radius;
  SimulatedD435 camera(scene, d435Camera(), settings);
  return test::rimResidualsAtTheGoal(camera, params, frames, 5,
                                     [&](const Cloud &cloud, const WallPlane &plane, std::vector<RimPoint> &rim) {
                                       std::vector<PixelClass> labels, rimLabels;
                                       std::vector<std::uint32_t> scratch;
                                       classifyPixels(cloud, plane, params, labels);
                                       unfattenOpenings(cloud, K, plane, params, labels, rimLabels, scratch);
                                       extractRimPoints(cloud, rimLabels, K, plane, params, rim);
                                     });
}

//! config/break_map.yaml's camera: fattening 1 px, a tenth of the edge pixels flying, the 1/32 px disparity step and
//! the incidence term.
D435Settings breakMapCamera()
{
  D435Settings settings;
  settings.edgeSmearing = true;
  settings.smearRadius = 1;
  settings.flyingFraction = 0.1;
  settings.disparityStep = 1.0 / 32;
  settings.angleNoise = AngleNoise::Nguyen;
  return settings;
}

//! The rim's parameters as detectorParamsFor() sets them from that camera (the pose's; not the covariance's).
HoleDetectorParams breakMapDetectorParams(const D435Settings &settings, const CameraIntrinsics &K)
{
  HoleDetectorParams params;
  params.fattening.radiusPixels = settings.smearRadius;
  params.fattening.jump = settings.smearJump;
  params.flyingPixels = true;
  params.noise.disparityStep = settings.disparityStep;
  params.noise.fx = K.fx;
  return params;
}

} // namespace

TEST(EdgeFattening, UndoneTheRimPointsOfAFattenedFrameLieOnTheMouth)
{
  constexpr int kFrames = 25;
  const double footprint = 0.6 / test::detectorIntrinsics(d435Camera()).fx;
  for (int radius : {1, 2}) {
    const test::HalfResiduals as = residualsAtTheGoal(radius, false, kFrames),
                              undone = residualsAtTheGoal(radius, true, kFrames);
    std::printf("goal view, fattening %d px, mean distance of the rim points to the true mouth: hidden side %+.3f px "
                "(as read %+.3f px, %d points), seen side %+.3f px (as read %+.3f px)\n",
                radius, undone.hidden / footprint, as.hidden / footprint, undone.hiddenPoints, undone.seen / footprint,
                as.seen / footprint);
    // The case exists: where the wall hides the bore, the read rim is inside the mouth by about the radius.
    EXPECT_LT(as.hidden, -0.5 * radius * footprint);
    // A tenth of a pixel: the pixel grid's share of the centre's error that the detection's covariance allows
    // (HoleDetectorParams::rimSystematicPixels); the seen side, which the sensor did not fatten, as well.
    EXPECT_LT(std::abs(undone.hidden), 0.1 * footprint) << radius << " px";
    EXPECT_LT(std::abs(undone.seen), 0.1 * footprint) << radius << " px";
  }
}

TEST(EdgeFattening, UndoneTheMouthOnTheBreakMapsTiltedViewsIsWithinAMillimetre)
{
  // config/break_map.yaml's fattening, 1 px, alone: what broke the free circle's centre on the map's matte views
  // (with the map's flying pixels and disparity step too, single frames at 0.7 m are still 1.2 mm off:
  // docs/breakmap.md).
  const Scene scene = test::renderedWall();
  D435Settings settings;
  settings.edgeSmearing = true;
  settings.smearRadius = 1;
  SimulatedD435 camera(scene, d435Camera(), settings);
  const CameraIntrinsics K = test::detectorIntrinsics(d435Camera());
  HoleDetectorParams declared;
  declared.fattening.radiusPixels = 1;
  HoleDetector undone(declared), asRead{HoleDetectorParams{}};
  double worst = 0, worstAsRead = 0;
  int n = 0;
  // The break map's view (p2pvs scan): range r along the line of sight at `angle` from the hole's axis, aimed at
  // the mouth. At 0.7 m and +-10 deg the free circle was 1.7 to 2.3 mm off with the fattening as read (at 1.1 m it
  // is still 1.2 to 1.5 mm off in some frames with the fattening undone: docs/breakmap.md).
  for (const double range : {0.7})
    for (const double angle : {-10.0, 10.0})
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const double a = angle * M_PI / 180;
        const vpHomogeneousMatrix wMc =
            scene.holes[0].wMh * test::scanPose(range * std::cos(a), range * std::sin(a), -angle, 0);
        const vpHomogeneousMatrix cMh = wMc.inverse() * scene.holes[0].wMh;
        camera.model().reseed(seed);
        const D435Capture shot = camera.capture(wMc, false);
        const auto centreError = [&](HoleDetector &detector) {
          const HoleDetection d = detector.detect(shot.depth.mm, K);
          if (!d.found) {
            ADD_FAILURE() << range << " m, " << angle << " deg, seed " << seed << ": " << d.reason;
            return 1.0;
          }
          return (d.cMh.getTranslationVector() - cMh.getTranslationVector()).frobeniusNorm();
        };
        const double e = centreError(undone), e0 = centreError(asRead);
        EXPECT_LT(e, 1e-3) << range << " m, " << angle << " deg, seed " << seed;
        worst = std::max(worst, e);
        worstAsRead = std::max(worstAsRead, e0);
        ++n;
      }
  std::printf("break map's tilted views, %d frames: worst centre error %.3f mm with the fattening undone, %.3f mm as "
              "read\n",
              n, worst * 1000, worstAsRead * 1000);
  EXPECT_GT(worstAsRead, 1e-3) << "the case exists: as read, the fattening moves a centre beyond the millimetre";
}

TEST(EdgeFattening, WithFlyingPixelsTheMouthAt1m1And10DegIsWithinTheMapsMillimetre)
{
  // config/break_map.yaml's camera, all four artefacts: fattening 1 px, a tenth of the edge pixels flying, the
  // 1/32 px disparity step, the incidence term. At 1.1 m a pixel is 2.6 mm on the wall, so the map's 1 mm is 0.39 px.
  // A flying pixel's depth, drawn between the wall and the far surface, once passed for the bore's side behind the
  // mouth and pulled the circle (docs/breakmap.md#the-fig-5-region-where-the-centres-error-comes-from): 2 of these 10
  // frames were 1.15 and 1.90 mm off.
  const Scene scene = test::renderedWall();
  const D435Settings settings = breakMapCamera();
  SimulatedD435 camera(scene, d435Camera(), settings);
  const CameraIntrinsics K = test::detectorIntrinsics(d435Camera());
  HoleDetector detector(breakMapDetectorParams(settings, K));
  constexpr double kRange = 1.1, kAngle = 10;
  const double a = kAngle * M_PI / 180;
  const vpHomogeneousMatrix wMc =
      scene.holes[0].wMh * test::scanPose(kRange * std::cos(a), kRange * std::sin(a), -kAngle, 0);
  const vpHomogeneousMatrix cMh = wMc.inverse() * scene.holes[0].wMh;
  const double footprint = kRange / K.fx;
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    camera.model().reseed(seed);
    const HoleDetection d = detector.detect(camera.capture(wMc, false).depth.mm, K);
    ASSERT_TRUE(d.found) << "seed " << seed << ": " << d.reason;
    const double e = (d.cMh.getTranslationVector() - cMh.getTranslationVector()).frobeniusNorm();
    EXPECT_LT(e, 1e-3) << "seed " << seed << ": " << e / footprint << " px";
    worst = std::max(worst, e);
  }
  std::printf("1.1 m, 10 deg, the break map's camera, 10 frames: worst centre error %.3f mm (%.2f px)\n", worst * 1000,
              worst / footprint);
}

TEST(EdgeFattening, WithFlyingPixelsAFlyingPixelMovesTheRimByNoMoreThanItsOwnPixel)
{
  // The break map's camera (config/break_map.yaml: fattening 1 px, a tenth of the edge pixels flying, the 1/32 px
  // disparity step, the incidence term) at the matte Fig. 5 region's far cells, where 1 mm is 0.4 px. The flying
  // pixels are drawn from their own stream, so the same seed without them is the same frame with none flying: the
  // rim points' mean distance to the true mouth, with them less without them, is what they move the rim by. A flying
  // pixel opens at most itself, a one-pixel bump outwards on a tenth of the rim's pixels at most: a tenth of a pixel
  // on average. Read far, it opened the fattening's radius round it too, a bump of 2 px and 3 px wide
  // (docs/breakmap.md#flying-pixels-read-far): 0.3 px.
  const Scene scene = test::renderedWall();
  const D435Settings settings = breakMapCamera();
  D435Settings none = settings;
  none.flyingFraction = 0;
  SimulatedD435 flying(scene, d435Camera(), settings), still(scene, d435Camera(), none);
  const CameraIntrinsics K = test::detectorIntrinsics(d435Camera());
  // as detectorParamsFor() sets them from the flying camera, for both frames
  const HoleDetectorParams params = breakMapDetectorParams(settings, K);
  double added = 0, worst = 0;
  int frames = 0;
  for (const double range : {1.0, 1.2})
    for (const double angle : {5.0, 10.0})
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const double a = angle * M_PI / 180;
        const vpHomogeneousMatrix wMc =
            scene.holes[0].wMh * test::scanPose(range * std::cos(a), range * std::sin(a), -angle, 0);
        const vpHomogeneousMatrix cMh = wMc.inverse() * scene.holes[0].wMh;
        const Eigen::Vector3d centre(cMh[0][3], cMh[1][3], cMh[2][3]), n(cMh[0][2], cMh[1][2], cMh[2][2]);
        const double footprint = range / K.fx;
        double mean[2] = {0, 0};
        for (int k = 0; k < 2; ++k) {
          SimulatedD435 &camera = k == 0 ? flying : still;
          camera.model().reseed(seed);
          Cloud cloud;
          depthToCloud(camera.capture(wMc, false).depth.mm, K, 0.001, cloud);
          std::string why;
          const std::optional<WallPlane> plane = fitWallPlane(cloud, params, why);
          ASSERT_TRUE(plane) << why;
          std::vector<PixelClass> labels, rimLabels;
          std::vector<std::uint32_t> scratch;
          std::vector<RimPoint> rim;
          classifyPixels(cloud, *plane, params, labels);
          unfattenOpenings(cloud, K, *plane, params, labels, rimLabels, scratch);
          extractRimPoints(cloud, rimLabels, K, *plane, params, rim);
          int points = 0;
          for (const RimPoint &q : rim) {
            Eigen::Vector3d d = q.p - centre;
            d -= n * n.dot(d);
            const double residual = d.norm() - 0.025;
            if (std::abs(residual) > 0.006) // the rims of other edges in view
              continue;
            mean[k] += residual / footprint;
            ++points;
          }
          ASSERT_GT(points, 40) << range << " m, " << angle << " deg, seed " << seed;
          mean[k] /= points;
        }
        added += mean[0] - mean[1];
        worst = std::max(worst, mean[0] - mean[1]);
        ++frames;
      }
  added /= frames;
  std::printf("1.0 and 1.2 m, 5 and 10 deg, %d frames: the flying pixels move the rim outwards by %+.3f px on "
              "average, %+.3f px at worst\n",
              frames, added, worst);
  EXPECT_LT(added, settings.flyingFraction);
}
