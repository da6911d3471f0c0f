// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <Simbody.h>

#include <p2pvs/sim/Kr120Model.h>

namespace p2pvs
{

//! The joint reference of one control cycle: q_ref(t) = q0 + qdot (t - t0), held until the next cycle.
struct JointReference {
  bool active = false; //!< no torque at all while false (the bare arm falls under gravity)
  double t0 = 0;
  JointVector q0{};
  JointVector qdot{};
};

/*!
  Computed-torque joint servo as a Simbody force: tau = M(q) (Kp e + Kd e') + c(q, q') + g(q), the inverse dynamics
  of the very model being integrated, so each joint's error e = q_ref - q obeys e'' + Kd e' + Kp e = 0 between the
  reference's velocity steps. It reads the reference by pointer; whoever changes it must tell the integrator.
*/
class ComputedTorqueServo : public SimTK::Force::Custom::Implementation
{
public:
  ComputedTorqueServo(const Kr120Model::Impl &model, const JointReference &ref, double kp, double kd)
      : m_model(model), m_ref(ref), m_kp(kp), m_kd(kd)
  {
  }

  void calcForce(const SimTK::State &state, SimTK::Vector_<SimTK::SpatialVec> &bodyForces,
                 SimTK::Vector_<SimTK::Vec3> &particleForces, SimTK::Vector &mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State &) const override { return 0; }
  bool dependsOnlyOnPositions() const override { return false; }

  //! The torques the servo applies in this state (realized to Velocity).
  JointVector torques(const SimTK::State &state) const;

private:
  const Kr120Model::Impl &m_model;
  const JointReference &m_ref;
  double m_kp, m_kd;
};

} // namespace p2pvs
