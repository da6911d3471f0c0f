// SPDX-License-Identifier: GPL-2.0-or-later
// Receive-to-reply latency of the RSI endpoint over loopback, against the simulated controller's 4 ms clock, with
// a trivial correction. Baseline in the same run: a bare UDP echo (receive, send a fixed reply, no parsing, no
// writing) answering the same controller for the same number of cycles: the share of the kernel and the loopback.
//
//   bench_rsi_latency [--cycles N] [--fifo PRIORITY] [--cpu CPU]
//
// Prints the endpoint's own latency (datagram read to reply sent), the controller's round trip (telegram sent
// to reply read), the telegram period's jitter, late cycles, and the machine's load during the run.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "LatencyReport.h"
#include "support/BenchReport.h"

#include <p2pvs/rsi/RsiEndpoint.h>
#include <p2pvs/rsi/SimulatedController.h>

using namespace p2pvs::rsi;

namespace
{

using p2pvs::bench::loadAverage;
using p2pvs::bench::printLatency;

std::unique_ptr<SimulatedController> openController(std::uint64_t cycles)
{
  ControllerOptions c;
  c.maxCycles = cycles;
  c.timeout = 1000000; // measure, never stop
  c.sensor = {"127.0.0.1", 9};
  auto o = SimulatedController::open(c, std::make_shared<KinematicPlant>(RigidTransform()));
  if (!o.controller) {
    std::cerr << o.error << std::endl;
    std::exit(2);
  }
  return std::move(o.controller);
}

} // namespace

int main(int argc, char **argv)
{
  std::uint64_t cycles = 10000;
  RealtimeOptions realtime;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--cycles") == 0)
      cycles = std::strtoull(argv[i + 1], nullptr, 10);
    else if (std::strcmp(argv[i], "--fifo") == 0)
      realtime.fifoPriority = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--cpu") == 0)
      realtime.cpu = std::atoi(argv[i + 1]);
  }
  std::printf("load average before: %s\n", loadAverage().c_str());

  // Baseline: a bare echo on its own thread.
  ControllerStatistics baseline;
  {
    auto controller = openController(cycles);
    UdpSocket echo;
    std::string error;
    if (!echo.bind({"127.0.0.1", 0}, error)) {
      std::cerr << error << std::endl;
      return 2;
    }
    controller->setSensor({"127.0.0.1", echo.localPort()});
    std::atomic<bool> done{false};
    std::thread echoing([&]() {
      applyRealtime(realtime);
      TelegramBuffer in;
      std::string reply;
      while (!done) {
        const UdpReceive r = echo.receive(in.data(), in.size(), 0.02);
        if (r.status != UdpReceive::Status::Datagram)
          continue;
        // The IPOC has to be echoed for the controller to count the reply: found with one search, no parsing.
        const std::string_view t(in.data(), r.size);
        const std::size_t a = t.find("<IPOC>"), b = t.find("</IPOC>");
        if (a == std::string_view::npos || b == std::string_view::npos)
          continue;
        reply = "<Sen Type=\"ImFree\"><RKorr X=\"0\" Y=\"0\" Z=\"0\" A=\"0\" B=\"0\" C=\"0\"/><IPOC>";
        reply.append(t.substr(a + 6, b - a - 6));
        reply += "</IPOC></Sen>";
        echo.sendTo(r.from, reply.data(), reply.size());
      }
    });
    std::atomic<bool> never{false};
    baseline = controller->run(never).statistics;
    done = true;
    echoing.join();
  }

  // The endpoint with a trivial correction.
  auto controller = openController(cycles);
  EndpointOptions e;
  e.listen = {"127.0.0.1", 0};
  e.controller = {"127.0.0.1", controller->localPort()};
  e.linkLostAfter = 1.0;
  e.realtime = realtime;
  EndpointOpenResult opened = RsiEndpoint::open(e);
  if (!opened.endpoint) {
    std::cerr << opened.error << std::endl;
    return 2;
  }
  RsiEndpoint &endpoint = *opened.endpoint;
  controller->setSensor({"127.0.0.1", endpoint.localPort()});
  std::atomic<bool> stop{false};
  EndpointRunResult served;
  std::thread serving(
      [&]() { served = endpoint.run([](const RobotTelegram &) { return XyzAbc{0.001, 0, 0, 0, 0, 0}; }, stop); });
  std::atomic<bool> never{false};
  const ControllerRunResult run = controller->run(never);
  stop = true;
  serving.join();
  const LinkStatistics &s = served.statistics;

  std::printf("load average after:  %s\n", loadAverage().c_str());
  std::printf("real-time options: %s\n",
              served.realtime.message.empty()
                  ? (realtime.fifoPriority || realtime.cpu >= 0 ? "applied" : "none asked (normal scheduler)")
                  : served.realtime.message.c_str());
  std::printf("\n%llu cycles of 4 ms on loopback\n", static_cast<unsigned long long>(cycles));
  std::printf("endpoint (parse, trivial correction, write):\n");
  printLatency("receive to reply sent", s.latency);
  printLatency("controller round trip", run.statistics.roundTrip);
  printLatency("period jitter |T - 4 ms|", s.jitter);
  std::printf("  late cycles at the controller: %llu of %llu; replies later than %.1f ms: %llu; missed cycles: %llu\n",
              static_cast<unsigned long long>(run.statistics.lateCycles),
              static_cast<unsigned long long>(run.statistics.cycles), e.lateReplyAfter * 1e3,
              static_cast<unsigned long long>(s.lateReplies), static_cast<unsigned long long>(s.missedCycles));
  std::printf("baseline (bare UDP echo, no parsing):\n");
  printLatency("controller round trip", baseline.roundTrip);
  std::printf("  late cycles at the controller: %llu of %llu\n", static_cast<unsigned long long>(baseline.lateCycles),
              static_cast<unsigned long long>(baseline.cycles));
  if (baseline.roundTrip.p50 > 0)
    std::printf("ratio endpoint / echo round trip: p50 %.2f, p99 %.2f\n",
                run.statistics.roundTrip.p50 / baseline.roundTrip.p50,
                run.statistics.roundTrip.p99 / baseline.roundTrip.p99);
  return 0;
}
