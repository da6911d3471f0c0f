// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// The localisers played by the pose-stream tests (test_pose_stream_servo's sender thread, posestream_truth_sender):
// the hole's true pose as a message, with a camera's Gaussian noise.
#include <array>
#include <random>

#include <p2pvs/posestream/PoseMessage.h>

namespace p2pvs::posestream::test
{

/*!
  A found pose at time t from p = (x, y, z in m, a, b, c in deg; KUKA's Z-Y-X angles, kukaFromPose), in the
  message's mm and degrees, plus noise drawn from mm then deg (x, y, z, then a, b, c: a seed gives the same
  messages whoever draws them).
*/
template <class Rng>
PoseMessage noisyPoseMessage(double t, const std::array<double, 6> &p, std::normal_distribution<double> &mm,
                             std::normal_distribution<double> &deg, Rng &rng)
{
  PoseMessage m;
  m.t = t;
  m.found = true;
  m.x = 1000 * p[0] + mm(rng);
  m.y = 1000 * p[1] + mm(rng);
  m.z = 1000 * p[2] + mm(rng);
  m.a = p[3] + deg(rng);
  m.b = p[4] + deg(rng);
  m.c = p[5] + deg(rng);
  return m;
}

} // namespace p2pvs::posestream::test
