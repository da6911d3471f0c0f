// SPDX-License-Identifier: GPL-2.0-or-later
// The p2pvs command line as a user runs it: exit codes, messages, files.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/CliRunner.h"

namespace fs = std::filesystem;

namespace
{

using p2pvs::test::CliRun;
using p2pvs::test::runP2pvs;

fs::path tempDir(const std::string &name)
{
  return p2pvs::test::tempDir("test_cli", name);
}

} // namespace

TEST(Cli, HelpListsTheCommandsAndTheirOptions)
{
  const CliRun top = runP2pvs("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.output.find("servo"), std::string::npos) << top.output;
  const CliRun servo = runP2pvs("servo --help");
  EXPECT_EQ(servo.code, 0);
  for (const char *opt : {"--out", "--no-plots", "config"})
    EXPECT_NE(servo.output.find(opt), std::string::npos) << servo.output;
}

TEST(Cli, ABrokenConfigExitsNonZeroNamingTheFileAndTheKey)
{
  const fs::path d = tempDir("broken");
  const fs::path cfg = d / "bad.yaml";
  std::ofstream(cfg) << "servo: {tau: -1}\nposes: {initial_cMh: [0, 0, 1, 0, 0, 0], desired_cMh: [0, 0, 1, 0, 0, 0]}\n";
  const CliRun r = runP2pvs("servo " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(cfg.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'servo.tau'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out" / "log.csv"));
}

TEST(Cli, AMissingConfigOrAMissingOptionIsAUsageError)
{
  EXPECT_NE(runP2pvs("servo no_such.yaml --out /tmp/x").code, 0);
  EXPECT_NE(runP2pvs("servo config/paper_experiment.yaml").code, 0);
  EXPECT_NE(runP2pvs("").code, 0);
}

TEST(Cli, ServoWritesTheLogTheSummaryAndThePlots)
{
  const fs::path d = tempDir("servo");
  const CliRun r = runP2pvs("servo config/paper_experiment.yaml --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char *f : {"log.csv", "summary.json", "errors.png", "translations.png", "rotations.png", "speeds.png"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  std::ifstream log(d / "log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("t,e11,e12,e21,e22,e13,x,y,z,a,b,c,v_norm,w_norm,detected", 0), 0u) << header;
  size_t rows = 0;
  for (std::string line; std::getline(log, line);)
    ++rows;
  EXPECT_EQ(rows, 10001u); // 40 s at 4 ms, both ends included
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(d / "summary.json"));
  for (const char *k : {"converged", "t_converged", "tolerance", "final_error_max", "max_v_norm", "max_w_norm"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_TRUE(s["converged"].get<bool>());
  fs::remove_all(d);
}

TEST(Cli, CampaignShardsMergeIntoTheFullCampaign)
{
  const fs::path d = tempDir("campaign");
  const fs::path cfg = d / "c.yaml";
  {
    std::ifstream in("config/paper_experiment.yaml");
    std::ofstream out(cfg);
    out << in.rdbuf() << "\ncampaign: {runs: 6, seed: 77}\n";
  }
  const std::string base = "campaign " + cfg.string() + " --no-plots --threads 1 ";
  ASSERT_EQ(runP2pvs(base + "--out " + (d / "full").string()).code, 0);
  ASSERT_EQ(runP2pvs(base + "--shard 1/2 --out " + (d / "s1").string()).code, 0);
  ASSERT_EQ(runP2pvs(base + "--shard 2/2 --out " + (d / "s2").string()).code, 0);
  const CliRun m = runP2pvs("merge " + cfg.string() + " " + (d / "s1").string() + " " + (d / "s2").string() +
                            " --no-plots --out " + (d / "merged").string());
  ASSERT_EQ(m.code, 0) << m.output;
  auto slurp = [](const fs::path &p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp(d / "full" / "runs.csv"), slurp(d / "merged" / "runs.csv"));
  // The same shard twice is refused.
  EXPECT_NE(runP2pvs("merge " + cfg.string() + " " + (d / "s1").string() + " " + (d / "s1").string() + " --out " +
                     (d / "bad").string())
                .code,
            0);
  EXPECT_NE(runP2pvs(base + "--shard 3/2 --out " + (d / "x").string()).code, 0);
  fs::remove_all(d);
}
