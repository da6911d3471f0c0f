// SPDX-License-Identifier: GPL-2.0-or-later
// The boss's tilted bore on rendered D435 frames (docs/parts.md#the-bosss-bore-axis): its Ø20 bore, 15 deg off the
// face's normal, shows too little of its side for the bore's cylinder; the axis from the mouth
// (docs/detector.md#the-axis-from-the-mouth) against the renderer's truth, on views at 0.35 to 0.6 m within 20 deg.
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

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

struct Tally {
  int frames = 0, found = 0, within2 = 0, centreWithin1 = 0;
  double worstAxisDeg = 0;
};

//! frames views of the config's bore, the part believed off by up to 4 mm (sweep_hole_priors's draw for a lone hole).
Tally sweep(const std::string &config, int frames, unsigned seed, bool mouthAxis)
{
  const Scene scene = loadRenderConfigFile(config).scene;
  const vpHomogeneousMatrix wMh = declaredHolePoses(scene).at(0);
  PartPriorSource source = partPriorSource(scene, scene.part->wMh(scene.part->target), FixtureSpec{});
  D435Settings settings;
  settings.seed = seed;
  SimulatedD435 camera(scene, d435Camera(), settings);
  const CameraIntrinsics K = detectorIntrinsics(d435Camera());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> distance(0.35, 0.6), angle(-20, 20), turn(-M_PI, M_PI), fraction(0, 0.4);
  HoleDetector detector;
  Tally t;
  while (t.frames < frames) {
    const double d = distance(rng), theta = angle(rng), phi = angle(rng), f = fraction(rng), a = turn(rng);
    const vpHomogeneousMatrix hMc = scanPose(d, 0, theta, phi);
    SyntheticHole probe;
    probe.radius = 0.5 * scene.part->holes[0].diameter;
    if (!holeInView(probe, hMc, K))
      continue;
    ++t.frames;
    const vpHomogeneousMatrix wMc = wMh * hMc;
    PartPriorSource s = source;
    s.believedWMp = scene.part->wMp * vpHomogeneousMatrix(0.01 * f * std::cos(a), 0.01 * f * std::sin(a), 0, 0, 0, 0);
    s.toleranceTranslation = 0.01 * f;
    HoleDetectorParams params;
    params.searchWindowDiameters = 1.5;
    params.mouthProfileAxis = mouthAxis;
    params.priors = holePriorsAt(s, wMc);
    detector.setParams(params);
    const HoleDetection det = detector.detect(camera.capture(wMc, false).depth.mm, K);
    if (!det.found)
      continue;
    ++t.found;
    double centre = 0, axisDeg = 0;
    poseErrors(det.cMh, hMc.inverse(), centre, axisDeg);
    t.within2 += axisDeg <= 2.0;
    t.centreWithin1 += centre <= 1e-3;
    t.worstAxisDeg = std::max(t.worstAxisDeg, axisDeg);
  }
  std::printf("%s: %d frames, %d found, axis within 2 deg %d (worst %.2f deg), centre within 1 mm %d\n", config.c_str(),
              t.frames, t.found, t.within2, t.worstAxisDeg, t.centreWithin1);
  return t;
}

} // namespace

TEST(BossRendered, TheR150BoresAxisFromItsMouthIsWithin2DegIn95Of100Views)
{
  const Tally t = sweep("config/parts/boss_r150.yaml", 100, 1, true);
  EXPECT_GE(t.within2, 95);
  // The mouth, where the axis crosses the face's quadric: within the project's 1 mm in most views.
  EXPECT_GE(t.centreWithin1, 95);
}

TEST(BossRendered, WithoutTheMouthTheR150BoresAxisIsTheFacesNormal)
{
  // The same views with the mouth's fit off: the axis is the face's normal, the bore's 15 deg tilt off, give or take
  // the view (the case the fit is there for exists).
  const Tally t = sweep("config/parts/boss_r150.yaml", 20, 1, false);
  EXPECT_GE(t.found, 15);
  EXPECT_EQ(t.within2, 0);
}

TEST(BossRendered, TheR50BoresAxisIsWithin2DegWhereItsMouthIsFound)
{
  // The R 50 face curves away from the wall plane within the window: fewer mouths are found (reported, docs/parts.md);
  // those found give the axis within 2 deg.
  const Tally t = sweep("config/parts/boss_r50.yaml", 40, 1, true);
  ASSERT_GE(t.found, 8);
  EXPECT_GE(t.within2, t.found - t.found / 20);
}
