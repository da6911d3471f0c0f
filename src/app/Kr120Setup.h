// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <p2pvs/sim/Kr120Robot.h>

#include "ServoConfig.h"

namespace p2pvs
{

/*!
  `robot: kr120` of a servo config: the options mapping (`config`: the robot file, relative to the servo config's
  folder; default kr120r2500pro.yaml) and the start configuration from inverse kinematics, so that the camera sits
  at poses.initial_cMh of the hole at poses.wMh. Throws ConfigError when the start or the goal has no IK solution.
*/
std::unique_ptr<Kr120Robot> makeKr120Robot(const ServoConfig &config);

//! The robot file a config names (relative to that config's folder), loaded and checked.
Kr120Params loadKr120ParamsNamedIn(const std::string &configFile, const std::string &robotFile);

//! The extra log.csv columns of a KR120 run (joint angles and tracking errors in deg, tool tracking error in mm).
std::vector<std::string> kr120LogColumns();
std::vector<double> kr120LogValues(const Kr120Robot &robot);

//! Watches a run for summary.json: joint limits, the closest approach to them, the largest tracking errors.
class Kr120RunMonitor
{
public:
  explicit Kr120RunMonitor(const Kr120Robot &robot);
  void observe();
  nlohmann::json summary() const;
  bool limitCrossed() const { return m_limitCrossed; }

private:
  const Kr120Robot &m_robot;
  JointVector m_start{}, m_minMargin{}, m_maxTracking{};
  double m_maxToolTracking = 0;
  bool m_limitCrossed = false;
};

} // namespace p2pvs
