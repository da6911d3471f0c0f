// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <memory>
#include <string>

#include <p2pvs/rsi/Realtime.h>
#include <p2pvs/rsi/RsiPlant.h>
#include <p2pvs/rsi/SimulatedController.h>
#include <p2pvs/sim/Kr120Robot.h>

#include <p2pvs/loop/RunSpec.h>

namespace p2pvs
{

//! `p2pvs rsi-controller`'s run: a simulated KUKA controller in front of the robot of a servo scenario.
struct RsiControllerSpec {
  std::string source = "(in code)"; //!< where it was read from, for messages
  //! The scenario: the robot behind the controller (kinematic or kr120), its start (the TCP that puts the camera at
  //! initial_cMh of the hole) and the hole (wMh), against which the true final alignment is reported.
  RunSpec scenario;
  rsi::ControllerOptions controller; //!< the ETHERNET, POSCORR and POSCORRMON objects, the clock, the faults
  double duration = 60;              //!< s of controller time, then it stops; 0: until stopped
  rsi::RealtimeOptions realtime;     //!< SCHED_FIFO and CPU pinning of the controller's clock thread
};

//! The plant a controller spec names, with the KR120 behind it when there is one.
struct ControllerPlant {
  std::shared_ptr<rsi::RsiPlant> plant; //!< what the simulated controller moves
  const Kr120Robot *kr120 = nullptr; //!< the arm, when the scenario's robot is the KR120 (owned by the plant)
};

/*!
  The scenario's robot at its start as an RSI plant: the kinematic tool, or the Simbody KR120 behind its joint
  servo (Kr120RsiPlant). The base frame of RIst is the scenario's world frame.
  \exception RigError when the KR120 cannot reach the start or the goal; std::invalid_argument for a robot that
  cannot stand behind a simulated controller.
*/
ControllerPlant makeControllerPlant(const RsiControllerSpec &spec);

} // namespace p2pvs
