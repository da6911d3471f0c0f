// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <memory>
#include <string>

#include <p2pvs/posestream/PoseStreamSender.h>
#include <p2pvs/rsi/Telegram.h>

namespace p2pvs
{

/*!
  The simulated controller's true TCP pose (RIst: wMt in mm and degrees), sent as pose-stream messages with found
  true (docs/pose_stream.md): the ground truth from which a test's localiser computes the cMh it streams to the
  servo. Not a localiser itself: the pose is the tool's, not the hole's.
*/
class TruthStream
{
public:
  //! Sends to `hostPort` ("HOST:PORT", numeric); null with `error` set when that is no such address.
  static std::unique_ptr<TruthStream> open(const std::string &hostPort, std::string &error);
  //! One message: `t` the controller's time (s), `tcp` its pose.
  void send(double t, const rsi::XyzAbc &tcp);

private:
  explicit TruthStream(std::unique_ptr<posestream::PoseStreamSender> sender) : m_sender(std::move(sender)) {}
  std::unique_ptr<posestream::PoseStreamSender> m_sender;
};

} // namespace p2pvs
