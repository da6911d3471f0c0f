// SPDX-License-Identifier: GPL-2.0-or-later
#include "RunSetup.h"

#include <p2pvs/sim/KinematicRobot.h>

#include "D435HoleSensor.h"
#include "Kr120Setup.h"
#include "ServoLoop.h"

namespace p2pvs
{

std::unique_ptr<Robot> makeRobot(const ServoConfig &c)
{
  if (c.robot == "kinematic")
    return std::make_unique<KinematicRobot>(ServoLoop::initialWMt(c));
  if (c.robot == "kr120")
    return makeKr120Robot(c);
  throw ConfigError(c.file + ": key 'robot': '" + c.robot + "' is not available in this build");
}

std::unique_ptr<HoleSensor> makeSensor(const ServoConfig &c)
{
  if (c.camera == "ideal")
    return std::make_unique<IdealHoleSensor>(c.wMh);
  if (c.camera == "d435")
    return std::make_unique<D435HoleSensor>(c.scene, c.d435, c.cameraFps, servoDetectorParams(c), c.boreCheckEvery);
  throw ConfigError(c.file + ": key 'camera': '" + c.camera + "' is not available in this build");
}

HoleDetectorParams servoDetectorParams(const ServoConfig &c)
{
  HoleDetectorParams p = detectorParamsFor(c.scene, c.d435);
  p.searchWindowDiameters = c.searchWindow;
  return p;
}

} // namespace p2pvs
