// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/PoseStreamHoleSensor.h>

#include <algorithm>
#include <cmath>

#include <p2pvs/loop/KukaPose.h>

namespace p2pvs
{

namespace
{

constexpr std::size_t kHistory = 1024;

} // namespace

PoseStreamHoleSensor::PoseStreamHoleSensor(std::unique_ptr<posestream::PoseStreamReceiver> receiver, double latency)
    : m_receiver(std::move(receiver)), m_latency(std::max(0.0, latency)), m_history(kHistory)
{
  m_last.found = false;
  m_last.stamp = -1;
  m_last.reason = "no pose received yet";
}

const vpHomogeneousMatrix &PoseStreamHoleSensor::cameraAt(std::chrono::steady_clock::time_point at) const
{
  // Newest first: the message is usually a cycle or two old.
  std::size_t i = (m_next + kHistory - 1) % kHistory;
  for (std::size_t n = 0; n + 1 < m_kept; ++n) {
    if (m_history[i].at <= at)
      return m_history[i].wMc;
    i = (i + kHistory - 1) % kHistory;
  }
  return m_history[i].wMc;
}

HoleMeasurement PoseStreamHoleSensor::measure(const vpHomogeneousMatrix &wMc, double t)
{
  const auto now = std::chrono::steady_clock::now();
  m_history[m_next].at = now;
  m_history[m_next].wMc = wMc;
  m_next = (m_next + 1) % kHistory;
  m_kept = std::min(m_kept + 1, kHistory);

  const std::optional<posestream::ReceivedPose> p = m_receiver->latest();
  if (!p || p->index == m_lastIndex)
    return m_last;
  m_lastIndex = p->index;
  ++m_framesUsed;
  const posestream::PoseMessage &msg = p->message;
  m_lastSeq = static_cast<double>(msg.seq);

  const auto taken = p->arrival - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(m_latency));
  const double ago = std::max(0.0, std::chrono::duration<double>(now - taken).count());
  // Increasing stamps: a loop slower than the wall clock could otherwise give a later message an earlier stamp.
  const double stamp = std::min(t, std::max(t - ago, std::nextafter(m_last.stamp, t)));
  m_last.stamp = stamp;
  m_last.wMc = cameraAt(taken);
  m_last.found = msg.found;
  m_last.reason = msg.found ? "" : "the localiser did not find the hole";
  if (msg.found)
    m_last.cMh = poseFromKuka({msg.x / 1000, msg.y / 1000, msg.z / 1000, msg.a, msg.b, msg.c});
  return m_last;
}

} // namespace p2pvs
