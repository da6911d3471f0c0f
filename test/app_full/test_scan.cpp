// SPDX-License-Identifier: GPL-2.0-or-later
// docs/targets.md#scan-and-campaigns: the viewpoint scan over a reduced grid reproduces the geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <visp3/core/vpMath.h>

#include "Scan.h"

TEST(Scan, AReducedGridReproducesTheGeometry)
{
  const std::string text =
      "seed: 3\n"
      "scan: {d: [0.3, 0.6, 0.3], l: [0.0, 0.3, 0.3], theta: [0, 0, 1], phi: [0, 0, 1], trials: 5}\n"
      "camera: {type: d435}\n";
  const p2pvs::ScanConfig c = p2pvs::loadScanConfig(p2pvs::ConfigNode::loadString(text, "reduced-scan"));
  const std::vector<p2pvs::ScanRow> rows = p2pvs::runScan(c);
  ASSERT_EQ(rows.size(), 4u);
  int outOfView = 0;
  for (const p2pvs::ScanRow &r : rows) {
    // The geometry alone says whether the mouth is in the image: 0.3 m along x_h at 0.3 m is 45 deg off the axis,
    // beyond the D435's 43.5 deg half field of view.
    const bool expectedInView = !(r.v.d == 0.3 && r.v.l == 0.3);
    EXPECT_EQ(r.inView, expectedInView) << r.v.d << " " << r.v.l;
    if (!r.inView) {
      ++outOfView;
      EXPECT_EQ(r.found, 0) << "found a hole that is not in the image at d " << r.v.d << ", l " << r.v.l;
    }
    if (r.v.d == 0.6 && r.v.l == 0.0) {
      EXPECT_EQ(r.found, r.trials) << "frontal at 0.6 m";
    }
  }
  EXPECT_EQ(outOfView, 1);
}

TEST(Scan, TheGridHasThePapersHundredAndFortyFourViewpoints)
{
  const p2pvs::ScanConfig c = p2pvs::loadScanConfigFile("config/scan.yaml");
  const std::vector<p2pvs::Viewpoint> grid = p2pvs::scanGrid(c);
  EXPECT_EQ(grid.size(), 144u);
  EXPECT_DOUBLE_EQ(grid.front().d, 0.3);
  EXPECT_NEAR(grid.back().d, 1.2, 1e-12);
  EXPECT_NEAR(vpMath::deg(grid.back().phi), 10.0, 1e-9);
}

namespace
{

std::vector<p2pvs::ScanRow> reachScan(double wallX)
{
  const std::string text =
      "seed: 3\n"
      "scan: {d: [0.3, 0.6, 0.3], l: [0.0, 0.3, 0.3], theta: [0, 0, 1], phi: [0, 0, 1], trials: 1}\n"
      "poses: {wMh: [" +
      std::to_string(wallX) +
      ", 0, 0.6, -90, 0, -90]}\n"
      "reach: {robot: config/kr120r2500pro.yaml, cMt: [0, 0.15, 0, 0, 0, 0]}\n"
      "camera: {type: d435}\n";
  return p2pvs::runScan(p2pvs::loadScanConfig(p2pvs::ConfigNode::loadString(text, "reach-scan")));
}

} // namespace

TEST(Scan, TheKr120ReachesTheViewpointsOfItsExperimentButNotAWallBeyondItsArm)
{
  // The wall of the KR120 experiment, 2.4 m ahead and 0.6 m up: the wrist centre stays within about 1.9 m of the
  // shoulder (A2 at 0.35 m, 0.675 m), inside the 2.15 m of the upper arm and forearm (docs/kr120.md#kinematics).
  for (const p2pvs::ScanRow &r : reachScan(2.4)) {
    ASSERT_TRUE(r.reachable.has_value());
    EXPECT_TRUE(*r.reachable) << "d " << r.v.d << ", l " << r.v.l << ": " << r.reachNote;
  }
  // A wall 4 m ahead: the camera is at least 3.4 m out, the wrist centre beyond 2.15 m of the shoulder plus the
  // flange (0.215 m) and the camera's mount.
  for (const p2pvs::ScanRow &r : reachScan(4.0)) {
    ASSERT_TRUE(r.reachable.has_value());
    EXPECT_FALSE(*r.reachable) << "d " << r.v.d << ", l " << r.v.l;
    EXPECT_FALSE(r.reachNote.empty());
  }
}

TEST(Scan, WithoutAReachSectionNothingIsMarked)
{
  const std::string text =
      "scan: {d: [0.6, 0.6, 0.3], l: [0.0, 0.0, 0.3], theta: [0, 0, 1], phi: [0, 0, 1], trials: 1}\n";
  const p2pvs::ScanConfig c = p2pvs::loadScanConfig(p2pvs::ConfigNode::loadString(text, "plain-scan"));
  EXPECT_FALSE(c.reach.has_value());
  for (const p2pvs::ScanRow &r : p2pvs::runScan(c))
    EXPECT_FALSE(r.reachable.has_value());
}

TEST(BreakMap, TheCameraIsAimedAtTheMouthAtItsRangeAndViewAngle)
{
  const p2pvs::ScanConfig c = p2pvs::loadScanConfigFile("config/break_map.yaml");
  ASSERT_TRUE(c.breakMap.has_value());
  const std::vector<p2pvs::Viewpoint> grid = p2pvs::scanGrid(c);
  ASSERT_EQ(grid.size(), c.breakMap->range.values().size() * c.breakMap->viewAngle.values().size());
  size_t k = 0;
  for (double range : c.breakMap->range.values())
    for (double angle : c.breakMap->viewAngle.values()) {
      const vpHomogeneousMatrix cMh = p2pvs::holePoseFromViewpoint(grid.at(k++));
      // The mouth on the camera's optical axis, `range` ahead; the hole's axis `angle` from that line of sight.
      EXPECT_NEAR(cMh[0][3], 0.0, 1e-12);
      EXPECT_NEAR(cMh[1][3], 0.0, 1e-12);
      EXPECT_NEAR(cMh[2][3], range, 1e-12);
      EXPECT_NEAR(std::acos(cMh[2][2]), angle, 1e-9);
    }
}

TEST(BreakMap, EveryTrialIsCountedOnceAndTheVerdictFollowsTheBounds)
{
  const std::string text = "seed: 3\n"
                           "break_map: {range: [0.3, 0.6, 0.3], view_angle: [0, 40, 40], trials: 4}\n"
                           "camera: {type: d435}\n";
  const p2pvs::ScanConfig c = p2pvs::loadScanConfig(p2pvs::ConfigNode::loadString(text, "reduced-break-map"));
  const std::vector<p2pvs::ScanRow> rows = p2pvs::runScan(c);
  ASSERT_EQ(rows.size(), 4u);
  for (const p2pvs::ScanRow &r : rows) {
    int failed = 0;
    for (int f : r.failures)
      failed += f;
    EXPECT_EQ(r.returned + failed, r.trials);
    EXPECT_EQ(r.within + r.centreOff + r.axisOff, r.returned);
    EXPECT_EQ(p2pvs::breakMapCause(r).empty(), r.within >= 0.95 * r.trials);
  }
  // Frontal at 0.6 m the detector meets its targets (docs/targets.md#detector): the cell holds.
  const p2pvs::ScanRow &frontal = rows.at(2);
  EXPECT_NEAR(frontal.v.d, 0.6, 1e-12);
  EXPECT_EQ(frontal.within, frontal.trials);
  EXPECT_EQ(p2pvs::breakMapCause(frontal), "");
}

TEST(BreakMap, AConfigWithBothAScanAndABreakMapIsRefusedByKey)
{
  const std::string text = "scan: {trials: 1}\nbreak_map: {trials: 1}\ncamera: {type: d435}\n";
  try {
    p2pvs::loadScanConfig(p2pvs::ConfigNode::loadString(text, "both"));
    FAIL() << "accepted";
  } catch (const p2pvs::ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find("scan"), std::string::npos) << e.what();
  }
}

TEST(BreakMap, OnMatteEveryCellOfThePapersFig5RegionHolds)
{
  // Issue 24's acceptance: on the matte preset, with the break map's camera (fattening 1 px, flying pixels on a tenth
  // of the edge pixels, the 1/32 px disparity step, the incidence term), the detector holds wherever the paper found
  // the hole (Fig. 5: 30 < d < 120 cm, +-10 deg). Each trial is a rendered frame against the simulator's mouth and
  // axis; at 10 trials a cell holds with all 10 within 1 mm and 0.5 deg. On main before the flying-pixel rules
  // (17b61f0) 14 of these 27 cells held (docs/breakmap.md#issue-24s-acceptance-on-the-map).
  p2pvs::ScanConfig c = p2pvs::loadScanConfigFile("config/break_map_fig5.yaml");
  ASSERT_TRUE(c.breakMap.has_value());
  c.trials = 10;
  const std::vector<p2pvs::ScanRow> rows = p2pvs::runScan(c);
  ASSERT_EQ(rows.size(), 27u) << "0.4 to 1.2 m by 0.1, 0 to 10 deg by 5";
  int within = 0;
  for (const p2pvs::ScanRow &r : rows) {
    within += r.within;
    EXPECT_EQ(p2pvs::breakMapCause(r), "")
        << "range " << std::hypot(r.v.d, r.v.l) << " m, view angle " << std::atan2(r.v.l, r.v.d) * 180 / M_PI
        << " deg: " << r.within << " of " << r.trials << " within";
  }
  std::printf("matte, the paper's Fig. 5 region: %d of %zu trials within\n", within, rows.size() * 10);
}
