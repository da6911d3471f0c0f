// SPDX-License-Identifier: GPL-2.0-or-later
// The receiver and the sender on loopback: the newest message kept, everything else counted and dropped.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <thread>

#include <p2pvs/posestream/PoseStreamReceiver.h>
#include <p2pvs/posestream/PoseStreamSender.h>

using namespace p2pvs::posestream;
using p2pvs::rsi::UdpAddress;
using p2pvs::rsi::UdpSocket;

namespace
{

//! Waits (polling) until `done` holds; a generous bound so that a loaded machine does not fail the test.
bool eventually(const std::function<bool()> &done)
{
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until) {
    if (done())
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return done();
}

struct Link {
  std::unique_ptr<PoseStreamReceiver> receiver;
  std::unique_ptr<PoseStreamSender> sender;
};

//! A receiver on 127.0.0.1 listening to a sender bound to 127.0.0.1 (on a port the receiver checks when asked).
Link makeLink(bool checkPort)
{
  Link l;
  std::string error;
  PoseStreamReceiverOptions o;
  o.bind = {"127.0.0.1", 0};
  auto r = PoseStreamReceiver::open(o);
  EXPECT_TRUE(r.receiver) << r.error;
  // The sender first, on a port of its own, so the receiver can be told that port.
  auto s = PoseStreamSender::open({"127.0.0.1", r.receiver->localPort()}, {"127.0.0.1", 0});
  EXPECT_TRUE(s.sender) << s.error;
  if (checkPort) {
    o.bind.port = r.receiver->localPort();
    r.receiver.reset();
    o.sender = {"127.0.0.1", s.sender->localPort()};
    // The same port again: nothing else binds it between the two lines of a test.
    r = PoseStreamReceiver::open(o);
    EXPECT_TRUE(r.receiver) << r.error;
  }
  l.receiver = std::move(r.receiver);
  l.sender = std::move(s.sender);
  return l;
}

PoseMessage pose(double t, double x)
{
  PoseMessage m;
  m.t = t;
  m.found = true;
  m.x = x;
  m.z = 900;
  m.b = 8;
  return m;
}

void sendRaw(UdpSocket &from, std::uint16_t port, const std::string &bytes)
{
  sockaddr_in to;
  ASSERT_TRUE(p2pvs::rsi::makeSocketAddress({"127.0.0.1", port}, to));
  ASSERT_TRUE(from.sendTo(to, bytes.data(), bytes.size()));
}

} // namespace

TEST(PoseStreamLink, KeepsTheNewestMessageWithItsArrival)
{
  Link l = makeLink(false);
  EXPECT_FALSE(l.receiver->latest());
  const auto before = std::chrono::steady_clock::now();
  ASSERT_TRUE(l.sender->send(pose(1.0, 110)));
  ASSERT_TRUE(eventually([&] { return l.receiver->counters().accepted == 1; }));
  ASSERT_TRUE(l.sender->send(pose(1.1, 111)));
  ASSERT_TRUE(eventually([&] { return l.receiver->counters().accepted == 2; }));
  const std::optional<ReceivedPose> p = l.receiver->latest();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->index, 2u);
  EXPECT_EQ(p->message.seq, 1u);
  EXPECT_EQ(p->message.t, 1.1);
  EXPECT_EQ(p->message.x, 111);
  EXPECT_EQ(p->message.b, 8);
  EXPECT_GE(p->arrival, before);
  EXPECT_LE(p->arrival, std::chrono::steady_clock::now());
  EXPECT_EQ(l.receiver->counters().datagrams, 2u);
}

TEST(PoseStreamLink, CountsAndDropsOtherSenders)
{
  Link l = makeLink(true);
  const std::uint16_t port = l.receiver->localPort();
  // Another port of the sender's host, and another host of the loopback network.
  UdpSocket otherPort, otherHost;
  std::string error;
  ASSERT_TRUE(otherPort.bind({"127.0.0.1", 0}, error)) << error;
  ASSERT_TRUE(otherHost.bind({"127.0.0.2", 0}, error)) << error;
  PoseMessageBuffer buffer;
  PoseMessage valid = pose(5, 1);
  valid.seq = 100;
  const std::string text(buffer.data(), writePoseMessage(valid, buffer));
  sendRaw(otherPort, port, text);
  sendRaw(otherHost, port, text);
  ASSERT_TRUE(eventually([&] { return l.receiver->counters().wrongSender == 2; }));
  EXPECT_FALSE(l.receiver->latest());

  // The configured sender's own socket is heard.
  ASSERT_TRUE(l.sender->send(pose(1, 2)));
  ASSERT_TRUE(eventually([&] { return l.receiver->counters().accepted == 1; }));
  const PoseStreamCounters c = l.receiver->counters();
  EXPECT_EQ(c.datagrams, 3u);
  EXPECT_EQ(c.malformed, 0u);
  EXPECT_EQ(l.receiver->latest()->message.x, 2);
}

TEST(PoseStreamLink, CountsMalformedAndOversizedFromTheSender)
{
  // A raw socket plays the sender, so that it can send anything.
  UdpSocket raw;
  std::string error;
  ASSERT_TRUE(raw.bind({"127.0.0.1", 0}, error)) << error;
  PoseStreamReceiverOptions o;
  o.bind = {"127.0.0.1", 0};
  o.sender = {"127.0.0.1", raw.localPort()};
  auto r = PoseStreamReceiver::open(o);
  ASSERT_TRUE(r.receiver) << r.error;
  const std::uint16_t port = r.receiver->localPort();
  sendRaw(raw, port, "garbage");
  sendRaw(raw, port, R"({"t":1,"seq":0,"found":true,"x":nan,"y":0,"z":0,"a":0,"b":0,"c":0})");
  sendRaw(raw, port, std::string(kMaxPoseMessageSize + 1, ' '));
  sendRaw(raw, port, std::string(8000, '{'));
  sendRaw(raw, port, R"({"t":1,"seq":0,"found":false})");
  ASSERT_TRUE(eventually([&] { return r.receiver->counters().datagrams == 5; }));
  const PoseStreamCounters c = r.receiver->counters();
  EXPECT_EQ(c.malformed, 2u);
  EXPECT_EQ(c.oversized, 2u);
  EXPECT_EQ(c.accepted, 1u);
  EXPECT_EQ(c.notFound, 1u);
  EXPECT_EQ(c.wrongSender, 0u);
  EXPECT_EQ(c.lastError, PoseMessageError::Malformed); // nan is no JSON literal
  ASSERT_TRUE(r.receiver->latest());
  EXPECT_FALSE(r.receiver->latest()->message.found);
}

TEST(PoseStreamLink, DropsDuplicatesAndReorderedMessagesCountsGapsAndRestarts)
{
  UdpSocket raw;
  std::string error;
  ASSERT_TRUE(raw.bind({"127.0.0.1", 0}, error)) << error;
  PoseStreamReceiverOptions o;
  o.bind = {"127.0.0.1", 0};
  o.sender = {"127.0.0.1", 0}; // any port of the host
  auto r = PoseStreamReceiver::open(o);
  ASSERT_TRUE(r.receiver) << r.error;
  const std::uint16_t port = r.receiver->localPort();
  auto message = [](double t, std::uint64_t seq) {
    return "{\"t\":" + std::to_string(t) + ",\"seq\":" + std::to_string(seq) + ",\"found\":false}";
  };
  sendRaw(raw, port, message(10, 5));
  sendRaw(raw, port, message(10, 5));   // duplicate
  sendRaw(raw, port, message(10.2, 8)); // seq 6 and 7 missing
  sendRaw(raw, port, message(10.1, 7)); // arrives late
  sendRaw(raw, port, message(20, 0));   // the sender restarted
  ASSERT_TRUE(eventually([&] { return r.receiver->counters().datagrams == 5; }));
  const PoseStreamCounters c = r.receiver->counters();
  EXPECT_EQ(c.accepted, 3u);
  EXPECT_EQ(c.outOfOrder, 2u);
  EXPECT_EQ(c.seqGaps, 2u);
  EXPECT_EQ(c.restarts, 1u);
  EXPECT_EQ(r.receiver->latest()->message.t, 20);
}

TEST(PoseStreamLink, OpenFailsWithAClearMessage)
{
  PoseStreamReceiverOptions o;
  o.bind = {"localhost", 0};
  auto r = PoseStreamReceiver::open(o);
  EXPECT_FALSE(r.receiver);
  EXPECT_NE(r.error.find("localhost"), std::string::npos) << r.error;

  o.bind = {"127.0.0.1", 0};
  o.sender = {"camera.local", 0};
  r = PoseStreamReceiver::open(o);
  EXPECT_FALSE(r.receiver);
  EXPECT_NE(r.error.find("camera.local"), std::string::npos) << r.error;

  auto s = PoseStreamSender::open({"127.0.0.1", 0});
  EXPECT_FALSE(s.sender);
  EXPECT_NE(s.error.find("port"), std::string::npos) << s.error;
}

TEST(PoseStreamLink, SenderRefusesNonFinitePosesButUsesTheirSeq)
{
  Link l = makeLink(false);
  PoseMessage bad = pose(1, 2);
  bad.y = std::nan("");
  EXPECT_FALSE(l.sender->send(bad));
  ASSERT_TRUE(l.sender->send(pose(2, 3)));
  ASSERT_TRUE(eventually([&] { return l.receiver->counters().accepted == 1; }));
  EXPECT_EQ(l.receiver->latest()->message.seq, 1u);
  EXPECT_EQ(l.receiver->counters().datagrams, 1u);
}

TEST(PoseStreamLink, HostPortArguments)
{
  UdpAddress a;
  std::string error;
  ASSERT_TRUE(parseHostPort("192.168.1.20:6000", true, a, error)) << error;
  EXPECT_EQ(a.host, "192.168.1.20");
  EXPECT_EQ(a.port, 6000);
  ASSERT_TRUE(parseHostPort("10.0.0.1", false, a, error)) << error;
  EXPECT_EQ(a.port, 0);
  EXPECT_FALSE(parseHostPort("10.0.0.1", true, a, error));
  EXPECT_FALSE(parseHostPort("10.0.0.1:0", false, a, error));
  EXPECT_FALSE(parseHostPort("10.0.0.1:65536", false, a, error));
  EXPECT_FALSE(parseHostPort("10.0.0.1:60x", false, a, error));
  EXPECT_FALSE(parseHostPort("10.0.0.1:", false, a, error));
  EXPECT_FALSE(parseHostPort("camera:6000", false, a, error));
  EXPECT_NE(error.find("numeric"), std::string::npos) << error;
  EXPECT_EQ(a.host, "10.0.0.1"); // unchanged by a failure
}
