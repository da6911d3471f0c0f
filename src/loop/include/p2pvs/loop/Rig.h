// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <p2pvs/sim/CameraModel.h>
#include <p2pvs/sim/D435.h>
#include <p2pvs/sim/HoleSensor.h>
#include <p2pvs/sim/Kr120Params.h>
#include <p2pvs/sim/Robot.h>
#include <p2pvs/sim/Scene.h>
#include <p2pvs/vision/HoleDetection.h>
#include <p2pvs/vision/HoleDetectorParams.h>

#include "RigError.h"
#include <p2pvs/loop/D435Coverage.h>
#include <p2pvs/loop/Kr120Rig.h>
#include <p2pvs/loop/KukaRsiRobot.h>
#include <p2pvs/loop/RunSpec.h>

namespace p2pvs
{

//! The last depth frame of a rendered camera, with its camera model.
struct DepthView {
  const DepthImage *depth = nullptr;   //!< the frame, owned by the sensor, overwritten at its next frame
  const CameraModel *camera = nullptr; //!< the camera that rendered it, owned by the sensor
  //! What the detector found in that frame, owned by the sensor; with priors (`fixture:`) only, else null.
  const HoleDetection *detection = nullptr;
  const HolePriors *priors = nullptr; //!< the priors it was told then, owned by the sensor; null without
};

//! What a rendered camera counted over a run (for benches and summaries).
struct SensorCounters {
  int frames = 0;     //!< frames rendered and searched
  int boreChecks = 0; //!< frames whose detection fitted the bore's cylinder
};

/*!
  The robot and the sensor a RunSpec names, built, with the hooks that the log, the summary and the video need of
  them. The factory knows the concrete types, so no caller has to: a hook that does not apply is empty.
*/
struct Rig {
  std::unique_ptr<Robot> robot;       //!< the spec's robot, at the tool pose that puts the camera at initial_cMh
  std::unique_ptr<HoleSensor> sensor; //!< the spec's camera: the ideal sensor, or the D435 and the hole detector
  //! The tool pose the controller believes in: its nominal kinematics of its joint readings (the KR120 under a
  //! model error is elsewhere; the kinematic robot is where it believes).
  std::function<vpHomogeneousMatrix()> believedWMt;

  std::vector<std::string> logColumns;                  //!< extra log.csv columns of this robot (KR120: joints)
  std::function<void(std::vector<double> &)> logValues; //!< their values this cycle, appended
  std::unique_ptr<JointMonitor> joints;                 //!< joint limits and tracking over the run (arms)
  std::function<ArmDrawing()> arm;                      //!< the arm's links now (arms)
  std::function<DepthView()> depth;                     //!< the last depth frame (rendered cameras)
  std::function<SensorCounters()> sensorCounters;       //!< (rendered cameras)
  //! Primitives that move with time (an occluder, the robot's links), drawn into each rendered frame.
  std::function<void(std::function<std::vector<Primitive>(double t)>)> setMovingPrimitives;
  //! How much of each frame is rendered (rendered cameras): WholeImage when the whole depth is wanted (a video).
  std::function<void(D435Coverage)> setCoverage;
  //! Robots on a link (kuka_rsi): waits for the controller before the loop starts; empty: up, else why not.
  std::function<std::string()> connect;
  //! Robots on a link: the flag (a signal handler's) on which they stop sending corrections.
  std::function<void(const std::atomic<bool> *)> setStopRequest;
  //! Robots on a link: what they sent and the link statistics.
  std::function<KukaRsiReport()> rsiReport;
  //! Named counts of a camera outside the simulation (the pose stream's datagrams), for the summary.
  std::function<std::vector<std::pair<std::string, double>>()> cameraCounters;
};

/*!
  Builds the rig of a spec: the robot at the pose that puts the camera at initial_cMh, and the sensor. With the
  pose_stream camera a simulated robot is held to the wall clock (WallClockRobot).
  \exception RigError when the KR120 cannot reach the start or the goal, or the pose stream's address cannot be bound.
*/
Rig makeRig(const RunSpec &spec);

//! The detector settings of the spec's d435 camera: the scene's hole, the camera's noise, its search window.
HoleDetectorParams servoDetectorParams(const RunSpec &spec, const D435CameraSpec &camera);

} // namespace p2pvs
