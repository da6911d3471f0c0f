// SPDX-License-Identifier: GPL-2.0-or-later
// The servo fed by the pose stream, in real time on loopback: a sender thread computes cMh from the kinematic
// robot's true pose (Gaussian noise, one second not sent), the loop hears it through the receiver, the tracker ages
// and holds it. Converges, stops while nothing comes, resumes.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <random>
#include <thread>

#include <visp3/core/vpMath.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/KukaPose.h>
#include <p2pvs/loop/PoseStreamHoleSensor.h>
#include <p2pvs/loop/ServoLoop.h>
#include <p2pvs/loop/WallClockRobot.h>
#include <p2pvs/posestream/PoseStreamSender.h>
#include <p2pvs/sim/KinematicRobot.h>

#include "NoisyPoseMessage.h"

using namespace p2pvs;

namespace
{

//! A robot whose true pose another thread may read: the sender's view of the truth.
class ObservedRobot : public Robot
{
public:
  explicit ObservedRobot(const vpHomogeneousMatrix &wMt0) : m_robot(wMt0), m_published(wMt0) {}
  RobotStepReport step(const vpColVector &twist, double tau) override
  {
    const RobotStepReport r = m_robot.step(twist, tau);
    std::lock_guard<std::mutex> lock(m_mutex);
    m_published = m_robot.wMt();
    return r;
  }
  vpHomogeneousMatrix wMt() const override { return m_robot.wMt(); }
  vpColVector measuredToolTwist() const override { return m_robot.measuredToolTwist(); }
  std::string name() const override { return "kinematic"; }
  vpHomogeneousMatrix published() const
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_published;
  }

private:
  KinematicRobot m_robot;
  mutable std::mutex m_mutex;
  vpHomogeneousMatrix m_published;
};

//! What the sender does: a localiser at `rate` Hz with noise, silent over [gapFrom, gapFrom + gapLength).
struct SenderPlan {
  double rate = 30;                      // Hz
  double sigmaMm = 0.1;                  // per translation axis
  double sigmaDeg = 0.02;                // per angle
  double gapFrom = 3.0, gapLength = 1.0; // s after the sender starts
};

} // namespace

TEST(PoseStreamServo, ConvergesStopsOnTheGapAndResumes)
{
  RunSpec spec = loadRunSpecFile("config/acceleration_policy.yaml");
  spec.duration = 16;
  spec.startDelay = 0.5;
  spec.tolerance = 0.001; // 1 mm on max|e|: the stream's noise is 0.1 mm

  posestream::PoseStreamReceiverOptions ro;
  ro.bind = {"127.0.0.1", 0};
  auto opened = posestream::PoseStreamReceiver::open(ro);
  ASSERT_TRUE(opened.receiver) << opened.error;
  const std::uint16_t port = opened.receiver->localPort();
  PoseStreamHoleSensor sensor(std::move(opened.receiver), 0.0);
  auto observed = std::make_unique<ObservedRobot>(initialWMt(spec));
  const ObservedRobot *truth = observed.get();
  WallClockRobot robot(std::move(observed));

  auto s = posestream::PoseStreamSender::open({"127.0.0.1", port}, {"127.0.0.1", 0});
  ASSERT_TRUE(s.sender) << s.error;
  const SenderPlan plan;
  std::atomic<bool> stop{false};
  std::atomic<int> sent{0};
  std::thread sender([&]() {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> mm(0, plan.sigmaMm), deg(0, plan.sigmaDeg);
    const vpHomogeneousMatrix tMc = spec.cMt.inverse();
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; !stop; ++k) {
      std::this_thread::sleep_until(start + std::chrono::duration<double>(k / plan.rate));
      const double t = k / plan.rate;
      if (t >= plan.gapFrom && t < plan.gapFrom + plan.gapLength) {
        s.sender->setNextSeq(s.sender->nextSeq() + 1); // lost on the way: the receiver sees the gap in seq
        continue;
      }
      const std::array<double, 6> p = kukaFromPose((truth->published() * tMc).inverse() * spec.wMh);
      sent += s.sender->send(posestream::test::noisyPoseMessage(t, p, mm, deg, rng)) ? 1 : 0;
    }
  });

  // The sender's clock starts about when the loop's does; the gap is found in the log, not assumed.
  ServoLoop loop(spec, robot, sensor);
  std::vector<CycleRecord> log;
  log.reserve(std::size_t(spec.duration / spec.tau) + 2);
  const ServoSummary sum = loop.run([&](const CycleRecord &r) { log.push_back(r); });
  stop = true;
  sender.join();
  const posestream::PoseStreamCounters n = sensor.counters();
  std::cout << "sent " << sent << ", accepted " << n.accepted << ", used " << sensor.framesUsed() << ", seq gaps "
            << n.seqGaps << ", stalls " << robot.stalls() << "; status " << sum.status << ", converged "
            << sum.converged << " at " << sum.tConverged.value_or(-1) << " s; final lateral " << sum.finalLateralMm
            << " mm, axis " << sum.finalAxisDeg << " deg" << std::endl;

  EXPECT_EQ(sum.status, "ok");
  EXPECT_TRUE(sum.converged);
  EXPECT_LE(sum.finalLateralMm, 1.0);
  EXPECT_LE(sum.finalAxisDeg, 0.3);
  EXPECT_EQ(sum.limitViolations, 0u);
  EXPECT_EQ(n.wrongSender + n.malformed + n.oversized + n.outOfOrder, 0u);
  // About 30 messages are missing from the seq (a loaded machine may delay a few more into the next second).
  EXPECT_GE(n.seqGaps, 25u);

  // The gap: the longest run of servo cycles without a usable measurement, after the servo had started moving.
  std::size_t bestFrom = 0, bestLength = 0;
  for (std::size_t i = 0, from = 0; i < log.size(); ++i) {
    if (!log[i].servoActive || log[i].detected) {
      from = i + 1;
      continue;
    }
    if (i + 1 - from > bestLength) {
      bestLength = i + 1 - from;
      bestFrom = from;
    }
  }
  const double gapSeconds = bestLength * spec.tau;
  ASSERT_GT(gapSeconds, 0.5) << "no gap seen";
  // Lost once the last message is older than max_age: the gap as the loop sees it is shorter by about that much.
  EXPECT_LT(gapSeconds, plan.gapLength + 0.3);
  const CycleRecord &before = log[bestFrom - 1];
  const double speedBefore = before.toolTwist.frobeniusNorm();
  EXPECT_GT(speedBefore, 0.005) << "the gap should come while the tool moves";
  double previous = speedBefore;
  for (std::size_t i = bestFrom; i < bestFrom + bestLength; ++i) {
    const CycleRecord &r = log[i];
    EXPECT_TRUE(r.lost);
    const double speed = r.toolTwist.frobeniusNorm();
    // The ramp: never faster than before, and at rest once stop_time has passed.
    EXPECT_LE(speed, previous + 1e-12) << "at t = " << r.t;
    if (r.t - log[bestFrom].t >= spec.measurement.stopTime - 1e-9) {
      EXPECT_EQ(speed, 0.0) << "at t = " << r.t;
    }
    previous = speed;
  }
  // Resumed: fresh measurements and motion again right after the gap.
  ASSERT_LT(bestFrom + bestLength + 1, log.size());
  EXPECT_TRUE(log[bestFrom + bestLength].detected);
  int freshAfter = 0;
  for (std::size_t i = bestFrom + bestLength; i < log.size(); ++i)
    freshAfter += log[i].fresh ? 1 : 0;
  EXPECT_GT(freshAfter, 100);
}
