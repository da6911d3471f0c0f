// SPDX-License-Identifier: GPL-2.0-or-later
#include "TruthStream.h"

#include <p2pvs/posestream/PoseStreamReceiver.h>

namespace p2pvs
{

std::unique_ptr<TruthStream> TruthStream::open(const std::string &hostPort, std::string &error)
{
  rsi::UdpAddress to;
  if (!posestream::parseHostPort(hostPort, true, to, error))
    return nullptr;
  posestream::PoseStreamSender::OpenResult r = posestream::PoseStreamSender::open(to);
  if (!r.sender) {
    error = r.error;
    return nullptr;
  }
  return std::unique_ptr<TruthStream>(new TruthStream(std::move(r.sender)));
}

void TruthStream::send(double t, const rsi::XyzAbc &tcp)
{
  posestream::PoseMessage m;
  m.t = t;
  m.found = true;
  m.x = tcp.x;
  m.y = tcp.y;
  m.z = tcp.z;
  m.a = tcp.a;
  m.b = tcp.b;
  m.c = tcp.c;
  m_sender->send(m); // a lost truth message is a gap the localiser bridges with the previous one
}

} // namespace p2pvs
