// SPDX-License-Identifier: GPL-2.0-or-later
// Receive-to-reply latency of `p2pvs servo`'s loop on a KUKA's clock (robot kuka_rsi), against the simulated
// controller over loopback in real time (4 ms), with the ideal camera and with the D435 (render and detection on the
// vision thread). Two baselines in the same run, back to back: the machine's own wake-up latency (a thread that only
// sleeps to the next 4 ms tick, as cyclictest measures it: no program on this machine can answer sooner than its
// thread is woken), and the bare endpoint answering a zero correction.
//
//   bench_rsi_servo [--cycles N] [--config config/rsi/servo_rsi.yaml] [--skip-d435] [--fifo PRIORITY]
//
// The receive-to-reply latency is the endpoint's: telegram read to reply sent, the whole servo cycle in between.
// --fifo gives the controller's clock thread and the servo's loop thread SCHED_FIFO (the vision thread keeps the
// normal scheduler), where permitted. The period check is off: the bench reports the period instead.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "LatencyReport.h"
#include "support/BenchReport.h"
#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/RsiPose.h>
#include <p2pvs/loop/ServoLoop.h>

#include <p2pvs/rsi/DurationHistogram.h>
#include <p2pvs/rsi/Realtime.h>
#include <p2pvs/rsi/SimulatedController.h>

using namespace p2pvs;

namespace
{

using p2pvs::bench::loadAverage;
using p2pvs::bench::printLatency;

int g_fifo = 0;

std::unique_ptr<rsi::SimulatedController> openController(const RunSpec &spec, std::uint64_t cycles)
{
  rsi::ControllerOptions c;
  c.maxCycles = cycles;
  c.timeout = 1000000; // measure, never stop
  c.sensor = {"127.0.0.1", 9};
  auto o = rsi::SimulatedController::open(c, std::make_shared<rsi::KinematicPlant>(toRsi(initialWMt(spec))));
  if (!o.controller) {
    std::cerr << o.error << std::endl;
    std::exit(2);
  }
  return std::move(o.controller);
}

KukaRsiReport r0(Rig &rig)
{
  return rig.rsiReport();
}

//! The servo over RSI for `cycles` cycles; returns its link statistics.
rsi::LinkStatistics runServo(RunSpec spec, std::uint64_t cycles)
{
  KukaRsiSpec &k = std::get<KukaRsiSpec>(spec.robot);
  k.endpoint.listen = {"127.0.0.1", 0};
  k.endpoint.controller = {"127.0.0.1", 0};
  k.endpoint.firstTelegramTimeout = 10;
  k.endpoint.realtime.fifoPriority = g_fifo;
  k.endpoint.linkLostAfter = 2.0;
  k.periodTolerance = 10;
  spec.duration = static_cast<double>(cycles) * spec.tau;
  spec.startDelay = std::min(spec.startDelay, 0.5);
  Rig rig = makeRig(spec);
  auto controller = openController(spec, cycles + 200);
  controller->setSensor({"127.0.0.1", static_cast<KukaRsiRobot &>(*rig.robot).localPort()});
  std::atomic<bool> stop{false};
  std::thread clock([&]() {
    rsi::applyRealtime({g_fifo, -1});
    controller->run(stop);
  });
  const std::string why = rig.connect();
  if (!r0(rig).realtime.ok)
    std::printf("  %s\n", r0(rig).realtime.message.c_str());
  if (!why.empty()) {
    std::cerr << why << std::endl;
    std::exit(2);
  }
  const ServoSummary s = ServoLoop(spec, *rig.robot, *rig.sensor).run();
  const KukaRsiReport r = rig.rsiReport();
  rig.robot.reset();
  stop = true;
  clock.join();
  std::printf("  (status %s, %s, %u cycles, %u without a measurement)\n", s.status.c_str(),
              s.converged ? "converged" : "not converged", s.cycles, s.cyclesWithoutMeasurement);
  return r.link;
}

//! How late a thread wakes from an absolute sleep to each tick of the period: the scheduler's own share.
rsi::DurationSummary runTimerAlone(double period, std::uint64_t cycles)
{
  rsi::DurationHistogram late;
  std::thread sleeper([&]() {
    rsi::applyRealtime({g_fifo, -1});
    const long step = std::lround(period * 1e9);
    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    for (std::uint64_t i = 0; i < cycles; ++i) {
      next.tv_nsec += step;
      while (next.tv_nsec >= 1000000000L) {
        next.tv_nsec -= 1000000000L;
        ++next.tv_sec;
      }
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      timespec now{};
      clock_gettime(CLOCK_MONOTONIC, &now);
      late.add(static_cast<double>(now.tv_sec - next.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec - next.tv_nsec));
    }
  });
  sleeper.join();
  return late.summary();
}

//! The endpoint alone with a zero correction, against the same controller: the kernel's and the loopback's share.
rsi::LinkStatistics runBareEndpoint(const RunSpec &spec, std::uint64_t cycles)
{
  rsi::EndpointOptions e;
  e.listen = {"127.0.0.1", 0};
  e.controller = {"127.0.0.1", 0};
  auto opened = rsi::RsiEndpoint::open(e);
  auto controller = openController(spec, cycles);
  controller->setSensor({"127.0.0.1", opened.endpoint->localPort()});
  std::atomic<bool> stop{false};
  std::thread clock([&]() {
    rsi::applyRealtime({g_fifo, -1});
    controller->run(stop);
    stop = true;
  });
  rsi::applyRealtime({g_fifo, -1});
  std::atomic<bool> never{false};
  while (!stop.load())
    opened.endpoint->serveOnce([](const rsi::RobotTelegram &) { return rsi::XyzAbc{}; }, 0.02);
  clock.join();
  (void)never;
  return opened.endpoint->statistics();
}

} // namespace

int main(int argc, char **argv)
{
  std::uint64_t cycles = 10000;
  std::string config = "config/rsi/servo_rsi.yaml";
  bool d435 = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--cycles") && i + 1 < argc)
      cycles = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--config") && i + 1 < argc)
      config = argv[++i];
    else if (!std::strcmp(argv[i], "--skip-d435"))
      d435 = false;
    else if (!std::strcmp(argv[i], "--fifo") && i + 1 < argc)
      g_fifo = std::atoi(argv[++i]);
    else {
      std::cerr << "usage: bench_rsi_servo [--cycles N] [--config FILE] [--skip-d435] [--fifo PRIORITY]\n";
      return 2;
    }
  }
  RunSpec spec = loadRunSpecFile(config);
  if (!kukaRsiOf(spec)) {
    std::cerr << config << ": robot kuka_rsi expected\n";
    return 2;
  }
  std::printf("bench_rsi_servo: %llu cycles of %.1f ms per case, real time, SCHED_FIFO %d; load average before: %s\n",
              static_cast<unsigned long long>(cycles), 1000 * spec.tau, g_fifo, loadAverage().c_str());

  const rsi::DurationSummary floor = runTimerAlone(spec.tau, cycles);
  std::printf("baseline, the machine: a thread woken every %.1f ms and doing nothing else; load %s\n", 1000 * spec.tau,
              loadAverage().c_str());
  printLatency("wake-up later than the tick", floor);

  const rsi::LinkStatistics bare = runBareEndpoint(spec, cycles);
  std::printf("baseline, the endpoint alone (zero correction); load %s\n", loadAverage().c_str());
  printLatency("receive -> reply sent", bare.latency);

  spec.camera = IdealCameraSpec{};
  const rsi::LinkStatistics ideal = runServo(spec, cycles);
  std::printf("servo loop, ideal camera; load %s\n", loadAverage().c_str());
  printLatency("receive -> reply sent", ideal.latency);
  printLatency("telegram period", ideal.period);
  std::printf("  late replies %llu, controller's Delay +%llu, p99 ratio to the baseline %.2f\n",
              static_cast<unsigned long long>(ideal.lateReplies),
              static_cast<unsigned long long>(ideal.controllerDelayIncrease()), ideal.latency.p99 / bare.latency.p99);

  if (d435) {
    spec.camera = D435CameraSpec{};
    const rsi::LinkStatistics d = runServo(spec, cycles);
    std::printf("servo loop, D435 camera (render + detection on the vision thread); load %s\n", loadAverage().c_str());
    printLatency("receive -> reply sent", d.latency);
    printLatency("telegram period", d.period);
    std::printf("  late replies %llu, controller's Delay +%llu, p99 ratio to the baseline %.2f\n",
                static_cast<unsigned long long>(d.lateReplies),
                static_cast<unsigned long long>(d.controllerDelayIncrease()), d.latency.p99 / bare.latency.p99);
  }
  return 0;
}
