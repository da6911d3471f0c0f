// SPDX-License-Identifier: GPL-2.0-or-later
// docs/targets.md#scan-and-campaigns: campaigns of seeded servo runs, sharded and merged, replayed alone.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Campaign.h>
#include <p2pvs/loop/PartPriors.h>

#include "CampaignIo.h"

namespace fs = std::filesystem;

namespace
{

struct CampaignSetup {
  p2pvs::RunSpec servo;
  p2pvs::CampaignSpec campaign;
};

CampaignSetup paperCampaign(double duration)
{
  const p2pvs::ServoConfigFile f = p2pvs::loadServoConfigFile("config/paper_experiment.yaml");
  CampaignSetup s{f.run, f.campaign};
  s.servo.duration = duration;
  return s;
}

void expectSameRow(const p2pvs::CampaignRow &a, const p2pvs::CampaignRow &b)
{
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.start.d, b.start.d);
  EXPECT_EQ(a.start.theta, b.start.theta);
  EXPECT_EQ(a.converged, b.converged);
  EXPECT_EQ(a.tConverged, b.tConverged);
  EXPECT_EQ(a.finalErrorMax, b.finalErrorMax);
  EXPECT_EQ(a.maxVNorm, b.maxVNorm);
}

} // namespace

TEST(Campaign, TwoHundredIdealRunsAllConvergeWithoutALimitViolation)
{
  const CampaignSetup s = paperCampaign(60.0); // the beta law needs up to about 45 s from the far corner of the region
  const std::vector<p2pvs::CampaignRow> rows = p2pvs::runCampaignRange(s.servo, s.campaign, 0, 200, 0);
  ASSERT_EQ(rows.size(), 200u);
  int converged = 0, violations = 0;
  for (const auto &r : rows) {
    converged += r.converged;
    violations += r.limitViolations;
    EXPECT_TRUE(r.converged) << "index " << r.index << ": " << r.status << ", final " << r.finalErrorMax;
    // Starts come from the paper's scan region.
    EXPECT_GE(r.start.d, 0.3);
    EXPECT_LE(r.start.d, 1.2);
    EXPECT_LE(std::fabs(r.start.theta), vpMath::rad(10) + 1e-12);
  }
  EXPECT_EQ(converged, 200);
  EXPECT_EQ(violations, 0);
  const nlohmann::json j = p2pvs::summarizeCampaign(rows, s.servo, s.campaign);
  EXPECT_EQ(j["success_rate"].get<double>(), 1.0);
  // Wilson's interval for 200/200 at 95%: its lower end is n / (n + z^2).
  EXPECT_NEAR(j["success_rate_ci95"][0].get<double>(), 200 / (200 + 1.959963984540054 * 1.959963984540054), 1e-12);
}

TEST(Campaign, TheSameSeedGivesTheSameRowInAFullRunAShardedRunAndAReplay)
{
  const CampaignSetup s = paperCampaign(20.0);
  const int runs = 10;
  const std::vector<p2pvs::CampaignRow> full = p2pvs::runCampaignRange(s.servo, s.campaign, 0, runs, 2);
  std::vector<p2pvs::CampaignRow> sharded;
  for (int k = 1; k <= 3; ++k) {
    const auto [first, last] = p2pvs::shardRange(runs, k, 3);
    for (const auto &r : p2pvs::runCampaignRange(s.servo, s.campaign, first, last, 1))
      sharded.push_back(r);
  }
  ASSERT_EQ(sharded.size(), full.size());
  for (int i = 0; i < runs; ++i)
    expectSameRow(full[i], sharded[i]);
  expectSameRow(full[7], p2pvs::runCampaignRun(s.servo, s.campaign, 7));
}

TEST(Campaign, RunsCsvRoundTripsAndShardsCoverEveryRunOnce)
{
  const CampaignSetup s = paperCampaign(10.0);
  const std::vector<p2pvs::CampaignRow> rows = p2pvs::runCampaignRange(s.servo, s.campaign, 3, 6, 1);
  const fs::path f = fs::temp_directory_path() / ("p2pvs_runs_" + std::to_string(getpid()) + ".csv");
  p2pvs::writeRunsCsv(f.string(), rows);
  const std::vector<p2pvs::CampaignRow> back = p2pvs::readRunsCsv(f.string());
  fs::remove(f);
  ASSERT_EQ(back.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].index, rows[i].index);
    EXPECT_NEAR(back[i].finalErrorMax, rows[i].finalErrorMax, 1e-12 * std::max(1.0, rows[i].finalErrorMax));
    EXPECT_NEAR(back[i].start.theta, rows[i].start.theta, 1e-12);
  }
  for (int runs : {1, 7, 100, 1001})
    for (int n : {1, 3, 8}) {
      int covered = 0, expectedFirst = 0;
      for (int k = 1; k <= n; ++k) {
        const auto [first, last] = p2pvs::shardRange(runs, k, n);
        EXPECT_EQ(first, expectedFirst);
        covered += last - first;
        expectedFirst = last;
      }
      EXPECT_EQ(covered, runs);
    }
  EXPECT_THROW(p2pvs::shardRange(10, 4, 3), std::invalid_argument);
}

// campaign.mount_error's columns (docs/calibration.md): last in runs.csv, read back with the rest.
TEST(Campaign, RunsCsvWithAMountErrorRoundTrips)
{
  p2pvs::CampaignSpec spec;
  EXPECT_EQ(p2pvs::runsCsvHeader(spec), p2pvs::kRunsCsvHeader);
  spec.mountError.translation = 1e-3;
  EXPECT_EQ(p2pvs::runsCsvHeader(spec), std::string(p2pvs::kRunsCsvHeader) + "," + p2pvs::kMountErrorColumns);
  p2pvs::CampaignRow row;
  row.index = 4;
  row.status = "ok";
  row.finalLateralMm = 6.25;
  row.finalAxisDeg = 0.5;
  p2pvs::MountErrorDraw m;
  m.cbMc = vpHomogeneousMatrix(vpTranslationVector(1e-3, -2e-3, 0.5e-3), vpThetaUVector(0.01, -0.005, 0.002));
  m.expectedLateral = 6.2e-3;
  m.expectedAxis = vpMath::rad(0.49);
  row.mount = m;
  const fs::path f = fs::temp_directory_path() / ("p2pvs_mount_runs_" + std::to_string(getpid()) + ".csv");
  p2pvs::writeRunsCsv(f.string(), {row});
  const std::vector<p2pvs::CampaignRow> back = p2pvs::readRunsCsv(f.string());
  fs::remove(f);
  ASSERT_EQ(back.size(), 1u);
  ASSERT_TRUE(back[0].mount);
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      EXPECT_NEAR(back[0].mount->cbMc[i][j], m.cbMc[i][j], 1e-12);
  EXPECT_NEAR(back[0].mount->expectedLateral, m.expectedLateral, 1e-14);
  EXPECT_NEAR(back[0].mount->expectedAxis, m.expectedAxis, 1e-14);
  EXPECT_DOUBLE_EQ(back[0].finalLateralMm, 6.25);
  EXPECT_DOUBLE_EQ(back[0].finalAxisDeg, 0.5);
}

// campaign.fixture_error_mm/_deg (docs/parts.md): each run's drawn error of the part's believed pose and the hole the
// tool ended on, by the truth, last in runs.csv and read back.
TEST(Campaign, RunsCsvWithAFixtureErrorCarriesTheDrawnErrorAndTheHoleAlignedWith)
{
  p2pvs::CampaignSpec spec;
  spec.fixtureErrorTranslation = 0.01;
  EXPECT_EQ(p2pvs::runsCsvHeader(spec), std::string(p2pvs::kRunsCsvHeader) + "," + p2pvs::kFixtureErrorColumns);
  spec.mountError.translation = 1e-3;
  EXPECT_EQ(p2pvs::runsCsvHeader(spec),
            std::string(p2pvs::kRunsCsvHeader) + "," + p2pvs::kMountErrorColumns + "," + p2pvs::kFixtureErrorColumns);
  p2pvs::CampaignRow row;
  row.index = 2;
  row.status = "ok";
  row.finalLateralMm = 0.04;
  row.finalAxisDeg = 0.01;
  row.fixtureError = vpHomogeneousMatrix(vpTranslationVector(8e-3, -3e-3, 1e-3), vpThetaUVector(0.02, -0.01, 0.05));
  row.alignedHoleName = "bolt2";
  row.alignedHoleDistanceMm = 0.04;
  row.wrongHole = true;
  const fs::path f = fs::temp_directory_path() / ("p2pvs_fixture_runs_" + std::to_string(getpid()) + ".csv");
  p2pvs::writeRunsCsv(f.string(), {row});
  const std::vector<p2pvs::CampaignRow> back = p2pvs::readRunsCsv(f.string());
  fs::remove(f);
  ASSERT_EQ(back.size(), 1u);
  ASSERT_TRUE(back[0].fixtureError);
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      EXPECT_NEAR((*back[0].fixtureError)[i][j], (*row.fixtureError)[i][j], 1e-12);
  EXPECT_EQ(back[0].alignedHoleName, "bolt2");
  EXPECT_TRUE(back[0].wrongHole);
  EXPECT_DOUBLE_EQ(back[0].finalLateralMm, 0.04);
}

// A run of the flange's campaign: the error the run drew is the one recorded, and by the simulator's truth the tool
// ends on the target, bolt1; a tool on another bolt's axis would be counted as that bolt.
TEST(Campaign, AFlangeRunRecordsItsFixtureErrorAndTheHoleTheToolEndedOn)
{
  const p2pvs::ServoConfigFile f = p2pvs::loadServoConfigFile("config/parts/flange_servo.yaml");
  ASSERT_TRUE(f.run.scene.part);
  ASSERT_GT(f.campaign.fixtureErrorTranslation, 0);
  const p2pvs::CampaignRow row = p2pvs::runCampaignRun(f.run, f.campaign, 0);
  ASSERT_TRUE(row.fixtureError);
  const vpHomogeneousMatrix drawn = p2pvs::drawFixtureError(f.campaign, 0);
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      EXPECT_DOUBLE_EQ((*row.fixtureError)[i][j], drawn[i][j]);
  EXPECT_GT(drawn.getTranslationVector().frobeniusNorm(), 1e-3); // the part is believed off: the priors are at work
  EXPECT_EQ(row.alignedHoleName, "bolt1");
  EXPECT_FALSE(row.wrongHole);
  EXPECT_TRUE(row.converged) << row.status << ", final max|e| " << row.finalErrorMax;
  // The classification itself: a tool whose axis runs through bolt2's mouth, 0.4 m out along it, is on bolt2.
  const p2pvs::Part &part = *f.run.scene.part;
  std::size_t bolt2 = 0;
  while (part.holes[bolt2].name != "bolt2")
    ++bolt2;
  const vpHomogeneousMatrix wMt = part.wMh(bolt2) * vpHomogeneousMatrix(0.0003, 0, -0.4, 0, 0, 0);
  double across = 0;
  EXPECT_EQ(p2pvs::declaredHoleNearestAxis(f.run.scene, wMt, &across), bolt2);
  EXPECT_NEAR(across, 3e-4, 1e-9);
  EXPECT_NE(p2pvs::declaredTarget(f.run.scene, f.run.wMh), bolt2);
}
