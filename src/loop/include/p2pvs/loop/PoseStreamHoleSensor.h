// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include <p2pvs/posestream/PoseStreamReceiver.h>
#include <p2pvs/sim/HoleSensor.h>

namespace p2pvs
{

/*!
  The hole as an external localiser measures it: each new message of a PoseStreamReceiver is one frame for the
  MeasurementTracker, between messages the last one again (with its stamp), as the simulated cameras do.

  The loop's time t and the receiver's steady clock are tied at every call: a message that arrived \f$\Delta\f$ s of
  wall time before this cycle, from an image taken `latency` s before its arrival, gets the stamp
  \f[ t_{\mathrm{frame}} = t - \Delta - \mathrm{latency}, \f]
  so the tracker's age of it is the wall time since its image, and the camera pose it is taken from, wMc, is the one
  the loop reported nearest that instant (the last 1024 cycles are kept). The sender's own timestamp orders the
  messages (PoseStreamReceiver) but is never compared with this machine's clock: the two need not be synchronised.
  Stamps are kept increasing, so that every new message is a new frame for the tracker.
*/
class PoseStreamHoleSensor : public HoleSensor
{
public:
  //! Reads `receiver`'s messages (already listening); `latency` in s, at least 0.
  PoseStreamHoleSensor(std::unique_ptr<posestream::PoseStreamReceiver> receiver, double latency);

  //! The newest message as a measurement, stamped at its arrival minus the latency, with the camera pose the loop
  //! gave nearest that instant (wMc is kept for that).
  HoleMeasurement measure(const vpHomogeneousMatrix &wMc, double t) override;
  //! "pose_stream".
  std::string name() const override { return "pose_stream"; }

  //! What the receiver counted so far.
  posestream::PoseStreamCounters counters() const { return m_receiver->counters(); }
  //! Messages handed to the loop as new frames (at most one per cycle: a faster stream skips some).
  std::uint64_t framesUsed() const { return m_framesUsed; }
  //! The seq of the last message handed to the loop (-1: none yet).
  double lastSeq() const { return m_lastSeq; }

private:
  struct CameraAt {
    std::chrono::steady_clock::time_point at;
    vpHomogeneousMatrix wMc;
  };
  //! The camera pose the loop reported last at or before `at` (the oldest kept when all are later).
  const vpHomogeneousMatrix &cameraAt(std::chrono::steady_clock::time_point at) const;

  std::unique_ptr<posestream::PoseStreamReceiver> m_receiver;
  double m_latency;
  std::vector<CameraAt> m_history; // a ring of the last cycles' camera poses
  std::size_t m_next = 0, m_kept = 0;
  std::uint64_t m_lastIndex = 0;
  std::uint64_t m_framesUsed = 0;
  double m_lastSeq = -1;
  HoleMeasurement m_last;
};

} // namespace p2pvs
