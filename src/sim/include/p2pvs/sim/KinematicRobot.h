// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <Eigen/Core>

#include <p2pvs/sim/Robot.h>

namespace p2pvs
{

/*!
  (R, t) <- (R, t) exp(tau [twist]): the pose moved by a body twist (v, w) held for tau, the SE(3) exponential of
  vpExponentialMap::direct() on fixed-size types and without a heap allocation. With u = tau w, theta = |u|:
  \f[ \mathbf{R}_\Delta = \mathbf{I} + \frac{\sin\theta}{\theta}[\mathbf{u}]_\times +
       \frac{1 - \cos\theta}{\theta^2}[\mathbf{u}]_\times^2, \qquad
       \mathbf{t}_\Delta = \left(\mathbf{I} + \frac{1 - \cos\theta}{\theta^2}[\mathbf{u}]_\times +
       \frac{\theta - \sin\theta}{\theta^3}[\mathbf{u}]_\times^2\right) \tau \mathbf{v} \f]
*/
void composeTwistExponential(Eigen::Matrix3d &R, Eigen::Vector3d &t, const double *twist, double tau);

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
