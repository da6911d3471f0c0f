// SPDX-License-Identifier: GPL-2.0-or-later
#include "JointServo.h"

#include "Kr120ModelImpl.h"

namespace p2pvs
{

using namespace SimTK;

JointVector ComputedTorqueServo::torques(const State &state) const
{
  JointVector tau{};
  if (!m_ref.active)
    return tau;
  const JointVector q = m_model.jointAngles(state);
  const JointVector u = m_model.jointSpeeds(state);
  const double dt = state.getTime() - m_ref.t0;
  Vector udot(m_model.matter.getNumMobilities(), 0.0);
  for (int i = 0; i < 6; ++i) {
    double e = m_ref.q0[i] + m_ref.qdot[i] * dt - q[i];
    double edot = m_ref.qdot[i] - u[i];
    udot[m_model.matter.getMobilizedBody(m_model.bodies[i]).getFirstUIndex(state)] = m_kp * e + m_kd * edot;
  }
  Vector_<SpatialVec> gravity;
  m_model.gravityBodyForces(state, gravity);
  Vector residual;
  m_model.matter.calcResidualForceIgnoringConstraints(state, Vector(), gravity, udot, residual);
  for (int i = 0; i < 6; ++i)
    tau[i] = residual[m_model.matter.getMobilizedBody(m_model.bodies[i]).getFirstUIndex(state)];
  return tau;
}

void ComputedTorqueServo::calcForce(const State &state, Vector_<SpatialVec> &, Vector_<Vec3> &,
                                    Vector &mobilityForces) const
{
  if (!m_ref.active)
    return;
  const JointVector tau = torques(state);
  for (int i = 0; i < 6; ++i)
    mobilityForces[m_model.matter.getMobilizedBody(m_model.bodies[i]).getFirstUIndex(state)] += tau[i];
}

} // namespace p2pvs
