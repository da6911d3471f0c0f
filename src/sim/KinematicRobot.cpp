// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/sim/KinematicRobot.h>

#include <cmath>

#include <visp3/core/vpExponentialMap.h>

namespace p2pvs
{

KinematicRobot::KinematicRobot(const vpHomogeneousMatrix &wMt0) : m_wMt(wMt0), m_lastTwist(6, 0.0) {}

RobotStepReport KinematicRobot::step(const vpColVector &toolTwist, double tau)
{
  RobotStepReport report;
  bool finite = toolTwist.size() == 6 && std::isfinite(tau) && tau > 0;
  for (unsigned int i = 0; finite && i < 6; ++i)
    finite = std::isfinite(toolTwist[i]);
  if (!finite) {
    // A robot never executes a NaN: it holds still and says why.
    m_lastTwist = vpColVector(6, 0.0);
    return {false, "non-finite tool twist or cycle time", 0.0};
  }
  m_wMt = m_wMt * vpExponentialMap::direct(toolTwist, tau);
  m_lastTwist = toolTwist;
  return report;
}

} // namespace p2pvs
