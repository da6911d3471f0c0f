// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/Kr120RsiPlant.h>

#include <visp3/core/vpMath.h>

#include <p2pvs/loop/RsiPose.h>

namespace p2pvs
{

Kr120RsiPlant::Kr120RsiPlant(std::unique_ptr<Kr120Robot> robot)
    : m_robot(std::move(robot)), m_initial(toRsi(m_robot->wMt())), m_reference(m_robot->wMt())
{
}

void Kr120RsiPlant::step(const rsi::RigidTransform &commanded, double dt)
{
  const vpHomogeneousMatrix target = fromRsi(commanded);
  m_robot->step(twistBetween(m_reference, target, dt), dt);
  m_reference = target;
}

rsi::RigidTransform Kr120RsiPlant::measuredPose() const
{
  return toRsi(m_robot->wMt());
}

bool Kr120RsiPlant::axes(std::array<double, 6> &degrees) const
{
  const JointVector q = m_robot->jointAngles();
  for (std::size_t i = 0; i < 6; ++i)
    degrees[i] = vpMath::deg(q[i]);
  return true;
}

} // namespace p2pvs
