// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/FeedForwardMove.h>

#include <algorithm>
#include <cmath>

#include <visp3/core/vpExponentialMap.h>

namespace p2pvs
{

namespace
{

double norm3(const vpColVector &v, unsigned int from)
{
  return std::sqrt(v[from] * v[from] + v[from + 1] * v[from + 1] + v[from + 2] * v[from + 2]);
}

} // namespace

vpColVector cartesianTwistTo(const vpHomogeneousMatrix &wMt, const vpHomogeneousMatrix &wMtGoal, double gain,
                             double vMax, double wMax)
{
  // The twist that makes the displacement in one second, times the gain: a proportional law on SE(3).
  vpColVector twist = vpExponentialMap::inverse(wMt.inverse() * wMtGoal, 1.0) * gain;
  const double v = norm3(twist, 0), w = norm3(twist, 3);
  double scale = 1;
  if (v > vMax)
    scale = std::min(scale, vMax / v);
  if (w > wMax)
    scale = std::min(scale, wMax / w);
  return twist * scale;
}

FeedForwardResult feedForwardMove(Robot &robot, const BelievedPose &believed, const vpHomogeneousMatrix &wMtGoal,
                                  double tau, double vMax, double wMax, double timeout, double positionTolerance,
                                  double angleTolerance, const std::function<void(const vpColVector &)> &onCycle)
{
  FeedForwardResult r;
  // A gain of a fifth of the cycle rate brakes in a few cycles without overshooting the sampled loop.
  const double gain = 0.2 / tau;
  for (; r.time < timeout; r.time += tau, ++r.cycles) {
    const vpHomogeneousMatrix tMg = believed().inverse() * wMtGoal;
    const vpColVector d = vpExponentialMap::inverse(tMg, 1.0);
    if (norm3(d, 0) <= positionTolerance && norm3(d, 3) <= angleTolerance) {
      r.reached = true;
      break;
    }
    vpColVector twist = cartesianTwistTo(believed(), wMtGoal, gain, vMax, wMax);
    if (onCycle)
      onCycle(twist);
    robot.step(twist, tau);
  }
  // Let the arm settle on its last reference, so the pose measured afterwards is at rest.
  for (int k = 0; k < 50; ++k)
    robot.step(vpColVector(6, 0.0), tau);
  return r;
}

} // namespace p2pvs
