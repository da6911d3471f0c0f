// SPDX-License-Identifier: GPL-2.0-or-later
// Mutated telegrams over UDP to the endpoint: it replies only to datagrams whose IPOC is written in them, with
// that IPOC, a well-formed <Sen> and finite values; everything else gets no reply.
#include <gtest/gtest.h>

#include "HandController.h"
#include "TelegramMutator.h"
#include "TelegramProperties.h"

#include <p2pvs/rsi/RsiEndpoint.h>

using namespace p2pvs::rsi;

namespace
{

//! A valid telegram with this IPOC: the endpoint never answers an IPOC twice, so each datagram gets a new one.
std::string telegram(std::uint64_t ipoc, int variant)
{
  const std::string i = std::to_string(ipoc);
  switch (variant % 3) {
  case 0:
    return "<Rob TYPE=\"KUKA\"><RIst X=\"1312.5\" Y=\"-12\" Z=\"1620.25\" A=\"179.9\" B=\"-0.5\" C=\"90\"/>"
           "<AIPos A1=\"0\" A2=\"-90\" A3=\"90\" A4=\"0\" A5=\"45\" A6=\"0\"/><Delay D=\"0\"/><IPOC>" +
           i + "</IPOC></Rob>";
  case 1:
    return "<Rob Type='KUKA'>\n <IPOC>" + i + "</IPOC>\n <RIst C='1' B='2' A='3' Z='4' Y='5' X='6' />\n</Rob>";
  default:
    return "<?xml version=\"1.0\"?><Rob Type=\"KUKA\"><RSol X=\"0\" Y=\"0\" Z=\"0\" A=\"0\" B=\"0\" C=\"0\"/>"
           "<RIst X=\"0\" Y=\"0\" Z=\"0\" A=\"0\" B=\"0\" C=\"0\"/><IPOC>" +
           i + "</IPOC></Rob>";
  }
}

} // namespace

TEST(RsiEndpointFuzz, RepliesOnlyWithAnIpocWrittenInTheDatagram)
{
  EndpointOptions options;
  options.linkLostAfter = 10;
  test::HandController c(options);
  ASSERT_FALSE(::testing::Test::HasFailure());
  UdpSocket &controller = c.socket;
  RsiEndpoint &endpoint = *c.endpoint;
  const sockaddr_in &to = c.endpointAddress;

  std::mt19937_64 rng(4711);
  TelegramBuffer in;
  std::uint64_t ipoc = 1000, replies = 0;
  const CorrectionHandler handler = [](const RobotTelegram &t) { return XyzAbc{t.rist.x * 1e-3, 0, 0, 0, 0, 0}; };
  for (int run = 0; run < 3000; ++run) {
    ipoc += 4;
    test::TelegramMutator mutator({telegram(ipoc, run)}, rng());
    const std::string datagram = run % 10 == 0 ? telegram(ipoc, run) : mutator.next(); // some left intact
    ASSERT_TRUE(controller.sendTo(to, datagram.data(), datagram.size()));
    const CycleStatus status = endpoint.serveOnce(handler, 1.0);
    ASSERT_TRUE(status == CycleStatus::Replied || status == CycleStatus::Rejected) << static_cast<int>(status);
    const UdpReceive r = controller.receive(in.data(), in.size(), status == CycleStatus::Replied ? 1.0 : 0.0);
    if (status != CycleStatus::Replied) {
      ASSERT_EQ(r.status, UdpReceive::Status::Timeout) << "a reply to a rejected datagram:\n" << datagram;
      continue;
    }
    ASSERT_EQ(r.status, UdpReceive::Status::Datagram);
    const auto reply = parseSensorReply(std::string_view(in.data(), r.size));
    ASSERT_TRUE(reply.ok()) << toString(reply.error);
    ASSERT_TRUE(test::ipocWrittenIn(datagram, reply.telegram.ipoc))
        << "replied IPOC " << reply.telegram.ipoc << " to:\n"
        << datagram;
    ASSERT_TRUE(test::finitePose(reply.telegram.rkorr));
    ++replies;
  }
  const LinkStatistics s = endpoint.statistics();
  EXPECT_EQ(s.replies, replies);
  EXPECT_EQ(s.replies + s.rejected + s.duplicates + s.stale, 3000u);
  std::cout << replies << " replies, " << s.rejected << " rejected, " << s.duplicates << " duplicates, " << s.stale
            << " stale, " << s.ipocResyncs << " resyncs" << std::endl;
  EXPECT_GE(replies, 300u); // the intact ones at least
}
