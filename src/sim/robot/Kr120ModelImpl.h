// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <Simbody.h>

#include <p2pvs/sim/Kr120Model.h>

#include "JointServo.h"

namespace p2pvs
{

//! The Simbody side of Kr120Model, shared by the model's queries and the simulation in Kr120Robot.
struct Kr120Model::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::array<SimTK::MobilizedBodyIndex, 6> bodies;
  std::array<double, 6> masses{};       //!< including the payload on link_6
  std::array<SimTK::Vec3, 6> comInBody; //!< idem
  SimTK::Vec3 gravity;
  SimTK::Transform X_6flange, X_6f, X_6c, X_6t; //!< frames rigid on link_6
  mutable SimTK::State scratch;
  JointReference servoRef; //!< read by the servo force; owned here so it outlives it
  const ComputedTorqueServo *servo = nullptr;

  const SimTK::MobilizedBody &link6() const { return matter.getMobilizedBody(bodies[5]); }

  void setJoints(SimTK::State &s, const JointVector &q) const;
  void setJoints(SimTK::State &s, const JointVector &q, const JointVector &qdot) const;
  JointVector jointAngles(const SimTK::State &s) const;
  JointVector jointSpeeds(const SimTK::State &s) const;

  //! Gravity as spatial body forces (Ground first), for inverse dynamics. Needs Stage::Position.
  void gravityBodyForces(const SimTK::State &s, SimTK::Vector_<SimTK::SpatialVec> &out) const;
  vpHomogeneousMatrix wMt(const SimTK::State &s) const; //!< Needs Stage::Position
  vpMatrix toolJacobian(const SimTK::State &s) const;   //!< Needs Stage::Position
  SimTK::Vec6 toolTwist(const SimTK::State &s) const;   //!< (v, w) in t; needs Stage::Velocity
};

vpHomogeneousMatrix toVisp(const SimTK::Transform &X);
SimTK::Transform toSimbody(const vpHomogeneousMatrix &M);

} // namespace p2pvs
