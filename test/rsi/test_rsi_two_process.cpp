// SPDX-License-Identifier: GPL-2.0-or-later
// `p2pvs servo` with robot kuka_rsi against `p2pvs rsi-controller`, two processes on loopback: the paper's experiment
// over RSI, then the link's faults. The truth is the controller's: its final TCP against the hole, its check of
// every reply's IPOC, the largest RKorr it applied. Late replies depend on the machine's load: printed, not asserted.
#include <arpa/inet.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>

#include "TwoProcess.h"

namespace p2pvs::test
{
namespace
{

struct TwoProcessSetup {
  std::string name;
  std::string servoConfig = "config/rsi/servo_rsi.yaml";
  std::string controllerConfig = "config/rsi/controller.yaml";
  double duration = 15;    //!< s of the servo's run
  double startDelay = 0.5; //!< s
  std::function<void(YAML::Node &)> editServo;
  std::function<void(YAML::Node &)> editController;
  //! Runs while both processes do, with the servo's port and the controller's.
  std::function<void(std::uint16_t, std::uint16_t)> during;
  std::size_t interruptAfterRows = 0; //!< SIGINT to the servo once its log.csv has this many rows (0: none)
};

struct Outcome {
  int servoCode = -1, controllerCode = -1;
  nlohmann::json summary, controller;
  fs::path dir;
  double vStepMm = 0, wStepDeg = 0; //!< v_max tau and w_max tau of the servo config
};

TwoProcessSetup named(const std::string &name)
{
  TwoProcessSetup s;
  s.name = name;
  return s;
}

//! The paper's poses with the acceleration policy (config/acceleration_policy.yaml): converged in about 8.4 s.
void accelerationPolicy(YAML::Node &servo)
{
  YAML::Node saturation;
  saturation["type"] = "acceleration";
  servo["servo"]["saturation"] = saturation;
}

Outcome runBoth(const TwoProcessSetup &s)
{
  Outcome o;
  o.dir = fs::temp_directory_path() / ("p2pvs_rsi2p_" + s.name + "_" + std::to_string(getpid()));
  fs::remove_all(o.dir);
  fs::create_directories(o.dir);
  const std::uint16_t servoPort = freeUdpPort();
  std::uint16_t controllerPort = freeUdpPort();
  while (controllerPort == servoPort)
    controllerPort = freeUdpPort();

  YAML::Node servo = YAML::LoadFile(s.servoConfig);
  // The arm's robot file is named relative to the config's folder: absolute in the copy.
  if (servo["robot"]["arm"])
    servo["robot"]["arm"] =
        fs::absolute(fs::path(s.servoConfig).parent_path() / servo["robot"]["arm"].as<std::string>())
            .lexically_normal()
            .string();
  servo["duration"] = s.duration;
  servo["start_delay"] = s.startDelay;
  servo["robot"]["listen"]["host"] = "127.0.0.1";
  servo["robot"]["listen"]["port"] = static_cast<int>(servoPort);
  servo["robot"]["controller"]["port"] = static_cast<int>(controllerPort);
  servo["robot"]["first_telegram_timeout"] = 30.0;
  // The test machine is shared with compilers: SCHED_FIFO where permitted keeps both clocks near 4 ms (where it is
  // not, both say so and run on the normal scheduler); the period check is widened for that case.
  servo["robot"]["fifo_priority"] = 20;
  servo["robot"]["period_tolerance"] = 2.0;
  // This machine stalls a process for 0.1 s now and then (seen in the link statistics: runs of late cycles, the
  // period's max): where a stall is not the fault under test, the link is given a second and RSI's Timeout 1000
  // late cycles (counted over the whole run, as the controller counts them).
  servo["robot"]["link_lost_after"] = 1.0;
  if (s.editServo)
    s.editServo(servo);
  const double tau = servo["servo"]["tau"].as<double>();
  o.vStepMm = servo["servo"]["v_max"].as<double>() * tau * 1000;
  o.wStepDeg = servo["servo"]["w_max"].as<double>() * tau;
  writeYaml(servo, o.dir / "servo.yaml");

  YAML::Node controller = YAML::LoadFile(s.controllerConfig);
  const fs::path scenario =
      fs::absolute(fs::path(s.controllerConfig).parent_path() / controller["scenario"].as<std::string>());
  controller["scenario"] = scenario.lexically_normal().string();
  controller["duration"] = s.duration + 10;
  controller["sensor"]["port"] = static_cast<int>(servoPort);
  controller["listen"]["port"] = static_cast<int>(controllerPort);
  controller["fifo_priority"] = 20;
  controller["timeout"] = 1000;
  if (s.editController)
    s.editController(controller);
  writeYaml(controller, o.dir / "controller.yaml");

  ChildProcess servoProcess(
      {P2PVS_EXE, "servo", (o.dir / "servo.yaml").string(), "--out", (o.dir / "servo").string(), "--no-plots"},
      o.dir / "servo.log");
  EXPECT_TRUE(servoProcess.started());
  // RSI_ON needs the sensor listening: the controller starts once the servo holds its port.
  if (!waitUntilBound(servoPort, 60, servoProcess)) {
    ADD_FAILURE() << "the servo never listened:\n" << readText(o.dir / "servo.log");
    return o;
  }
  ChildProcess controllerProcess(
      {P2PVS_EXE, "rsi-controller", (o.dir / "controller.yaml").string(), "--out", (o.dir / "controller").string()},
      o.dir / "controller.log");
  if (s.during)
    s.during(servoPort, controllerPort);
  if (s.interruptAfterRows > 0) {
    // Once the loop runs: a Ctrl-C before the first telegram only ends the wait for the controller.
    const auto rows = [&]() {
      const std::string text = readText(o.dir / "servo" / "log.csv");
      return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    };
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (rows() < s.interruptAfterRows && servoProcess.running() && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    servoProcess.signal(SIGINT);
  }
  o.servoCode = servoProcess.wait(s.duration + 60);
  o.controllerCode = controllerProcess.wait(s.duration + 30);
  o.summary = readJson(o.dir / "servo" / "summary.json");
  o.controller = readJson(o.dir / "controller" / "controller.json");
  std::cout << "servo (exit " << o.servoCode << "):\n"
            << readText(o.dir / "servo.log") << "controller (exit " << o.controllerCode << "):\n"
            << readText(o.dir / "controller.log");
  if (o.controller.is_object())
    std::cout << "controller: " << o.controller["late_cycles"] << " late cycles (its Delay), "
              << o.controller["stale_replies"] << " stale replies, round trip " << o.controller["round_trip"].dump()
              << "\n";
  return o;
}

//! What every run must show: the controller's check of each reply and of the correction's size.
void expectRepliesRight(const Outcome &o)
{
  ASSERT_TRUE(o.controller.is_object()) << "no controller.json in " << o.dir;
  EXPECT_EQ(o.controllerCode, 0);
  EXPECT_TRUE(o.controller["ipoc_all_right"].get<bool>()) << o.controller.dump(2);
  EXPECT_EQ(o.controller["wrong_ipoc"].get<int>(), 0);
  EXPECT_EQ(o.controller["malformed_replies"].get<int>(), 0);
  EXPECT_EQ(o.controller["wrong_type"].get<int>(), 0);
  EXPECT_GT(o.controller["valid_replies"].get<int>(), 0);
  EXPECT_LE(o.controller["max_step_translation_mm"].get<double>(), o.vStepMm);
  EXPECT_LE(o.controller["max_step_rotation_deg"].get<double>(), o.wStepDeg);
}

void expectAligned(const Outcome &o)
{
  ASSERT_TRUE(o.controller.is_object());
  const nlohmann::json &a = o.controller["alignment"];
  EXPECT_LE(a["lateral_mm"].get<double>(), 1.0) << a.dump();
  EXPECT_LE(a["depth_mm"].get<double>(), 1.0) << a.dump();
  EXPECT_LE(a["axis_deg"].get<double>(), 0.3) << a.dump();
}

/*!
  The controller's side right (expectRepliesRight), and the servo ended with exit code `code` and summary.json's
  status `status`. False when there is no summary, for the caller's ASSERT_TRUE: nothing else can be checked.
*/
bool expectEnded(const Outcome &o, int code, const std::string &status)
{
  expectRepliesRight(o);
  EXPECT_EQ(o.servoCode, code);
  if (!o.summary.is_object()) {
    ADD_FAILURE() << "no summary.json in " << o.dir;
    return false;
  }
  EXPECT_EQ(o.summary["status"], status);
  return true;
}

TEST(RsiTwoProcess, PaperExperimentConvergesOverRsi)
{
  // The paper's own policy (beta) reaches 0.1 mm 33.7 s after the servo starts (docs/results.md).
  TwoProcessSetup s = named("paper");
  s.duration = 36;
  const Outcome o = runBoth(s);
  expectAligned(o);
  ASSERT_TRUE(expectEnded(o, 0, "ok"));
  EXPECT_TRUE(o.summary["converged"].get<bool>()) << o.summary.dump(2);
  // The finished servo set the stop channel: the controller left RSI_MOVECORR() without its Timeout error.
  EXPECT_EQ(o.controller["stop"], "sensor_stop") << o.controller["message"];
  const nlohmann::json &link = o.summary["rsi"]["link"];
  EXPECT_GT(link["telegrams"].get<int>(), 0);
  EXPECT_EQ(link["replies"], link["telegrams"]);
  EXPECT_EQ(link["refused_corrections"].get<int>(), 0);
  std::cout << "servo side: " << link["late_replies"] << " late replies, latency " << link["latency"].dump() << "\n";
}

TEST(RsiTwoProcess, OneReplyInTenDroppedStillConverges)
{
  TwoProcessSetup s = named("drop");
  s.editServo = accelerationPolicy;
  s.editController = [](YAML::Node &c) { c["faults"]["drop_reply_every"] = 10; };
  const Outcome o = runBoth(s);
  expectRepliesRight(o);
  expectAligned(o);
  EXPECT_EQ(o.servoCode, 0);
  EXPECT_GT(o.controller["dropped_replies"].get<int>(), 0);
  // The controller counted the dropped replies late, and told the servo so through Delay.
  EXPECT_GT(o.summary["rsi"]["link"]["controller_delay"].get<int>(), 0);
}

TEST(RsiTwoProcess, SilentControllerEndsTheRunWithLinkLost)
{
  TwoProcessSetup s = named("silent");
  s.duration = 12;
  s.editServo = [](YAML::Node &c) { c["robot"]["link_lost_after"] = 0.2; };
  s.editController = [](YAML::Node &c) {
    c["faults"]["silent_from"] = 4.0;
    c["faults"]["silent_for"] = 0.5;
  };
  const Outcome o = runBoth(s);
  expectRepliesRight(o);
  EXPECT_NE(o.servoCode, 0);
  ASSERT_TRUE(o.summary.is_object());
  EXPECT_EQ(o.summary["status"], "link_lost");
  EXPECT_EQ(o.summary["rsi"]["end_status"], "link_lost");
  EXPECT_EQ(o.summary["rsi"]["link"]["link_lost"].get<int>(), 1);
  // The last correction sent, as the controller applied it, within the per-cycle limits (in the servo's log too).
  const std::string csv = readText(o.dir / "controller" / "controller.csv");
  std::istringstream lines(csv);
  std::string line, lastReplied;
  while (std::getline(lines, line))
    if (line.find(",1,") != std::string::npos)
      lastReplied = line;
  ASSERT_FALSE(lastReplied.empty());
  std::vector<double> v;
  std::istringstream fields(lastReplied);
  for (std::string f; std::getline(fields, f, ',');)
    v.push_back(std::stod(f));
  ASSERT_GE(v.size(), 9u);
  EXPECT_LE(std::hypot(v[3], v[4], v[5]), o.vStepMm);
  EXPECT_LE(std::max({std::fabs(v[6]), std::fabs(v[7]), std::fabs(v[8])}), o.wStepDeg);
}

TEST(RsiTwoProcess, GarbageOversizedAndWrongSenderAreIgnoredAndCounted)
{
  TwoProcessSetup s = named("garbage");
  s.duration = 8;
  s.editController = [](YAML::Node &c) {
    c["faults"]["garbage_every"] = 7;
    c["faults"]["oversized_every"] = 11;
  };
  int strangers = 0;
  s.during = [&](std::uint16_t servoPort, std::uint16_t) {
    // A valid-looking telegram from another port of the controller's host: not the controller.
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(servoPort);
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const std::string t = "<Rob Type=\"KUKA\"><RIst X=\"0\" Y=\"0\" Z=\"0\" A=\"0\" B=\"0\" C=\"0\"/>"
                          "<IPOC>99999999</IPOC></Rob>";
    std::this_thread::sleep_for(std::chrono::seconds(2));
    for (int i = 0; i < 50; ++i) {
      if (sendto(fd, t.data(), t.size(), 0, reinterpret_cast<sockaddr *>(&to), sizeof to) ==
          static_cast<ssize_t>(t.size()))
        ++strangers;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    close(fd);
  };
  const Outcome o = runBoth(s);
  ASSERT_TRUE(expectEnded(o, 0, "ok"));
  const nlohmann::json &link = o.summary["rsi"]["link"];
  EXPECT_EQ(link["wrong_sender"].get<int>(), strangers);
  EXPECT_GT(strangers, 0);
  // Every cycle's telegram was answered though garbage came before some of them.
  EXPECT_GT(link["rejected"].get<int>(), 0);
  EXPECT_GT(link["rejected_by"]["oversized"].get<int>(), 0);
  EXPECT_EQ(link["replies"], link["telegrams"]);
  std::cout << "rejected by reason: " << link["rejected_by"].dump() << "\n";
}

} // namespace
} // namespace p2pvs::test

namespace p2pvs::test
{
namespace
{

TEST(RsiTwoProcess, D435OnTheVisionThreadConvergesOverRsi)
{
  TwoProcessSetup s = named("d435");
  s.duration = 20;
  s.editServo = [](YAML::Node &c) {
    accelerationPolicy(c);
    c["tolerance"] = 1e-3; // the detector's noise is 0.1 to 0.2 mm: "converged" to 1 mm
    YAML::Node camera;
    camera["type"] = "d435";
    c["camera"] = camera;
  };
  const Outcome o = runBoth(s);
  expectAligned(o);
  ASSERT_TRUE(expectEnded(o, 0, "ok"));
  std::cout << "servo side with the D435: " << o.summary["rsi"]["link"]["late_replies"] << " late replies, latency "
            << o.summary["rsi"]["link"]["latency"].dump() << ", " << o.summary["cycles_without_measurement"]
            << " cycles without a measurement\n";
}

TEST(RsiTwoProcess, Kr120BehindTheControllerConvergesOverRsi)
{
  TwoProcessSetup s = named("kr120");
  s.servoConfig = "config/rsi/servo_rsi_kr120.yaml";
  s.controllerConfig = "config/rsi/controller_kr120.yaml";
  s.editServo = accelerationPolicy;
  const Outcome o = runBoth(s);
  expectAligned(o);
  ASSERT_TRUE(expectEnded(o, 0, "ok"));
  EXPECT_EQ(o.controller["plant"], "kr120");
}

//! The RKorr columns (rk_x .. rk_c) of the rows of controller.csv whose reply was applied.
std::vector<std::array<double, 6>> appliedCorrections(const fs::path &csv)
{
  std::vector<std::array<double, 6>> out;
  std::istringstream lines(readText(csv));
  std::string line;
  std::getline(lines, line); // header
  while (std::getline(lines, line)) {
    std::vector<double> v;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');)
      v.push_back(std::stod(f));
    if (v.size() >= 9 && v[2] == 1)
      out.push_back({v[3], v[4], v[5], v[6], v[7], v[8]});
  }
  return out;
}

TEST(RsiTwoProcess, CtrlCSendsZeroCorrectionsUntilTheControllerStops)
{
  TwoProcessSetup s = named("sigint");
  s.duration = 30;
  s.startDelay = 0.2;
  s.interruptAfterRows = 500; // 2 s into the run: mid-approach, at v_max
  s.editController = [](YAML::Node &c) { c["duration"] = 6.0; };
  const Outcome o = runBoth(s);
  ASSERT_TRUE(expectEnded(o, 4, "interrupted"));
  EXPECT_GT(o.summary["rsi"]["zeroed"].get<int>(), 0);
  // The controller applied moving corrections, then, from the signal until it stopped, zeros only.
  const std::vector<std::array<double, 6>> applied = appliedCorrections(o.dir / "controller" / "controller.csv");
  ASSERT_GT(applied.size(), 100u);
  std::size_t lastMoving = 0;
  for (std::size_t i = 0; i < applied.size(); ++i)
    for (double x : applied[i])
      if (x != 0)
        lastMoving = i;
  EXPECT_GT(lastMoving, 0u);
  const int zeroed = o.summary["rsi"]["zeroed"].get<int>();
  EXPECT_GE(static_cast<int>(applied.size() - 1 - lastMoving), zeroed - 5) << "zeros sent " << zeroed;
  EXPECT_LT(lastMoving, applied.size() - 100);
}

TEST(RsiTwoProcess, TheCumulativeCapEndsTheRunWithItsStatus)
{
  TwoProcessSetup s = named("cap");
  s.duration = 10;
  s.startDelay = 0.2;
  s.editServo = [](YAML::Node &c) { c["robot"]["max_cumulative_translation"] = 0.02; }; // 20 mm of a 0.35 m approach
  const Outcome o = runBoth(s);
  ASSERT_TRUE(expectEnded(o, 4, "correction_cap"));
  EXPECT_TRUE(o.summary["rsi"]["cap_reached"].get<bool>());
  EXPECT_LE(o.summary["rsi"]["cumulative_translation_mm"].get<double>(), 20.0);
  // The controller's truth: its TCP moved from the start by the cumulative correction, T = T0 C, so |t - t0| = |C.t|.
  const nlohmann::json &t0 = o.controller["start_tcp"], &t1 = o.controller["final_tcp"];
  const double moved = std::hypot(t1[0].get<double>() - t0[0].get<double>(), t1[1].get<double>() - t0[1].get<double>(),
                                  t1[2].get<double>() - t0[2].get<double>());
  EXPECT_LE(moved, 20.0);
  EXPECT_GT(moved, 15.0); // it did move up to the cap
}

TEST(RsiTwoProcess, AControllerOnAnotherCycleIsRefusedWithPeriodMismatch)
{
  // #IPO (12 ms) on the controller against a servo tuned for #IPO_FAST (servo.tau = 4 ms).
  TwoProcessSetup s = named("period");
  s.duration = 10;
  s.editServo = [](YAML::Node &c) { c["robot"]["period_tolerance"] = 0.25; };
  s.editController = [](YAML::Node &c) {
    c["cycle"] = 0.012;
    c["ipoc_step"] = 12;
    c["timeout"] = 100; // 1.2 s: the servo leaves after its check
  };
  const Outcome o = runBoth(s);
  ASSERT_TRUE(expectEnded(o, 4, "period_mismatch"));
  EXPECT_GT(o.summary["rsi"]["link"]["period"]["p50_us"].get<double>(), 1.25 * 4000);
}

} // namespace
} // namespace p2pvs::test
