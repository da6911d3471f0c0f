// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <memory>

#include <p2pvs/sim/HoleSensor.h>
#include <p2pvs/sim/Robot.h>
#include <p2pvs/vision/HoleDetectorParams.h>

#include "ServoConfig.h"

namespace p2pvs
{

//! The robot the config's `robot` mode names, at the pose that puts the camera at initial_cMh.
std::unique_ptr<Robot> makeRobot(const ServoConfig &c);
//! The hole sensor the config's `camera` mode names.
std::unique_ptr<HoleSensor> makeSensor(const ServoConfig &c);
//! The detector settings of the servo's d435 camera: the scene's hole, the camera's noise, its search window.
HoleDetectorParams servoDetectorParams(const ServoConfig &c);

} // namespace p2pvs
