// SPDX-License-Identifier: GPL-2.0-or-later
/*
  posestream_truth_sender: a localiser for tests. It hears a robot's true TCP pose (wMt, as pose-stream messages in
  mm and degrees, e.g. from `p2pvs rsi-controller --truth`), computes the hole as the camera would see it,
  cMh = (wMt tMc)^-1 wMh, adds Gaussian noise, and sends it as a pose stream at a camera's rate, except during one
  gap, whose messages are lost on the way (their seq numbers skipped). The poses (cMt, wMh) come from a servo config.

    posestream_truth_sender --scenario CONFIG.yaml --truth-port P --to HOST:PORT [--rate 30] [--sigma-mm 0.1]
        [--sigma-deg 0.02] [--gap-from 3] [--gap-length 1] [--seed 7] [--max-seconds 120] [--idle-stop 2]

  Times are s after the first truth message. It stops when no truth came for --idle-stop s after the first one, or
  after --max-seconds, and prints one JSON line: what it heard, sent and skipped.
*/
#include <array>
#include <chrono>
#include <iostream>
#include <random>
#include <thread>

#include <CLI/CLI.hpp>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/KukaPose.h>
#include <p2pvs/posestream/PoseStreamReceiver.h>
#include <p2pvs/posestream/PoseStreamSender.h>

#include "NoisyPoseMessage.h"

using namespace p2pvs;

int main(int argc, char **argv)
{
  CLI::App app("A localiser for tests: the true pose, noisy, as a pose stream");
  std::string scenario, to;
  int truthPort = 0;
  double rate = 30, sigmaMm = 0.1, sigmaDeg = 0.02, gapFrom = 3, gapLength = 1, maxSeconds = 120, idleStop = 2;
  unsigned int seed = 7;
  app.add_option("--scenario", scenario, "Servo config: its poses.cMt and poses.wMh")->required();
  app.add_option("--truth-port", truthPort, "127.0.0.1 port where the true TCP poses arrive")->required();
  app.add_option("--to", to, "HOST:PORT of the servo's pose_stream camera")->required();
  app.add_option("--rate", rate, "messages per second")->check(CLI::PositiveNumber);
  app.add_option("--sigma-mm", sigmaMm, "noise per translation axis, mm")->check(CLI::NonNegativeNumber);
  app.add_option("--sigma-deg", sigmaDeg, "noise per angle, degrees")->check(CLI::NonNegativeNumber);
  app.add_option("--gap-from", gapFrom, "s after the first truth: the gap starts");
  app.add_option("--gap-length", gapLength, "s of gap (0: none)")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "noise seed");
  app.add_option("--max-seconds", maxSeconds, "stop after this many seconds")->check(CLI::PositiveNumber);
  app.add_option("--idle-stop", idleStop, "stop when no truth came for this long")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  const RunSpec spec = loadRunSpecFile(scenario);
  rsi::UdpAddress destination;
  std::string error;
  if (!posestream::parseHostPort(to, true, destination, error)) {
    std::cerr << "error: --to: " << error << std::endl;
    return 2;
  }
  posestream::PoseStreamReceiverOptions ro;
  ro.bind = {"127.0.0.1", static_cast<std::uint16_t>(truthPort)};
  ro.sender = {"127.0.0.1", 0};
  auto truth = posestream::PoseStreamReceiver::open(ro);
  if (!truth.receiver) {
    std::cerr << "error: " << truth.error << std::endl;
    return 2;
  }
  auto out = posestream::PoseStreamSender::open(destination);
  if (!out.sender) {
    std::cerr << "error: " << out.error << std::endl;
    return 2;
  }

  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  while (!truth.receiver->latest()) {
    if (Clock::now() - began > std::chrono::duration<double>(maxSeconds)) {
      std::cerr << "error: no truth message within " << maxSeconds << " s" << std::endl;
      return 3;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const auto start = Clock::now();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> mm(0, sigmaMm), deg(0, sigmaDeg);
  const vpHomogeneousMatrix tMc = spec.cMt.inverse();
  long sent = 0, skipped = 0, failed = 0;
  for (long k = 0;; ++k) {
    std::this_thread::sleep_until(start + std::chrono::duration<double>(k / rate));
    const double t = k / rate;
    const std::optional<posestream::ReceivedPose> p = truth.receiver->latest();
    if (t > maxSeconds || Clock::now() - p->arrival > std::chrono::duration<double>(idleStop))
      break;
    if (t >= gapFrom && t < gapFrom + gapLength) {
      out.sender->setNextSeq(out.sender->nextSeq() + 1); // lost on the way: the receiver sees the gap in seq
      ++skipped;
      continue;
    }
    const posestream::PoseMessage &w = p->message;
    const vpHomogeneousMatrix wMt = poseFromKuka({w.x / 1000, w.y / 1000, w.z / 1000, w.a, w.b, w.c});
    const std::array<double, 6> c = kukaFromPose((wMt * tMc).inverse() * spec.wMh);
    if (out.sender->send(posestream::test::noisyPoseMessage(t, c, mm, deg, rng)))
      ++sent;
    else
      ++failed;
  }
  const posestream::PoseStreamCounters n = truth.receiver->counters();
  std::cout << "{\"truths\":" << n.accepted << ",\"sent\":" << sent << ",\"skipped\":" << skipped
            << ",\"failed\":" << failed << "}" << std::endl;
  return 0;
}
