// SPDX-License-Identifier: GPL-2.0-or-later
// The endpoint against a hand-driven controller socket: what it answers, what it ignores, what it counts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <p2pvs/rsi/RsiEndpoint.h>

#include "HandController.h"

using namespace p2pvs::rsi;

namespace
{

std::string robTelegram(std::uint64_t ipoc, double x = 1.0)
{
  return "<Rob Type=\"KUKA\"><RIst X=\"" + std::to_string(x) +
         "\" Y=\"0\" Z=\"0\" A=\"0\" B=\"0\" C=\"0\"/><Delay D=\"3\"/><IPOC>" + std::to_string(ipoc) + "</IPOC></Rob>";
}

using test::HandController;

} // namespace

TEST(RsiEndpoint, AnswersEachTelegramWithItsIpocTheSensorTypeAndTheCorrection)
{
  EndpointOptions options;
  options.sensorType = "KukaRsiDriver";
  HandController c(options);
  double seenX = 0;
  const CorrectionHandler handler = [&](const RobotTelegram &t) {
    seenX = t.rist.x;
    return XyzAbc{0.25, -0.5, 0, 0.01, 0, -0.02};
  };
  c.send(robTelegram(123645634563u, 1312.5));
  ASSERT_EQ(c.endpoint->serveOnce(handler, 1.0), CycleStatus::Replied);
  const auto r = parseSensorReply(c.reply());
  ASSERT_TRUE(r.ok()) << toString(r.error);
  EXPECT_EQ(r.telegram.type.view(), "KukaRsiDriver");
  EXPECT_EQ(r.telegram.ipoc, 123645634563u);
  EXPECT_DOUBLE_EQ(r.telegram.rkorr.x, 0.25);
  EXPECT_DOUBLE_EQ(r.telegram.rkorr.y, -0.5);
  EXPECT_DOUBLE_EQ(r.telegram.rkorr.c, -0.02);
  EXPECT_DOUBLE_EQ(seenX, 1312.5);
  const LinkStatistics s = c.endpoint->statistics();
  EXPECT_EQ(s.telegrams, 1u);
  EXPECT_EQ(s.replies, 1u);
  EXPECT_EQ(s.controllerDelay, 3u);
  EXPECT_EQ(c.endpoint->linkState(), LinkState::Up);
}

TEST(RsiEndpoint, SendsZeroWhenTheCorrectionCannotBeWrittenAndCountsIt)
{
  HandController c;
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(), 1e300};
  std::uint64_t ipoc = 4;
  for (const double b : bad) {
    c.send(robTelegram(ipoc));
    ASSERT_EQ(c.endpoint->serveOnce([&](const RobotTelegram &) { return XyzAbc{0.1, b, 0, 0, 0, 0}; }, 1.0),
              CycleStatus::Replied);
    const auto r = parseSensorReply(c.reply());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.telegram.ipoc, ipoc);
    EXPECT_EQ(r.telegram.rkorr.x, 0.0); // all of it, not only the bad value
    EXPECT_EQ(r.telegram.rkorr.y, 0.0);
    ipoc += 4;
  }
  c.send(robTelegram(ipoc));
  ASSERT_EQ(c.endpoint->serveOnce([](const RobotTelegram &) -> XyzAbc { throw 1; }, 1.0), CycleStatus::Replied);
  EXPECT_TRUE(parseSensorReply(c.reply()).ok());
  EXPECT_EQ(c.endpoint->statistics().refusedCorrections, 4u);
}

TEST(RsiEndpoint, NeverAnswersTheSameIpocTwiceNorAnOlderOne)
{
  HandController c;
  const CorrectionHandler zero = [](const RobotTelegram &) { return XyzAbc{}; };
  c.send(robTelegram(100));
  ASSERT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Replied);
  EXPECT_FALSE(c.reply().empty());
  c.send(robTelegram(100));
  EXPECT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Rejected);
  c.send(robTelegram(96));
  EXPECT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Rejected);
  EXPECT_TRUE(c.reply(0.05).empty());
  // An IPOC step of 1 (some simulators) is as good as 4.
  c.send(robTelegram(101));
  ASSERT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Replied);
  const auto r = parseSensorReply(c.reply());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.telegram.ipoc, 101u);
  const LinkStatistics s = c.endpoint->statistics();
  EXPECT_EQ(s.duplicates, 1u);
  EXPECT_EQ(s.stale, 1u);
  EXPECT_EQ(s.lastIpocStep, 1);
}

TEST(RsiEndpoint, AnswersOnlyTheNewestOfTelegramsQueuedBehindEachOther)
{
  HandController c;
  for (std::uint64_t ipoc = 4; ipoc <= 12; ipoc += 4)
    c.send(robTelegram(ipoc));
  // Loopback delivers at once; the endpoint finds the three queued.
  ASSERT_EQ(c.endpoint->serveOnce([](const RobotTelegram &) { return XyzAbc{}; }, 1.0), CycleStatus::Replied);
  const auto r = parseSensorReply(c.reply());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.telegram.ipoc, 12u);
  EXPECT_TRUE(c.reply(0.05).empty());
  EXPECT_EQ(c.endpoint->statistics().superseded, 2u);
}

TEST(RsiEndpoint, RejectsBadOptionsWithAMessage)
{
  EndpointOptions o;
  o.listen = {"127.0.0.1", 0};
  o.sensorType = "Im Free";
  EXPECT_FALSE(RsiEndpoint::open(o).endpoint);
  o.sensorType = "ImFree";
  o.controller.host = "kuka.local";
  EndpointOpenResult r = RsiEndpoint::open(o);
  EXPECT_FALSE(r.endpoint);
  EXPECT_NE(r.error.find("kuka.local"), std::string::npos);
  o.controller.host = "127.0.0.1";
  o.linkLostAfter = 0;
  EXPECT_FALSE(RsiEndpoint::open(o).endpoint);
  o.linkLostAfter = 0.1;
  o.listen.host = "300.1.1.1";
  EXPECT_FALSE(RsiEndpoint::open(o).endpoint);
}

TEST(RsiEndpoint, RunGivesUpWhenNoControllerComesWithinTheFirstTelegramTimeout)
{
  EndpointOptions options;
  options.firstTelegramTimeout = 0.05;
  HandController c(options);
  std::atomic<bool> stop{false};
  const EndpointRunResult r = c.endpoint->run([](const RobotTelegram &) { return XyzAbc{}; }, stop);
  EXPECT_EQ(r.stop, EndpointStop::NoController);
  EXPECT_EQ(r.statistics.telegrams, 0u);
}

TEST(RsiRealtime, SaysWhatItCouldNotApplyInsteadOfFailing)
{
  RealtimeOptions o;
  o.fifoPriority = 200; // outside 1..99 everywhere
  o.cpu = 100000;
  const RealtimeResult r = applyRealtime(o);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.priorityApplied);
  EXPECT_FALSE(r.pinned);
  EXPECT_NE(r.message.find("SCHED_FIFO"), std::string::npos);
  EXPECT_NE(r.message.find("CPU 100000"), std::string::npos);
  EXPECT_TRUE(applyRealtime(RealtimeOptions{}).ok);
}

TEST(RsiEndpoint, FollowsARestartedIpocCountAfterThreeOlderTelegramsInARow)
{
  HandController c;
  const CorrectionHandler zero = [](const RobotTelegram &) { return XyzAbc{}; };
  c.send(robTelegram(1000000));
  ASSERT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Replied);
  EXPECT_FALSE(c.reply().empty());
  c.send(robTelegram(4));
  EXPECT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Rejected);
  c.send(robTelegram(8));
  EXPECT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Rejected);
  c.send(robTelegram(12));
  ASSERT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Replied);
  const auto r = parseSensorReply(c.reply());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.telegram.ipoc, 12u);
  c.send(robTelegram(16));
  EXPECT_EQ(c.endpoint->serveOnce(zero, 1.0), CycleStatus::Replied);
  const LinkStatistics s = c.endpoint->statistics();
  EXPECT_EQ(s.stale, 2u);
  EXPECT_EQ(s.ipocResyncs, 1u);
}

TEST(RsiEndpoint, ReceiveHoldsTheTelegramUntilReplyPendingAnswersIt)
{
  HandController c;
  EXPECT_EQ(c.endpoint->pending(), nullptr);
  EXPECT_FALSE(c.endpoint->replyPending(XyzAbc{}));
  c.send(robTelegram(1000, 42.0));
  ASSERT_EQ(c.endpoint->receive(1.0), CycleStatus::Received);
  ASSERT_NE(c.endpoint->pending(), nullptr);
  EXPECT_DOUBLE_EQ(c.endpoint->pending()->rist.x, 42.0);
  EXPECT_EQ(c.reply(0.05), ""); // nothing is sent before the caller answers
  ASSERT_TRUE(c.endpoint->replyPending(XyzAbc{0.1, 0, 0, 0, 0, 0.02}));
  const auto r = parseSensorReply(c.reply());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.telegram.ipoc, 1000u);
  EXPECT_DOUBLE_EQ(r.telegram.rkorr.x, 0.1);
  EXPECT_EQ(c.endpoint->pending(), nullptr);

  // A non-finite correction is replaced by zero and counted; a telegram left unanswered is dropped when the next
  // one is received.
  c.send(robTelegram(1004));
  ASSERT_EQ(c.endpoint->receive(1.0), CycleStatus::Received);
  ASSERT_TRUE(c.endpoint->replyPending(XyzAbc{std::nan(""), 0, 0, 0, 0, 0}));
  const auto z = parseSensorReply(c.reply());
  ASSERT_TRUE(z.ok());
  EXPECT_EQ(z.telegram.rkorr.x, 0);
  c.send(robTelegram(1008));
  ASSERT_EQ(c.endpoint->receive(1.0), CycleStatus::Received);
  c.send(robTelegram(1012));
  ASSERT_EQ(c.endpoint->receive(1.0), CycleStatus::Received);
  EXPECT_EQ(c.endpoint->pending()->ipoc, 1012u);
  const LinkStatistics s = c.endpoint->statistics();
  EXPECT_EQ(s.refusedCorrections, 1u);
  EXPECT_EQ(s.superseded, 1u);
  EXPECT_EQ(s.replies, 2u);
}
