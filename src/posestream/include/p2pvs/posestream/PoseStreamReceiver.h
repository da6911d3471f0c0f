// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include <p2pvs/posestream/PoseMessage.h>
#include <p2pvs/rsi/UdpSocket.h>

namespace p2pvs::posestream
{

//! Where the receiver listens and whom it listens to.
struct PoseStreamReceiverOptions {
  rsi::UdpAddress bind{"0.0.0.0", 0};     //!< the local address and port (port 0: the system chooses)
  rsi::UdpAddress sender{"127.0.0.1", 0}; //!< the localiser's address; port 0: any port of that host
};

//! A message as it arrived.
struct ReceivedPose {
  PoseMessage message;
  std::chrono::steady_clock::time_point arrival; //!< when the receiver thread read it
  std::uint64_t index = 0;                       //!< 1 for the first message accepted, +1 for each next one
};

//! What the receiver counted: every datagram lands in exactly one of accepted, wrongSender, oversized, malformed,
//! outOfOrder.
struct PoseStreamCounters {
  std::uint64_t datagrams = 0;   //!< datagrams read
  std::uint64_t accepted = 0;    //!< messages taken (found or not)
  std::uint64_t notFound = 0;    //!< of those, with found false
  std::uint64_t wrongSender = 0; //!< datagrams from anyone but the configured sender, unread
  std::uint64_t oversized = 0;   //!< datagrams longer than kMaxPoseMessageSize
  std::uint64_t malformed = 0;   //!< datagrams that are no message (PoseMessageError)
  std::uint64_t outOfOrder = 0;  //!< messages neither newer in seq nor in t than the last one taken
  std::uint64_t seqGaps = 0;     //!< seq numbers skipped between messages taken (lost on the way or never sent)
  std::uint64_t restarts = 0;    //!< messages taken whose seq went back while t went on: the sender restarted
  std::uint64_t socketErrors = 0;
  PoseMessageError lastError = PoseMessageError::None; //!< why the last malformed datagram was refused
};

/*!
  Receives a pose stream on its own thread: binds a UDP address, reads datagrams from the configured sender only
  (anyone else's are counted and dropped unread), parses them and keeps the newest message. A message is newer when
  its seq is larger than the last one taken; one whose seq went back is taken only when its t went on (a sender
  that restarted its counter), otherwise it is a duplicate or a reordered datagram and is counted and dropped.
  The thread allocates nothing per datagram.
*/
class PoseStreamReceiver
{
public:
  struct OpenResult;
  //! Binds and starts the thread; on failure the result holds no receiver and an error naming the address.
  static OpenResult open(const PoseStreamReceiverOptions &options);
  ~PoseStreamReceiver();
  PoseStreamReceiver(const PoseStreamReceiver &) = delete;
  PoseStreamReceiver &operator=(const PoseStreamReceiver &) = delete;

  //! The newest message taken, if any (any thread).
  std::optional<ReceivedPose> latest() const;
  PoseStreamCounters counters() const;
  std::uint16_t localPort() const { return m_socket.localPort(); }
  //! Stops and joins the thread (also done by the destructor).
  void stop();

private:
  PoseStreamReceiver(const PoseStreamReceiverOptions &options, rsi::UdpSocket socket, const sockaddr_in &sender);
  void run();
  void take(std::string_view datagram, std::chrono::steady_clock::time_point arrival);

  PoseStreamReceiverOptions m_options;
  rsi::UdpSocket m_socket;
  sockaddr_in m_sender;
  std::array<char, kMaxPoseMessageSize + 1> m_buffer{};
  std::atomic<bool> m_stop{false};

  mutable std::mutex m_mutex; // guards the members below
  std::optional<ReceivedPose> m_latest;
  PoseStreamCounters m_counters;

  std::thread m_thread; // last: started once everything above is built
};

struct PoseStreamReceiver::OpenResult {
  std::unique_ptr<PoseStreamReceiver> receiver; //!< null on failure
  std::string error;
};

/*!
  Reads "HOST" or "HOST:PORT" (a numeric IPv4 address, a port 1 to 65535) into `out`. Without a port, `out.port`
  is 0, which is an error when `portRequired`. On failure returns false and sets `error` to what is wrong.
*/
bool parseHostPort(std::string_view text, bool portRequired, rsi::UdpAddress &out, std::string &error);

} // namespace p2pvs::posestream
