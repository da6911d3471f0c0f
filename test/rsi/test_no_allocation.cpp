// SPDX-License-Identifier: GPL-2.0-or-later
// The cycle's path allocates nothing: parsing, writing, and a whole endpoint cycle (receive, parse, handler,
// write, send, statistics) are counted by a replaced global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include <p2pvs/rsi/DurationHistogram.h>
#include <p2pvs/rsi/RsiEndpoint.h>

#include "HandController.h"
#include "RsiTelegrams.h"

namespace
{
std::atomic<long> gAllocations{0};
} // namespace

void *operator new(std::size_t size)
{
  ++gAllocations;
  if (void *p = std::malloc(size ? size : 1))
    return p;
  throw std::bad_alloc();
}
void operator delete(void *p) noexcept
{
  std::free(p);
}
void operator delete(void *p, std::size_t) noexcept
{
  std::free(p);
}

using namespace p2pvs::rsi;

TEST(RsiNoAllocation, ParsingAndWritingAllocateNothing)
{
  const std::string controller = test::kControllerTelegram, compact = test::kCompactTelegram;
  SensorReply reply;
  ASSERT_TRUE(TelegramType::make("ImFree", reply.type));
  TelegramBuffer buffer;
  const long before = gAllocations.load();
  std::uint64_t sum = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto a = parseRobotTelegram(controller);
    const auto b = parseRobotTelegram(compact);
    reply.ipoc = a.telegram.ipoc + b.telegram.ipoc;
    reply.rkorr = a.telegram.rist;
    const WriteResult w = writeSensorReply(reply, buffer.data(), buffer.size());
    sum += w.size + parseSensorReply(w.view(buffer.data())).telegram.ipoc;
  }
  EXPECT_EQ(gAllocations.load() - before, 0);
  EXPECT_GT(sum, 0u);
}

TEST(RsiNoAllocation, AnEndpointCycleAllocatesNothing)
{
  test::HandController c;
  ASSERT_FALSE(::testing::Test::HasFailure());
  UdpSocket &controller = c.socket;
  RsiEndpoint &endpoint = *c.endpoint;
  const sockaddr_in &to = c.endpointAddress;
  const CorrectionHandler handler = [](const RobotTelegram &t) { return XyzAbc{t.rist.x * 1e-6, 0, 0, 0, 0, 0}; };
  // The telegrams are written before counting starts: only the endpoint's side is measured.
  std::string telegrams[50];
  for (int i = 0; i < 50; ++i)
    telegrams[i] = "<Rob Type=\"KUKA\"><RIst X=\"1\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>" +
                   std::to_string(4 * (i + 1)) + "</IPOC></Rob>";
  TelegramBuffer in;
  int replied = 0;
  const long before = gAllocations.load();
  for (int i = 0; i < 50; ++i) {
    controller.sendTo(to, telegrams[i].data(), telegrams[i].size());
    replied += endpoint.serveOnce(handler, 1.0) == CycleStatus::Replied ? 1 : 0;
    controller.receive(in.data(), in.size(), 1.0);
  }
  EXPECT_EQ(gAllocations.load() - before, 0);
  EXPECT_EQ(replied, 50);
}

TEST(RsiDurationHistogram, PercentilesAreWithinOneBinOfTheTruth)
{
  DurationHistogram h;
  // 1000 durations 1..1000 us and one of 30 ms: p50 is the 501st (501 us), p99 the 991st, max exact.
  for (int i = 1; i <= 1000; ++i)
    h.add(i * 1e-6);
  h.add(0.030);
  const DurationSummary s = h.summary();
  EXPECT_EQ(s.count, 1001u);
  // Upper edges of 1 us bins: never below the sample, at most one bin above it.
  EXPECT_GE(s.p50, 501e-6 - 1e-12);
  EXPECT_LE(s.p50, 502e-6 + 1e-12);
  EXPECT_GE(s.p99, 991e-6 - 1e-12); // nearest rank: the 991st of 1001
  EXPECT_LE(s.p99, 992e-6 + 1e-12);
  EXPECT_DOUBLE_EQ(s.max, 0.030);
  DurationHistogram coarse;
  for (int i = 0; i < 100; ++i)
    coarse.add(0.020);
  EXPECT_NEAR(coarse.summary().p99, 0.020, 50e-6); // the 50 us bins beyond 5 ms
  EXPECT_EQ(DurationHistogram().summary().count, 0u);
}
