// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/features/SaturationPolicy.h>
#include <p2pvs/sim/HoleSensor.h>
#include <p2pvs/sim/Robot.h>

#include <p2pvs/loop/RunSpec.h>
#include <p2pvs/loop/SafetyEnvelope.h>

namespace p2pvs
{

//! What happened in one control cycle: the row of log.csv.
struct CycleRecord {
  double t = 0;                    //!< s from the start of the run
  bool servoActive = false;        //!< after start_delay
  bool detected = false;           //!< the cycle had a measurement
  vpColVector e;                   //!< the servo's error (from the measurement), m; zeros without one
  vpColVector eTrue;               //!< the same distances from the true pose, m
  vpHomogeneousMatrix cMhTrue;     //!< the true hole pose, in the camera frame where cMt puts it (docs/calibration.md)
  vpHomogeneousMatrix cMhMeasured; //!< the measurement the servo used; the last one used while detected is false
  vpColVector toolTwist;           //!< commanded tool twist (m/s, rad/s), tool frame
  vpColVector toolAcc;             //!< its change since the previous cycle over tau (m/s^2, rad/s^2)
  vpColVector measuredTwist;       //!< tool twist the robot actually made over the previous cycle
  bool rejected = false;           //!< the raw correction was not finite and was replaced by zero
  double measurementAge = -1;      //!< s since the frame behind the measurement used (-1: none yet)
  bool fresh = false;              //!< a new frame arrived this cycle
  bool outlier = false;            //!< that frame was rejected as a pose jump
  bool lost = false;               //!< no usable measurement: the tool decelerates or rests
  std::string robotMessage;        //!< the robot's reason when it did not execute as asked
  SafetyMargins safety;            //!< the envelope's margins at the cycle's start, and its scale of the twist
};

//! summary.json's content.
struct ServoSummary {
  bool converged = false;           //!< the true max|e| stayed under `tolerance` until the end of the run
  std::optional<double> tConverged; //!< s after the servo starts, for the config's tolerance
  std::vector<std::pair<double, std::optional<double>>> tConvergedAt; //!< (tolerance, time) for 1 cm, 1 mm, 0.1 mm
  double tolerance = 0;        //!< m, the config's convergence threshold on max|e|
  double finalErrorMax = 0;    //!< m, true error at the end
  double finalLateralMm = 0;   //!< mm, true distance of the hole mouth from the tool axis at the end (desired: 0)
  double finalAxisDeg = 0;     //!< deg, true angle between the tool's z and the hole axis at the end
  double finalDepthMm = 0;     //!< mm, true stand-off error along the tool axis at the end
  double maxVNorm = 0;         //!< m/s, commanded
  double maxWNorm = 0;         //!< rad/s, commanded
  double maxAccNorm = 0;       //!< m/s^2, commanded translational acceleration
  double maxAngAccNorm = 0;    //!< rad/s^2, commanded rotational acceleration
  double maxMeasuredVNorm = 0; //!< m/s, of the tool twist the robot actually made
  double maxMeasuredWNorm = 0; //!< rad/s, of the tool twist the robot actually made
  unsigned int cycles = 0;     //!< control cycles run
  //! Non-finite raw corrections replaced by zero (`docs/policies.md#non-finite-corrections`).
  unsigned int rejectedCorrections = 0;
  unsigned int cyclesWithoutMeasurement = 0; //!< cycles the servo had no usable measurement
  unsigned int outliers = 0;                 //!< frames rejected as pose jumps (MeasurementTracker)
  unsigned int limitViolations = 0;          //!< cycles whose command was over a speed (or, capped, acceleration) limit
  std::string status = "ok";                 //!< "ok", or why the run ended early
  SafetyReport safety;                       //!< the safety envelope over the run (docs/safety.md)
  vpHomogeneousMatrix finalWMt;              //!< the tool's true pose in the world at the end (not in summary.json)
};

//! The true alignment of the tool against the hole, from the poses: lateral and depth errors (m), axis angle (rad).
struct Alignment {
  double lateral = 0; //!< m, distance in the tool's x-y plane between the hole and where it should be
  double depth = 0;   //!< m, |error| along the tool's z
  double axis = 0;    //!< rad, angle between the hole's z and the desired one, both seen from the tool
};
/*!
  Compares the hole seen from the tool, tMh = wMt^-1 wMh, with the goal tMh* = cMt^-1 cdMh of `c` (desired_cMh).
*/
Alignment alignmentError(const vpHomogeneousMatrix &wMt, const vpHomogeneousMatrix &wMh, const RunSpec &c);

//! The policy the spec names, with the spec's control period and speed caps.
std::unique_ptr<SaturationPolicy> makeSaturationPolicy(const RunSpec &spec);

/*!
  The closed loop of the design card, once per tau: the sensor measures the hole from the camera's true pose, the
  point-to-plane servo gives the raw correction, the saturation policy the cycle's tool twist, the robot moves.
  The loop only composes: every equation lives in src/features.
*/
class ServoLoop
{
public:
  //! Drives `robot` from `sensor`'s measurements as `config` says; all three must outlive the loop.
  ServoLoop(const RunSpec &config, Robot &robot, HoleSensor &sensor);
  /*!
    Runs duration / tau + 1 cycles (the robot holds still before start_delay), or stops early when the hole has been
    lost for the measurement timeout (status "lost"). `onCycle`, when given, sees each cycle's record.
  */
  ServoSummary run(const std::function<void(const CycleRecord &)> &onCycle = {});

  //! The true hole pose over time, for the ground truth (default: the config's static wMh).
  void setHoleTrajectory(HoleTrajectory wMh) { m_wMhAt = std::move(wMh); }

private:
  const RunSpec &m_config;
  Robot &m_robot;
  HoleSensor &m_sensor;
  HoleTrajectory m_wMhAt;
};

} // namespace p2pvs
