// SPDX-License-Identifier: GPL-2.0-or-later
// The campaign's visible region: starts drawn from it are seen by the rendered D435 and found by the detector, and
// the starts it refuses fail in the rendered image for the reason it gives.
#include <gtest/gtest.h>

#include <cmath>

#include <visp3/core/vpMeterPixelConversion.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Campaign.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/StartVisibility.h>
#include <p2pvs/sim/SimulatedD435.h>

namespace
{

struct Pixel {
  bool inside = false;
  unsigned int u = 0, v = 0;
  double z = 0; //!< m, the point's depth
};

//! The pixel of the point at angle a on the circle of radius r about the hole's centre, in the wall plane.
Pixel project(const vpHomogeneousMatrix &cMh, double r, double a, const p2pvs::CameraModel &cam)
{
  const vpColVector hP = {r * std::cos(a), r * std::sin(a), 0.0};
  const vpColVector cP = cMh.getRotationMatrix() * hP + vpColVector(cMh.getTranslationVector());
  Pixel p;
  p.z = cP[2];
  if (cP[2] <= 0)
    return p;
  double u = 0, v = 0;
  vpMeterPixelConversion::convertPoint(cam.intrinsics, cP[0] / cP[2], cP[1] / cP[2], u, v);
  p.inside = u >= 0 && v >= 0 && u <= cam.width - 1 && v <= cam.height - 1;
  if (p.inside) {
    p.u = static_cast<unsigned int>(std::lround(u));
    p.v = static_cast<unsigned int>(std::lround(v));
  }
  return p;
}

struct Chain {
  p2pvs::ServoConfigFile file = p2pvs::loadServoConfigFile("config/paper_experiment_full.yaml");
  const p2pvs::D435CameraSpec &d435 = *p2pvs::d435Of(file.run);
  p2pvs::SimulatedD435 camera{file.run.scene, d435.d435.camera, d435.d435.settings};
  p2pvs::HoleDetector detector{p2pvs::servoDetectorParams(file.run, d435)};
  p2pvs::D435Capture capture;

  const p2pvs::D435Capture &render(const vpHomogeneousMatrix &cMh)
  {
    camera.capture(file.run.wMh * cMh.inverse(), capture, false);
    return capture;
  }
};

} // namespace

TEST(StartVisibility, TheFullChainsCampaignDrawsVisibleStartsAndTheIdealOneTheGrid)
{
  const p2pvs::ServoConfigFile full = p2pvs::loadServoConfigFile("config/paper_experiment_full.yaml");
  EXPECT_EQ(full.campaign.region, p2pvs::CampaignRegion::Visible);
  EXPECT_EQ(full.campaign.visibility.camera.width, p2pvs::d435Of(full.run)->d435.camera.width);
  EXPECT_DOUBLE_EQ(full.campaign.visibility.diameter, full.run.scene.holes.front().diameter);
  const p2pvs::ServoConfigFile ideal = p2pvs::loadServoConfigFile("config/paper_experiment.yaml");
  EXPECT_EQ(ideal.campaign.region, p2pvs::CampaignRegion::Grid);
}

TEST(StartVisibility, DrawnVisibleStartsAreSeenAndFoundInTheRenderedDepth)
{
  Chain chain;
  p2pvs::CampaignSpec campaign = chain.file.campaign;
  ASSERT_EQ(campaign.region, p2pvs::CampaignRegion::Visible);
  const p2pvs::StartVisibility &model = campaign.visibility;
  const p2pvs::CameraModel &cam = model.camera;
  const p2pvs::CameraIntrinsics intr = p2pvs::intrinsicsOf(cam);
  const double wallRadius = 0.5 * model.wallRing * model.diameter;
  for (int i = 0; i < 12; ++i) {
    const p2pvs::Viewpoint start = p2pvs::drawStart(campaign, i);
    const vpHomogeneousMatrix cMh = p2pvs::holePoseFromViewpoint(start);
    ASSERT_TRUE(p2pvs::startVisible(cMh, model).visible);
    const p2pvs::D435Capture &cap = chain.render(cMh);
    // The wall ring the model reasons on is in the rendered image, at the depth the model gives it, and the
    // D435 reads depth there (beyond its minimum range, seen by both imagers).
    int valid = 0, total = 0;
    for (int k = 0; k < 16; ++k) {
      const Pixel p = project(cMh, wallRadius, 2 * M_PI * k / 16, cam);
      if (!p.inside)
        continue;
      ++total;
      // The pixel's centre is within half a pixel of the point: the wall's depth there within a millimetre.
      EXPECT_NEAR(cap.ideal.depth[p.v * cam.width + p.u], p.z, 1e-3) << "start " << i;
      valid += cap.depth.at(p.u, p.v) > 0;
    }
    EXPECT_GE(valid, total - 1) << "start " << i << ": the wall round the mouth reads no depth";
    const p2pvs::HoleDetection det = chain.detector.detect(cap.depth.mm, intr);
    ASSERT_TRUE(det.found) << "start " << i << " (d " << start.d << ", l " << start.l << "): " << det.reason;
    // Within the scan's bounds for a right detection (docs: 95th percentiles of 2 mm and 0.8 degrees).
    const double centreError = (det.cMh.getTranslationVector() - cMh.getTranslationVector()).frobeniusNorm();
    const double axisError = std::acos(
        std::min(1.0, vpColVector::dotProd(det.cMh.getRotationMatrix().getCol(2), cMh.getRotationMatrix().getCol(2))));
    EXPECT_LT(centreError, 5e-3) << "start " << i;
    EXPECT_LT(axisError, 2 * M_PI / 180) << "start " << i;
  }
}

TEST(StartVisibility, RefusedStartsFailInTheRenderedDepthForTheReasonGiven)
{
  Chain chain;
  p2pvs::CampaignSpec grid = chain.file.campaign;
  grid.region = p2pvs::CampaignRegion::Grid;
  const p2pvs::StartVisibility &model = grid.visibility;
  const p2pvs::CameraModel &cam = model.camera;
  const p2pvs::CameraIntrinsics intr = p2pvs::intrinsicsOf(cam);
  // The config's box, whose refusals are mostly out of the image, then its near end, where the wall is too near.
  p2pvs::CampaignSpec nearEnd = grid;
  nearEnd.d = {0.28, 0.34};
  int outOfImage = 0, leftBand = 0, tooNear = 0;
  for (int i = 0; i < 800 && (outOfImage < 3 || leftBand < 2 || tooNear < 2); ++i) {
    const p2pvs::Viewpoint start = p2pvs::drawStart(i < 400 ? grid : nearEnd, i);
    const vpHomogeneousMatrix cMh = p2pvs::holePoseFromViewpoint(start);
    const p2pvs::VisibilityVerdict verdict = p2pvs::startVisible(cMh, model);
    if (verdict.visible)
      continue;
    const bool image = verdict.reason.find("inside the image") != std::string::npos;
    const bool band = verdict.reason.find("left band") != std::string::npos;
    const bool near = verdict.reason.find("minimum range") != std::string::npos;
    ASSERT_TRUE(image || band || near) << verdict.reason;
    if ((image && outOfImage >= 3) || (band && leftBand >= 2) || (near && tooNear >= 2))
      continue;
    const p2pvs::D435Capture &cap = chain.render(cMh);
    if (image) {
      ++outOfImage;
      // Part of the rim projects outside the image: the scan never found such a hole, nor does the detector.
      bool someOutside = false;
      for (int k = 0; k < 32; ++k)
        someOutside |= !project(cMh, 0.5 * model.diameter, 2 * M_PI * k / 32, cam).inside;
      EXPECT_TRUE(someOutside);
      EXPECT_FALSE(chain.detector.detect(cap.depth.mm, intr).found) << "start " << i;
    } else if (band) {
      ++leftBand;
      // Just outside the rim, where the wall is, the D435 reads no depth on some of the mouth's left side.
      int hidden = 0;
      for (int k = 0; k < 32; ++k) {
        const Pixel p = project(cMh, 0.5 * model.diameter + 0.002, 2 * M_PI * k / 32, cam);
        if (p.inside && cap.ideal.depth[p.v * cam.width + p.u] > 0 && cap.depth.at(p.u, p.v) == 0 &&
            p.u < cam.intrinsics.get_px() * model.settings.baseline / p.z + 1)
          ++hidden;
      }
      EXPECT_GT(hidden, 0) << "start " << i;
    } else {
      ++tooNear;
      // The rendered wall round the mouth comes nearer than the minimum range (plus the noise margin).
      double nearest = 1e9;
      for (int k = 0; k < 32; ++k) {
        const Pixel p = project(cMh, 0.5 * model.wallRing * model.diameter, 2 * M_PI * k / 32, cam);
        if (p.inside && cap.ideal.depth[p.v * cam.width + p.u] > 0)
          nearest = std::min<double>(nearest, cap.ideal.depth[p.v * cam.width + p.u]);
      }
      const double sigma = p2pvs::d435::axialNoise(model.settings.minRange, cam.intrinsics.get_px(),
                                                   model.settings.subpixel, model.settings.baseline);
      EXPECT_LT(nearest, model.settings.minRange + 3 * sigma + 1e-3) << "start " << i;
    }
  }
  EXPECT_EQ(outOfImage, 3);
  EXPECT_EQ(leftBand, 2);
  EXPECT_EQ(tooNear, 2);
}

TEST(StartVisibility, ARegionWithNoVisibleStartIsAnError)
{
  p2pvs::CampaignSpec c;
  c.region = p2pvs::CampaignRegion::Visible;
  c.d = {0.1, 0.2}; // the wall inside the D435's minimum range everywhere
  EXPECT_THROW(p2pvs::drawStart(c, 0), std::runtime_error);
}

TEST(StartVisibility, TheRegionKeyIsReadAndCheckedInTheConfig)
{
  const std::string minimal =
      "servo: {}\nposes: {initial_cMh: [0, 0, 1, 0, 0, 0], desired_cMh: [0, 0, 0.5, 0, 0, 0]}\n";
  auto load = [&](const std::string &extra) {
    return p2pvs::loadServoConfig(p2pvs::ConfigNode::loadString(minimal + extra, "region.yaml")).campaign;
  };
  EXPECT_EQ(load("").region, p2pvs::CampaignRegion::Grid);
  EXPECT_EQ(load("campaign: {region: visible}\n").region, p2pvs::CampaignRegion::Visible);
  EXPECT_EQ(load("camera: {type: d435}\n").region, p2pvs::CampaignRegion::Visible);
  EXPECT_EQ(load("camera: {type: d435}\ncampaign: {region: grid}\n").region, p2pvs::CampaignRegion::Grid);
  EXPECT_THROW(load("campaign: {region: everywhere}\n"), p2pvs::ConfigError);
  // The visibility model is the camera's: a 640x480 D435 is narrower than the default 848x480.
  EXPECT_EQ(load("camera: {type: d435, resolution: 640x480}\n").visibility.camera.width, 640u);
}
