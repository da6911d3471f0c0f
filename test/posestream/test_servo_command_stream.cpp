// SPDX-License-Identifier: GPL-2.0-or-later
// `p2pvs servo` with camera pose_stream and no localiser: the run ends `lost` after the measurement timeout, and
// summary.json and log.csv count what the stream received (here only a stranger's datagrams).
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ServoCommand.h"
#include <p2pvs/rsi/UdpSocket.h>

using namespace p2pvs;

TEST(ServoCommandStream, NoLocaliserEndsLostAndTheSummaryCountsTheStrangers)
{
  std::uint16_t port = 0;
  {
    rsi::UdpSocket probe;
    std::string error;
    ASSERT_TRUE(probe.bind({"127.0.0.1", 0}, error)) << error;
    port = probe.localPort();
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "p2pvs_test_servo_stream";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ifstream in("config/paper_experiment.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::size_t at = text.find("\ncamera: ideal");
  ASSERT_NE(at, std::string::npos);
  // The localiser is said to be 127.0.0.2: the datagrams sent below from 127.0.0.1 are a stranger's.
  text = text.substr(0, at + 1) + "camera: {type: pose_stream, bind: 127.0.0.1, port: " + std::to_string(port) +
         ", sender: 127.0.0.2}\n";
  for (const auto &[key, value] : {std::pair<std::string, std::string>{"duration: 40.0", "duration: 4.0"},
                                   {"start_delay: 4.0", "start_delay: 0.5"},
                                   {"timeout: 5.0", "timeout: 1.0"}}) {
    const std::size_t k = text.find(key);
    ASSERT_NE(k, std::string::npos) << key;
    text.replace(k, key.size(), value);
  }
  const std::string config = (dir / "stream.yaml").string();
  std::ofstream(config) << text;

  std::atomic<bool> stop{false};
  std::thread stranger([&]() {
    rsi::UdpSocket s;
    std::string error;
    if (!s.bind({"127.0.0.1", 0}, error))
      return;
    sockaddr_in to;
    rsi::makeSocketAddress({"127.0.0.1", port}, to);
    const std::string m = R"({"t":1,"seq":0,"found":true,"x":0,"y":150,"z":600,"a":0,"b":0,"c":0})";
    while (!stop) {
      s.sendTo(to, m.data(), m.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  CLI::App app;
  addServoCommand(app);
  std::vector<std::string> args = {"p2pvs", "servo", config, "--out", (dir / "out").string(), "--no-plots"};
  std::vector<const char *> argv;
  for (const std::string &a : args)
    argv.push_back(a.c_str());
  int code = -1;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::RuntimeError &e) {
    code = e.get_exit_code();
  }
  stop = true;
  stranger.join();
  EXPECT_EQ(code, 0);

  std::ifstream summaryFile(dir / "out" / "summary.json");
  nlohmann::json summary;
  summaryFile >> summary;
  EXPECT_EQ(summary["status"], "lost");
  EXPECT_EQ(summary["camera"], "pose_stream");
  const nlohmann::json &stream = summary["pose_stream"];
  EXPECT_GT(stream["wrong_sender"].get<double>(), 0);
  EXPECT_EQ(stream["wrong_sender"], stream["datagrams"]);
  EXPECT_EQ(stream["accepted"].get<double>(), 0);
  // Lost 1 s after the servo started at 0.5 s: about 1.5 s of wall time at 4 ms per cycle.
  EXPECT_NEAR(summary["cycles"].get<double>() * 0.004, 1.5, 0.05);

  std::ifstream logFile(dir / "out" / "log.csv");
  std::string header;
  std::getline(logFile, header);
  EXPECT_NE(header.find(",stream_seq,stream_accepted,stream_refused"), std::string::npos) << header;
}
