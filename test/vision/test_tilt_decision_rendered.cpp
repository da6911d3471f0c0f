// SPDX-License-Identifier: GPL-2.0-or-later
// When a declared bore is taken for a tilted one (commit 1fe365d; docs/detector.md#the-axis-from-the-mouth), on
// rendered D435 frames of the parts' meshes: only where the prior's axis is off the wall's normal by more than
// boreMinTiltDeg plus the fixture's rotation tolerance (HolePrior::axisBound). A straight hole of a part believed a
// few degrees off keeps the wall's normal; the boss's 15 deg bore is still fitted as tilted.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <visp3/core/vpMath.h>

#include <p2pvs/config/SceneConfig.h>
#include <p2pvs/loop/PartPriors.h>
#include <p2pvs/sim/SimulatedD435.h>
#include <p2pvs/vision/HoleDetector.h>

#include "support/RenderedWall.h"
#include "support/SyntheticDepth.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

struct Views {
  int frames = 0, found = 0, fromMouth = 0;
  double worstAxisDeg = 0;
};

/*!
  The config's target seen from six views (0.35 and 0.5 m, square and turned by 10 and -15 deg), the part believed
  turned by believedOffDeg about the target's x at its mouth, the fixture's rotation tolerance toleranceDeg.
*/
Views views(const std::string &config, double believedOffDeg, double toleranceDeg)
{
  const Scene scene = loadRenderConfigFile(config).scene;
  const vpHomogeneousMatrix wMh = scene.part->wMh(scene.part->target);
  const vpHomogeneousMatrix pMh = scene.part->wMp.inverse() * wMh;
  PartPriorSource source = partPriorSource(scene, wMh, FixtureSpec{});
  source.believedWMp =
      scene.part->wMp * pMh * vpHomogeneousMatrix(0, 0, 0, vpMath::rad(believedOffDeg), 0, 0) * pMh.inverse();
  source.toleranceTranslation = 0.002;
  source.toleranceRotation = vpMath::rad(toleranceDeg);
  const CameraModel model = d435Camera();
  const CameraIntrinsics K = detectorIntrinsics(model);
  D435Settings settings;
  settings.seed = 1;
  SimulatedD435 camera(scene, model, settings);
  Views v;
  for (double distance : {0.35, 0.5})
    for (double theta : {0.0, 10.0, -15.0}) {
      const vpHomogeneousMatrix wMc = wMh * scanPose(distance, 0, theta, 0.5 * theta);
      HoleDetectorParams params;
      params.searchWindowDiameters = 1.5;
      params.priors = holePriorsAt(source, wMc);
      const HoleDetection d = HoleDetector(params).detect(camera.capture(wMc, false).depth.mm, K);
      ++v.frames;
      if (!d.found) {
        ADD_FAILURE() << config << " at " << distance << " m, " << theta << " deg: " << d.reason;
        continue;
      }
      ++v.found;
      v.fromMouth += d.axisFromMouth;
      double centre = 0, axisDeg = 0;
      poseErrors(d.cMh, wMc.inverse() * wMh, centre, axisDeg);
      v.worstAxisDeg = std::max(v.worstAxisDeg, axisDeg);
    }
  std::printf("%s, believed %.1f deg off, tolerance %.1f deg: %d of %d found, %d axes from the mouth, worst axis "
              "%.3f deg\n",
              config.c_str(), believedOffDeg, toleranceDeg, v.found, v.frames, v.fromMouth, v.worstAxisDeg);
  return v;
}

} // namespace

TEST(TiltDecisionRendered, ThePlatesStraightHoleBelievedSixDegreesOffKeepsTheWallsNormal)
{
  // The campaign's fixture, +-3 deg about each axis: a tolerance of sqrt(3) x 3 deg. Believed 6 deg off, the prior's
  // axis is beyond boreMinTiltDeg (4 deg) of the wall but within 4 deg plus the tolerance. Before 1fe365d the mouth's
  // fit was tried on the straight Ø17 and, at 0.5 m, turned its axis by degrees.
  const Views v = views("config/parts/plate.yaml", 6, std::sqrt(3.0) * 3);
  EXPECT_EQ(v.found, v.frames);
  EXPECT_EQ(v.fromMouth, 0);
  // The wall's normal, within the priors tests' 0.5 deg.
  EXPECT_LT(v.worstAxisDeg, 0.5);
}

TEST(TiltDecisionRendered, TheBossesBoreBelievedTwoDegreesOffIsStillTakenAsTilted)
{
  // Its 15 deg bore, believed 2 deg off: 13 deg or more from the wall, beyond 4 deg plus the same tolerance.
  const Views v = views("config/parts/boss_r150.yaml", 2, std::sqrt(3.0) * 3);
  EXPECT_EQ(v.found, v.frames);
  EXPECT_EQ(v.fromMouth, v.found);
  // The 2 deg asked of the axis from the mouth (test_boss_rendered).
  EXPECT_LT(v.worstAxisDeg, 2.0);
}
