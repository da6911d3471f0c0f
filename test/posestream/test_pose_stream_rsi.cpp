// SPDX-License-Identifier: GPL-2.0-or-later
// Three processes on loopback: `p2pvs rsi-controller` (the true robot, which also streams its true TCP),
// posestream_truth_sender (a localiser: cMh from that truth, Gaussian noise, one second lost) and `p2pvs servo` with
// the shipped cell config, config/rsi/servo_rsi_pose_stream.yaml (robot kuka_rsi, camera pose_stream), its addresses
// moved to loopback. Behind the controller the kinematic tool or the Simbody KR120. Converges; while no message
// comes the corrections ramp to zero and the robot rests; the servo resumes when the stream does; the controller's
// true final pose is aligned with the hole within bounds drawn from the localiser's noise.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "rsi/TwoProcess.h"

namespace p2pvs::test
{
namespace
{

//! log.csv as columns by name.
std::map<std::string, std::vector<double>> readCsv(const fs::path &path)
{
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string f;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!std::getline(fields, f, ','))
        f.clear();
      columns[names[i]].push_back(f.empty() ? NAN : std::stod(f));
    }
  }
  return columns;
}

//! One run of the three processes.
struct StreamSetup {
  std::string name;
  std::string controllerConfig; //!< config/rsi/controller.yaml (kinematic) or controller_kr120.yaml
  double duration = 16, startDelay = 0.5;
  double gapFrom = 3, gapLength = 1;     //!< s after the first truth message: the localiser's messages lost
  double sigmaMm = 0.1, sigmaDeg = 0.02; //!< the localiser's noise per axis
};

void runAndCheck(const StreamSetup &s)
{
  const fs::path dir = fs::temp_directory_path() / ("p2pvs_stream_rsi_" + s.name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::uint16_t> ports;
  while (ports.size() < 4) {
    const std::uint16_t p = freeUdpPort();
    if (std::find(ports.begin(), ports.end(), p) == ports.end())
      ports.push_back(p);
  }
  const std::uint16_t servoPort = ports[0], controllerPort = ports[1], streamPort = ports[2], truthPort = ports[3];

  YAML::Node controller = YAML::LoadFile(s.controllerConfig);
  const fs::path scenario =
      fs::absolute(fs::path(s.controllerConfig).parent_path() / controller["scenario"].as<std::string>())
          .lexically_normal();
  controller["scenario"] = scenario.string();
  controller["duration"] = s.duration + 10;
  controller["sensor"]["port"] = static_cast<int>(servoPort);
  controller["listen"]["port"] = static_cast<int>(controllerPort);
  // As in test_rsi_two_process: SCHED_FIFO where permitted, and RSI's Timeout 4 s, since a stall of this loaded
  // machine is not the fault under test here (the stream's gap is).
  controller["fifo_priority"] = 20;
  controller["timeout"] = 1000;
  writeYaml(controller, dir / "controller.yaml");

  // The cell config as shipped, on loopback; its poses the scenario's, so that the localiser's camera (the
  // scenario's cMt) is the servo's and the servo's own truth columns look at the controller's hole.
  YAML::Node servo = YAML::LoadFile("config/rsi/servo_rsi_pose_stream.yaml");
  servo["duration"] = s.duration;
  servo["start_delay"] = s.startDelay;
  servo["tolerance"] = 0.001; // 1 mm on max|e|: the stream's noise is 0.1 mm
  YAML::Node saturation;
  saturation["type"] = "acceleration"; // converges in about 9 s
  servo["servo"]["saturation"] = saturation;
  servo["poses"] = YAML::LoadFile(scenario.string())["poses"];
  servo["robot"]["listen"]["host"] = "127.0.0.1";
  servo["robot"]["listen"]["port"] = static_cast<int>(servoPort);
  servo["robot"]["controller"]["host"] = "127.0.0.1";
  servo["robot"]["controller"]["port"] = static_cast<int>(controllerPort);
  servo["robot"]["first_telegram_timeout"] = 30.0;
  servo["robot"]["period_tolerance"] = 2.0;
  servo["robot"]["link_lost_after"] = 1.0;
  servo["camera"]["bind"] = "127.0.0.1";
  servo["camera"]["port"] = static_cast<int>(streamPort);
  servo["camera"]["sender"] = "127.0.0.1";
  writeYaml(servo, dir / "servo.yaml");

  ChildProcess servoProcess(
      {P2PVS_EXE, "servo", (dir / "servo.yaml").string(), "--out", (dir / "servo").string(), "--no-plots"},
      dir / "servo.log");
  ASSERT_TRUE(waitUntilBound(servoPort, 60, servoProcess)) << readText(dir / "servo.log");
  ChildProcess senderProcess({TRUTH_SENDER_EXE, "--scenario", scenario.string(), "--truth-port",
                              std::to_string(truthPort), "--to", "127.0.0.1:" + std::to_string(streamPort),
                              "--gap-from", std::to_string(s.gapFrom), "--gap-length", std::to_string(s.gapLength),
                              "--sigma-mm", std::to_string(s.sigmaMm), "--sigma-deg", std::to_string(s.sigmaDeg)},
                             dir / "sender.log");
  ASSERT_TRUE(waitUntilBound(truthPort, 60, senderProcess)) << readText(dir / "sender.log");
  ChildProcess controllerProcess({P2PVS_EXE, "rsi-controller", (dir / "controller.yaml").string(), "--out",
                                  (dir / "controller").string(), "--truth", "127.0.0.1:" + std::to_string(truthPort)},
                                 dir / "controller.log");
  const int servoCode = servoProcess.wait(s.duration + 60);
  const int controllerCode = controllerProcess.wait(30);
  const int senderCode = senderProcess.wait(30);
  std::cout << "servo (exit " << servoCode << "):\n"
            << readText(dir / "servo.log") << "controller (exit " << controllerCode << "):\n"
            << readText(dir / "controller.log") << "sender (exit " << senderCode << "):\n"
            << readText(dir / "sender.log");
  EXPECT_EQ(servoCode, 0);
  EXPECT_EQ(controllerCode, 0);
  EXPECT_EQ(senderCode, 0);

  const nlohmann::json summary = readJson(dir / "servo" / "summary.json");
  const nlohmann::json ctl = readJson(dir / "controller" / "controller.json");
  ASSERT_TRUE(summary.is_object());
  ASSERT_TRUE(ctl.is_object());
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_TRUE(summary["converged"].get<bool>()) << summary.dump(2);
  std::cout << s.name << ": converged to 1 mm " << summary["t_converged"] << " s after the start" << std::endl;

  // The truth is the controller's: its final TCP against the hole. At rest the servo has put the measured hole at
  // the goal, so the true error is the localiser's noise as the loop averaged it: the measured hole origin's x, y
  // (lateral, a Rayleigh of sigmaMm) and z (depth), and its axis, tilted by the noise of b and c (a Rayleigh of
  // sigmaDeg). The bounds are four sigmas of one message's noise (a tail of e^-8 for the Rayleighs), crediting
  // the loop's averaging over many messages with nothing.
  const nlohmann::json &a = ctl["alignment"];
  std::cout << s.name << ": true final alignment " << a.dump() << std::endl;
  EXPECT_EQ(ctl["plant"], s.controllerConfig.find("kr120") != std::string::npos ? "kr120" : "kinematic");
  EXPECT_LE(a["lateral_mm"].get<double>(), 4 * s.sigmaMm) << a.dump();
  EXPECT_LE(a["depth_mm"].get<double>(), 4 * s.sigmaMm) << a.dump();
  EXPECT_LE(a["axis_deg"].get<double>(), 4 * s.sigmaDeg) << a.dump();
  EXPECT_TRUE(ctl["ipoc_all_right"].get<bool>());
  const double tau = servo["servo"]["tau"].as<double>();
  EXPECT_LE(ctl["max_step_translation_mm"].get<double>(), servo["servo"]["v_max"].as<double>() * tau * 1000);
  EXPECT_LE(ctl["max_step_rotation_deg"].get<double>(), servo["servo"]["w_max"].as<double>() * tau);
  const nlohmann::json &stream = summary["pose_stream"];
  EXPECT_GT(stream["accepted"].get<double>(), 300);
  EXPECT_EQ(stream["wrong_sender"].get<double>() + stream["malformed"].get<double>() +
                stream["oversized"].get<double>() + stream["out_of_order"].get<double>(),
            0);
  EXPECT_GE(stream["seq_gaps"].get<double>(), 25); // the lost second, at 30 Hz

  // The gap, from the servo's log: the longest run of servo cycles without a usable measurement.
  auto log = readCsv(dir / "servo" / "log.csv");
  const std::vector<double> &t = log["t"], &active = log["servo_active"], &detected = log["detected"];
  const std::vector<double> &v = log["v_norm"], &w = log["w_norm"];
  ASSERT_GT(t.size(), 1000u);
  std::size_t bestFrom = 0, bestLength = 0;
  for (std::size_t i = 0, from = 0; i < t.size(); ++i) {
    if (active[i] == 0 || detected[i] == 1) {
      from = i + 1;
      continue;
    }
    if (i + 1 - from > bestLength) {
      bestLength = i + 1 - from;
      bestFrom = from;
    }
  }
  const double gapSeconds = bestLength * tau;
  std::cout << s.name << ": gap seen by the servo: " << gapSeconds << " s from t = " << t[bestFrom] << " s"
            << std::endl;
  ASSERT_GT(gapSeconds, 0.5);
  EXPECT_LT(gapSeconds, s.gapLength + 0.3);
  ASSERT_GT(bestFrom, 0u);
  EXPECT_GT(v[bestFrom - 1], 0.005) << "the gap should come while the tool moves";
  const double stopTime = servo["measurement"]["stop_time"].as<double>();
  for (std::size_t i = bestFrom; i < bestFrom + bestLength; ++i) {
    EXPECT_LE(v[i], v[i - 1] + 1e-9) << "at t = " << t[i];
    EXPECT_LE(w[i], w[i - 1] + 1e-9) << "at t = " << t[i];
    if (t[i] - t[bestFrom] >= stopTime + tau) {
      EXPECT_EQ(v[i], 0) << "at t = " << t[i];
      EXPECT_EQ(w[i], 0) << "at t = " << t[i];
      // The RKorr sent: zero while the robot rests.
      for (const char *k : {"rk_x", "rk_y", "rk_z", "rk_a", "rk_b", "rk_c"}) {
        ASSERT_EQ(log.count(k), 1u) << k;
        EXPECT_EQ(log[k][i], 0) << k << " at t = " << t[i];
      }
    }
  }
  // Resumed: measured and moving again after the gap.
  ASSERT_LT(bestFrom + bestLength + 50, t.size());
  EXPECT_EQ(detected[bestFrom + bestLength], 1);
  double vAfter = 0;
  for (std::size_t i = bestFrom + bestLength; i < bestFrom + bestLength + 50; ++i)
    vAfter = std::max(vAfter, v[i]);
  EXPECT_GT(vAfter, 0.001);
}

} // namespace

TEST(PoseStreamRsi, NoisyStreamFromTheControllersTruthConvergesStopsOnTheGapAndResumes)
{
  StreamSetup s;
  s.name = "kinematic";
  s.controllerConfig = "config/rsi/controller.yaml";
  runAndCheck(s);
}

TEST(PoseStreamRsi, Kr120BehindTheControllerConvergesStopsOnTheGapAndResumes)
{
  StreamSetup s;
  s.name = "kr120";
  s.controllerConfig = "config/rsi/controller_kr120.yaml";
  runAndCheck(s);
}

} // namespace p2pvs::test
