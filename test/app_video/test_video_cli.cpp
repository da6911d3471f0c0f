// SPDX-License-Identifier: GPL-2.0-or-later
// `p2pvs servo --video` as a user runs it, checked with ffprobe.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/CliRunner.h"
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{

using p2pvs::test::CliRun;

CliRun run(const std::string &cmd)
{
  return p2pvs::test::runCommand(cmd);
}

fs::path tempDir(const std::string &name)
{
  return p2pvs::test::tempDir("test_video", name);
}

std::string readFile(const fs::path &p)
{
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The paper's config with some lines swapped, written into dir.
fs::path configWith(const fs::path &dir, const std::string &source,
                    const std::vector<std::pair<std::string, std::string>> &edits)
{
  std::string text = readFile(source);
  for (const auto &e : edits) {
    const auto at = text.find(e.first);
    EXPECT_NE(at, std::string::npos) << e.first;
    if (at != std::string::npos)
      text.replace(at, e.first.size(), e.second);
  }
  const fs::path p = dir / "config.yaml";
  std::ofstream(p) << text;
  return p;
}

struct Probe {
  std::string codec;
  int width = 0, height = 0;
  double duration = 0;
};

Probe ffprobe(const fs::path &video)
{
  const CliRun r = run(std::string(FFPROBE_EXE) +
                       " -v error -select_streams v:0 -show_entries stream=codec_name,width,height "
                       "-show_entries format=duration -of json " +
                       video.string());
  EXPECT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  Probe p;
  p.codec = j["streams"][0]["codec_name"].get<std::string>();
  p.width = j["streams"][0]["width"].get<int>();
  p.height = j["streams"][0]["height"].get<int>();
  p.duration = std::stod(j["format"]["duration"].get<std::string>());
  return p;
}

} // namespace

TEST(VideoCli, TheKr120RunGivesAnH264OfTheSimulatedDuration)
{
  const fs::path d = tempDir("kr120");
  const fs::path robotFile = fs::absolute("config/kr120r2500pro.yaml");
  const fs::path cfg = configWith(d, "config/paper_experiment_kr120.yaml",
                                  {{"duration: 40.0", "duration: 3.0"},
                                   {"start_delay: 4.0", "start_delay: 1.0"},
                                   {"config: kr120r2500pro.yaml", "config: " + robotFile.string()}});
  const CliRun r = run(std::string(P2PVS_EXE) + " servo " + cfg.string() + " --out " + d.string() +
                       " --no-plots --video run.mp4 --video-size 480x270");
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(fs::exists(d / "run.mp4")) << "a relative --video goes into --out\n" << r.output;
  EXPECT_NE(r.output.find("encode"), std::string::npos) << r.output;
  const Probe p = ffprobe(d / "run.mp4");
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.width, 480);
  EXPECT_EQ(p.height, 270);
  EXPECT_NEAR(p.duration, 3.0, 1.0 / 30) << r.output;
  fs::remove_all(d);
}

TEST(VideoCli, ALongCycleStillGives30FramesPerSimulatedSecond)
{
  // tau = 0.1 s: each cycle stands for three frames.
  const fs::path d = tempDir("tau");
  const fs::path cfg = configWith(
      d, "config/paper_experiment.yaml",
      {{"duration: 40.0", "duration: 2.0"}, {"start_delay: 4.0", "start_delay: 0.5"}, {"tau: 0.004 ", "tau: 0.1   "}});
  const fs::path video = d / "sub" / "long_tau.mp4";
  const CliRun r = run(std::string(P2PVS_EXE) + " servo " + cfg.string() + " --out " + d.string() +
                       " --no-plots --video " + video.string() + " --video-size 320x180");
  ASSERT_EQ(r.code, 0) << r.output;
  const Probe p = ffprobe(video);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 180);
  EXPECT_NEAR(p.duration, 2.0, 1.0 / 30) << r.output;
  fs::remove_all(d);
}

TEST(VideoCli, AnOddFrameSizeIsRefusedBeforeTheRun)
{
  const fs::path d = tempDir("odd");
  const CliRun r = run(std::string(P2PVS_EXE) + " servo config/paper_experiment.yaml --out " + d.string() +
                       " --no-plots --video v.mp4 --video-size 481x270");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("--video-size"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "log.csv"));
  fs::remove_all(d);
}
