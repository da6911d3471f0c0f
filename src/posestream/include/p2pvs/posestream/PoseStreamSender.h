// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <p2pvs/posestream/PoseMessage.h>
#include <p2pvs/rsi/UdpSocket.h>

namespace p2pvs::posestream
{

/*!
  Sends pose messages to one receiver, one datagram each, numbering them: the localiser's side of the stream
  (`p2pvs detect --send`, the test senders).
*/
class PoseStreamSender
{
public:
  struct OpenResult;
  /*!
    A socket bound to `local` (port 0: any free port) that sends to `to`. On failure the result holds no sender and
    an error naming the address.
  */
  static OpenResult open(const rsi::UdpAddress &to, const rsi::UdpAddress &local = {"0.0.0.0", 0});

  /*!
    Sends `message` with the next seq (the first is `firstSeq`, 0 by default) in place of its own. False when it
    cannot be written (a value writePoseMessage() refuses) or the kernel did not take it; the seq is used either way,
    so a receiver sees the gap.
  */
  bool send(const PoseMessage &message);
  void setNextSeq(std::uint64_t seq) { m_nextSeq = seq; }
  std::uint64_t nextSeq() const { return m_nextSeq; }
  std::uint16_t localPort() const { return m_socket.localPort(); }

private:
  PoseStreamSender(rsi::UdpSocket socket, const sockaddr_in &to) : m_socket(std::move(socket)), m_to(to) {}
  rsi::UdpSocket m_socket;
  sockaddr_in m_to;
  std::uint64_t m_nextSeq = 0;
  PoseMessageBuffer m_buffer{};
};

struct PoseStreamSender::OpenResult {
  std::unique_ptr<PoseStreamSender> sender; //!< null on failure
  std::string error;
};

} // namespace p2pvs::posestream
