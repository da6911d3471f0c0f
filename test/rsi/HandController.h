// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// A controller played by hand: a bare socket on loopback and an endpoint that answers only it, served by the test's
// own serveOnce() calls (test_endpoint, test_endpoint_fuzz, test_no_allocation).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include <p2pvs/rsi/RsiEndpoint.h>

namespace p2pvs::rsi::test
{

struct HandController {
  UdpSocket socket;
  std::unique_ptr<RsiEndpoint> endpoint; //!< null (and a test failure) when it could not be opened
  sockaddr_in endpointAddress{};
  TelegramBuffer in{};

  //! options' listen and controller addresses are set here: loopback, any free port, this socket.
  explicit HandController(EndpointOptions options = {})
  {
    std::string error;
    EXPECT_TRUE(socket.bind({"127.0.0.1", 0}, error)) << error;
    options.listen = {"127.0.0.1", 0};
    options.controller = {"127.0.0.1", socket.localPort()};
    EndpointOpenResult r = RsiEndpoint::open(options);
    EXPECT_TRUE(r.endpoint) << r.error;
    endpoint = std::move(r.endpoint);
    if (endpoint) {
      EXPECT_TRUE(makeSocketAddress({"127.0.0.1", endpoint->localPort()}, endpointAddress));
    }
  }
  void send(const std::string &datagram)
  {
    ASSERT_TRUE(socket.sendTo(endpointAddress, datagram.data(), datagram.size()));
  }
  //! The reply, if one came within a second (an empty string otherwise).
  std::string reply(double wait = 1.0)
  {
    const UdpReceive r = socket.receive(in.data(), in.size(), wait);
    return r.status == UdpReceive::Status::Datagram ? std::string(in.data(), r.size) : std::string();
  }
};

} // namespace p2pvs::rsi::test
