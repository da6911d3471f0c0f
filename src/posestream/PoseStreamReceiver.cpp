// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/posestream/PoseStreamReceiver.h>

#include <charconv>

namespace p2pvs::posestream
{

bool parseHostPort(std::string_view text, bool portRequired, rsi::UdpAddress &out, std::string &error)
{
  const std::size_t colon = text.rfind(':');
  const std::string_view host = colon == std::string_view::npos ? text : text.substr(0, colon);
  rsi::UdpAddress a;
  a.host = std::string(host);
  a.port = 0;
  if (colon != std::string_view::npos) {
    const std::string_view port = text.substr(colon + 1);
    unsigned int p = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), p);
    if (port.empty() || ec != std::errc() || end != port.data() + port.size() || p < 1 || p > 65535) {
      error = "'" + std::string(text) + "': the port must be a number from 1 to 65535";
      return false;
    }
    a.port = static_cast<std::uint16_t>(p);
  } else if (portRequired) {
    error = "'" + std::string(text) + "': expected HOST:PORT";
    return false;
  }
  sockaddr_in check;
  if (!rsi::makeSocketAddress(a, check)) {
    error = "'" + std::string(text) + "': the host must be a numeric IPv4 address";
    return false;
  }
  out = a;
  return true;
}

PoseStreamReceiver::OpenResult PoseStreamReceiver::open(const PoseStreamReceiverOptions &options)
{
  OpenResult r;
  sockaddr_in sender;
  if (!rsi::makeSocketAddress(options.sender, sender)) {
    r.error = "pose stream: the sender '" + options.sender.host + "' is not a numeric IPv4 address";
    return r;
  }
  rsi::UdpSocket socket;
  std::string error;
  if (!socket.bind(options.bind, error)) {
    r.error = "pose stream: " + error;
    return r;
  }
  r.receiver.reset(new PoseStreamReceiver(options, std::move(socket), sender));
  return r;
}

PoseStreamReceiver::PoseStreamReceiver(const PoseStreamReceiverOptions &options, rsi::UdpSocket socket,
                                       const sockaddr_in &sender)
    : m_options(options), m_socket(std::move(socket)), m_sender(sender), m_thread([this]() { run(); })
{
}

PoseStreamReceiver::~PoseStreamReceiver()
{
  stop();
}

void PoseStreamReceiver::stop()
{
  m_stop = true;
  if (m_thread.joinable())
    m_thread.join();
}

std::optional<ReceivedPose> PoseStreamReceiver::latest() const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_latest;
}

PoseStreamCounters PoseStreamReceiver::counters() const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_counters;
}

void PoseStreamReceiver::run()
{
  while (!m_stop) {
    // A short wait, so that stop() is seen within it.
    const rsi::UdpReceive r = m_socket.receive(m_buffer.data(), m_buffer.size(), 0.05);
    if (r.status == rsi::UdpReceive::Status::Timeout)
      continue;
    const auto arrival = std::chrono::steady_clock::now();
    if (r.status == rsi::UdpReceive::Status::Error) {
      {
        std::lock_guard<std::mutex> lock(m_mutex);
        ++m_counters.socketErrors;
      }
      // A socket that keeps failing must not spin the thread.
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    std::lock_guard<std::mutex> lock(m_mutex);
    ++m_counters.datagrams;
    const bool fromSender = r.from.sin_addr.s_addr == m_sender.sin_addr.s_addr &&
                            (m_options.sender.port == 0 || r.from.sin_port == m_sender.sin_port);
    if (!fromSender) {
      ++m_counters.wrongSender;
      continue;
    }
    if (r.truncated || r.size > kMaxPoseMessageSize) {
      ++m_counters.oversized;
      continue;
    }
    take(std::string_view(m_buffer.data(), r.size), arrival);
  }
}

void PoseStreamReceiver::take(std::string_view datagram, std::chrono::steady_clock::time_point arrival)
{
  const PoseMessageParse p = parsePoseMessage(datagram);
  if (!p.ok()) {
    ++m_counters.malformed;
    m_counters.lastError = p.error;
    return;
  }
  const PoseMessage &m = p.message;
  bool restart = false;
  if (m_latest) {
    const PoseMessage &last = m_latest->message;
    if (m.seq <= last.seq) {
      if (!(m.t > last.t)) {
        ++m_counters.outOfOrder;
        return;
      }
      restart = true;
    } else {
      m_counters.seqGaps += m.seq - last.seq - 1;
    }
  }
  ++m_counters.accepted;
  m_counters.notFound += m.found ? 0 : 1;
  m_counters.restarts += restart ? 1 : 0;
  m_latest = ReceivedPose{m, arrival, m_counters.accepted};
}

} // namespace p2pvs::posestream
