// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <p2pvs/sim/Robot.h>

namespace p2pvs
{

/*!
  A robot whose tool moves exactly as commanded: each cycle the tool pose is composed with the SE(3)
  exponential of the tool twist over tau. It stands in for the full robot in fast tests.
*/
class KinematicRobot : public Robot
{
public:
  explicit KinematicRobot(const vpHomogeneousMatrix &wMt0);

  RobotStepReport step(const vpColVector &toolTwist, double tau) override;
  vpHomogeneousMatrix wMt() const override { return m_wMt; }
  vpColVector measuredToolTwist() const override { return m_lastTwist; }
  std::string name() const override { return "kinematic"; }

private:
  vpHomogeneousMatrix m_wMt;
  vpColVector m_lastTwist;
};

} // namespace p2pvs
