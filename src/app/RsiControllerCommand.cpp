// SPDX-License-Identifier: GPL-2.0-or-later
#include "RsiControllerCommand.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <visp3/core/vpMath.h>

#include <p2pvs/config/RsiConfig.h>
#include <p2pvs/loop/KukaPose.h>
#include <p2pvs/loop/RsiControllerRig.h>
#include <p2pvs/loop/RsiPose.h>
#include <p2pvs/loop/ServoLoop.h>

#include "ConfigArgument.h"
#include "RsiJson.h"
#include "StopSignal.h"
#include "TruthStream.h"

namespace p2pvs
{

namespace
{

struct ControllerCliOptions {
  std::string config;
  std::string out;
  std::optional<double> duration;
  std::optional<int> sensorPort;
  std::optional<int> listenPort;
  std::string truth; //!< HOST:PORT for the true TCP as a pose stream (TruthStream); empty: none
};

nlohmann::json xyzabcJson(const rsi::XyzAbc &p)
{
  return {p.x, p.y, p.z, p.a, p.b, p.c};
}

nlohmann::json kukaJson(const vpHomogeneousMatrix &M)
{
  const std::array<double, 6> k = kukaFromPose(M);
  return std::vector<double>(k.begin(), k.end());
}

int runRsiController(const ControllerCliOptions &o)
{
  RsiControllerSpec spec = loadRsiControllerConfigFile(o.config);
  if (o.duration)
    spec.duration = *o.duration;
  if (o.sensorPort)
    spec.controller.sensor.port = static_cast<std::uint16_t>(*o.sensorPort);
  if (o.listenPort)
    spec.controller.listen.port = static_cast<std::uint16_t>(*o.listenPort);
  rsi::ControllerOptions &c = spec.controller;
  c.maxCycles = spec.duration > 0 ? static_cast<std::uint64_t>(std::llround(spec.duration / c.cyclePeriod)) : 0;
  std::filesystem::create_directories(o.out);

  const ControllerPlant plant = makeControllerPlant(spec);
  rsi::ControllerOpenResult opened = rsi::SimulatedController::open(c, plant.plant);
  if (!opened.controller) {
    std::cerr << "error: " << spec.source << ": " << opened.error << "\n";
    return 2;
  }
  rsi::SimulatedController &controller = *opened.controller;
  const rsi::RigidTransform start = plant.plant->measuredPose();

  // Each cycle in controller.csv; the largest |RKorr| per axis of the replies applied.
  std::ofstream csv((std::filesystem::path(o.out) / "controller.csv").string());
  csv << "cycle,ipoc,replied,rk_x,rk_y,rk_z,rk_a,rk_b,rk_c,x,y,z,a,b,c\n";
  std::array<double, 6> maxRkorr{};
  std::unique_ptr<TruthStream> truth;
  if (!o.truth.empty()) {
    std::string error;
    if (!(truth = TruthStream::open(o.truth, error))) {
      std::cerr << "error: --truth: " << error << "\n";
      return 2;
    }
  }
  controller.setObserver([&](const rsi::ControllerCycle &k) {
    const rsi::XyzAbc p = k.pose.toXyzAbc();
    if (truth)
      truth->send(static_cast<double>(k.cycle) * c.cyclePeriod, p);
    const rsi::XyzAbc &r = k.rkorr;
    csv << k.cycle << ',' << k.ipoc << ',' << (k.replied ? 1 : 0) << ',' << r.x << ',' << r.y << ',' << r.z << ','
        << r.a << ',' << r.b << ',' << r.c << ',' << p.x << ',' << p.y << ',' << p.z << ',' << p.a << ',' << p.b << ','
        << p.c << '\n';
    if (k.replied) {
      const double v[6] = {r.x, r.y, r.z, r.a, r.b, r.c};
      for (int i = 0; i < 6; ++i)
        maxRkorr[i] = std::max(maxRkorr[i], std::fabs(v[i]));
    }
  });

  std::cout << "rsi-controller: " << (plant.kr120 ? "kr120" : "kinematic") << " plant, sending to " << c.sensor.host
            << ":" << c.sensor.port << " from port " << controller.localPort() << ", every " << 1000 * c.cyclePeriod
            << " ms" << std::endl;
  const rsi::RealtimeResult realtime = rsi::applyRealtime(spec.realtime);
  if (!realtime.ok)
    std::cout << "rsi-controller: " << realtime.message << std::endl;
  const rsi::ControllerRunResult r = controller.run(installStopSignals());
  csv.close();

  const rsi::ControllerStatistics &s = r.statistics;
  const RunSpec &scenario = spec.scenario;
  const vpHomogeneousMatrix wMt = fromRsi(r.finalPose);
  const Alignment a = alignmentError(wMt, scenario.wMh, scenario);
  // Every reply that parsed carried an IPOC this controller sent; its own cycle's, or it was counted late.
  const bool ipocRight = s.wrongIpoc == 0 && s.malformedReplies == 0 && s.wrongType == 0;
  nlohmann::json j = {
      {"stop", rsi::toString(r.stop)},
      {"message", r.message},
      {"plant", plant.kr120 ? "kr120" : "kinematic"},
      {"scenario", scenario.source},
      {"cycles", s.cycles},
      {"telegrams_sent", s.telegramsSent},
      {"valid_replies", s.validReplies},
      {"late_cycles", s.lateCycles},
      {"max_consecutive_late", s.maxConsecutiveLate},
      {"malformed_replies", s.malformedReplies},
      {"wrong_type", s.wrongType},
      {"wrong_ipoc", s.wrongIpoc},
      {"stale_replies", s.staleReplies},
      {"extra_replies", s.extraReplies},
      {"wrong_sender", s.wrongSender},
      {"dropped_replies", s.droppedReplies},
      {"clamped_cycles", s.clampedCycles},
      {"ipoc_all_right", ipocRight},
      {"max_rkorr",
       {{"x", maxRkorr[0]},
        {"y", maxRkorr[1]},
        {"z", maxRkorr[2]},
        {"a", maxRkorr[3]},
        {"b", maxRkorr[4]},
        {"c", maxRkorr[5]}}},
      {"max_step_translation_mm", s.maxStepTranslation},
      {"max_step_rotation_deg", s.maxStepRotation},
      {"round_trip", durationJson(s.roundTrip)},
      {"start_tcp", xyzabcJson(start.toXyzAbc())},
      {"final_tcp", xyzabcJson(r.finalPose.toXyzAbc())},
      {"final_wMt", kukaJson(wMt)},
      {"hole_wMh", kukaJson(scenario.wMh)},
      {"alignment",
       {{"lateral_mm", 1000 * a.lateral}, {"depth_mm", 1000 * a.depth}, {"axis_deg", vpMath::deg(a.axis)}}},
  };
  const std::string path = (std::filesystem::path(o.out) / "controller.json").string();
  std::ofstream(path) << j.dump(2) << "\n";
  std::cout << "rsi-controller: " << r.message << "; " << s.cycles << " cycles, " << s.validReplies
            << " valid replies, " << s.lateCycles << " late; true alignment " << 1000 * a.lateral << " mm lateral, "
            << 1000 * a.depth << " mm depth, " << vpMath::deg(a.axis) << " deg axis\nwrote " << path << "\n";
  return r.stop == rsi::ControllerStop::Error ? 1 : 0;
}

} // namespace

void addRsiControllerCommand(CLI::App &app)
{
  auto opts = std::make_shared<ControllerCliOptions>();
  CLI::App *sub = app.add_subcommand("rsi-controller", "A simulated KUKA RSI controller for `servo` with "
                                                       "robot kuka_rsi (see config/rsi/controller.yaml)");
  addConfigArgument(sub, opts->config, "Controller config (YAML), e.g. config/rsi/controller.yaml");
  sub->add_option("--out", opts->out, "Output folder for controller.json and controller.csv")->required();
  sub->add_option("--duration", opts->duration, "s of controller time, then it stops (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--sensor-port", opts->sensorPort, "The servo's port (overrides sensor.port)")
      ->check(CLI::Range(1, 65535));
  sub->add_option("--listen-port", opts->listenPort, "The controller's own port (overrides listen.port; 0: any)")
      ->check(CLI::Range(0, 65535));
  sub->add_option("--truth", opts->truth,
                  "Also send the true TCP every cycle to HOST:PORT as a pose-stream message (docs/pose_stream.md): "
                  "the ground truth of a test's localiser");
  sub->callback([opts]() { throw CLI::RuntimeError(runRsiController(*opts)); });
}

} // namespace p2pvs
