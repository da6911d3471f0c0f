// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <memory>

#include <p2pvs/rsi/RsiPlant.h>
#include <p2pvs/sim/Kr120Robot.h>

namespace p2pvs
{

/*!
  The Simbody KR120 behind a simulated RSI controller: each cycle's commanded TCP pose (the programmed pose with the
  cumulative correction) becomes the tool twist from the previous commanded pose, which the robot's joint servo
  executes over the cycle; RIst is the simulated (measured) tool pose, AIPos the simulated joint angles. The twist is
  taken between commanded poses, not from the measured one, so the servo's tracking lag is not corrected twice.
*/
class Kr120RsiPlant : public rsi::RsiPlant
{
public:
  //! Takes the robot at rest; its tool pose now is the pose at RSI_ON.
  explicit Kr120RsiPlant(std::unique_ptr<Kr120Robot> robot);
  //! The tool pose at RSI_ON.
  rsi::RigidTransform initialPose() const override { return m_initial; }
  //! Moves the arm's set-point to the commanded pose and integrates its joint servo for dt.
  void step(const rsi::RigidTransform &commanded, double dt) override;
  //! The measured tool pose (the controller's RIst).
  rsi::RigidTransform measuredPose() const override;
  //! The measured axes A1..A6 in degrees (the controller's AIPos).
  bool axes(std::array<double, 6> &degrees) const override;
  //! The arm behind the plant.
  const Kr120Robot &robot() const { return *m_robot; }

private:
  std::unique_ptr<Kr120Robot> m_robot;
  rsi::RigidTransform m_initial;
  vpHomogeneousMatrix m_reference; //!< the last commanded tool pose, m
};

} // namespace p2pvs
