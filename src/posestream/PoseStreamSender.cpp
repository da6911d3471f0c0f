// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/posestream/PoseStreamSender.h>

namespace p2pvs::posestream
{

PoseStreamSender::OpenResult PoseStreamSender::open(const rsi::UdpAddress &to, const rsi::UdpAddress &local)
{
  OpenResult r;
  sockaddr_in destination;
  if (!rsi::makeSocketAddress(to, destination) || to.port == 0) {
    r.error = "pose stream: the destination '" + to.host + ":" + std::to_string(to.port) +
              "' is not a numeric IPv4 address with a port";
    return r;
  }
  rsi::UdpSocket socket;
  std::string error;
  if (!socket.bind(local, error)) {
    r.error = "pose stream: " + error;
    return r;
  }
  r.sender.reset(new PoseStreamSender(std::move(socket), destination));
  return r;
}

bool PoseStreamSender::send(const PoseMessage &message)
{
  PoseMessage m = message;
  m.seq = m_nextSeq++;
  const std::size_t size = writePoseMessage(m, m_buffer);
  return size > 0 && m_socket.sendTo(m_to, m_buffer.data(), size);
}

} // namespace p2pvs::posestream
