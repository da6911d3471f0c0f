// SPDX-License-Identifier: GPL-2.0-or-later
// A servo config is read whole, once, before anything runs: the same file serves `servo` and `campaign`, and a
// typo anywhere in it stops both at once with exit code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "support/CliRunner.h"

namespace fs = std::filesystem;

namespace
{

std::string readText(const fs::path &p)
{
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

//! A shipped config with one line replaced, written beside a copy of the robot file it names.
fs::path editedConfig(const fs::path &dir, const std::string &shipped, const std::string &pattern,
                      const std::string &replacement)
{
  const std::string text = readText(fs::path("config") / shipped);
  const std::string edited = std::regex_replace(text, std::regex(pattern), replacement);
  EXPECT_NE(edited, text) << pattern << " matched nothing in " << shipped;
  fs::copy_file("config/kr120r2500pro.yaml", dir / "kr120r2500pro.yaml", fs::copy_options::overwrite_existing);
  const fs::path out = dir / shipped;
  std::ofstream(out) << edited;
  return out;
}

} // namespace

TEST(CliConfig, ACampaignWithATypoUnderRobotExitsTwoBeforeAnyRun)
{
  const fs::path d = p2pvs::test::tempDir("test_cli_config", "robot_typo");
  const fs::path cfg = editedConfig(d, "paper_experiment_kr120.yaml", "(\n  config: kr120r2500pro.yaml)",
                                    "$1\n  servo_gainz: 3");
  const p2pvs::test::CliRun r =
      p2pvs::test::runP2pvs("campaign " + cfg.string() + " --runs 4 --threads 2 --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'robot.servo_gainz'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(cfg.string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out" / "runs.csv")) << "a run started";
}

TEST(CliConfig, ATypoInTheRobotFileStopsTheCampaignToo)
{
  const fs::path d = p2pvs::test::tempDir("test_cli_config", "robot_file_typo");
  const fs::path cfg = editedConfig(d, "paper_experiment_kr120.yaml", "duration: 40.0", "duration: 6.0");
  const std::string robot = readText(d / "kr120r2500pro.yaml");
  std::ofstream(d / "kr120r2500pro.yaml") << robot << "\nunknown_robot_key: 1\n";
  const p2pvs::test::CliRun r =
      p2pvs::test::runP2pvs("campaign " + cfg.string() + " --runs 2 --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'unknown_robot_key'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out" / "runs.csv"));
}

TEST(CliConfig, ServoAcceptsTheCampaignSectionThatCampaignReads)
{
  const fs::path d = p2pvs::test::tempDir("test_cli_config", "campaign_section");
  const fs::path cfg = editedConfig(d, "paper_experiment.yaml", "duration: 40.0",
                                    "duration: 5.0\ncampaign: {runs: 3, seed: 7, d: [0.5, 0.7]}");
  const p2pvs::test::CliRun servo =
      p2pvs::test::runP2pvs("servo " + cfg.string() + " --no-plots --out " + (d / "servo").string());
  EXPECT_EQ(servo.code, 0) << servo.output;
  EXPECT_TRUE(fs::exists(d / "servo" / "summary.json"));
  const p2pvs::test::CliRun campaign =
      p2pvs::test::runP2pvs("campaign " + cfg.string() + " --no-plots --out " + (d / "campaign").string());
  EXPECT_EQ(campaign.code, 0) << campaign.output;
  EXPECT_TRUE(fs::exists(d / "campaign" / "runs.csv"));
}

TEST(CliConfig, ACampaignRefusesTheKukaRsiRobotBeforeAnyRun)
{
  // One real controller answers on one port: side-by-side campaign runs cannot share it.
  const fs::path d = p2pvs::test::tempDir("test_cli_config", "campaign_rsi");
  const p2pvs::test::CliRun r = p2pvs::test::runP2pvs("campaign config/rsi/servo_rsi.yaml --runs 2 --out " +
                                                      (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'robot'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("kuka_rsi"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out" / "runs.csv")) << "a run started";
}

TEST(CliConfig, AnInsertionSectionWithTheKukaRsiRobotIsRefused)
{
  // The insertion phase simulates the contact with the wall; on a real cell the wall is real.
  const fs::path d = p2pvs::test::tempDir("test_cli_config", "insertion_rsi");
  const fs::path cfg = d / "servo_rsi_insertion.yaml";
  std::ofstream(cfg) << readText("config/rsi/servo_rsi.yaml") << "\ninsertion:\n  strategy: feed\n";
  const p2pvs::test::CliRun r = p2pvs::test::runP2pvs("servo " + cfg.string() + " --no-plots --out " +
                                                      (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'insertion'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(cfg.string()), std::string::npos) << r.output;
}
