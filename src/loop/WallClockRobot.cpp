// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/WallClockRobot.h>

#include <thread>

namespace p2pvs
{

RobotStepReport WallClockRobot::step(const vpColVector &toolTwist, double tau)
{
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tau));
  if (!m_started) {
    m_started = true;
    m_deadline = Clock::now();
  }
  m_deadline += period;
  const RobotStepReport report = m_robot->step(toolTwist, tau);
  const auto now = Clock::now();
  if (now < m_deadline) {
    std::this_thread::sleep_until(m_deadline);
  } else if (now - m_deadline > std::chrono::milliseconds(100)) {
    ++m_stalls;
    m_deadline = now;
  }
  return report;
}

} // namespace p2pvs
