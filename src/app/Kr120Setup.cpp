// SPDX-License-Identifier: GPL-2.0-or-later
#include "Kr120Setup.h"

#include <cmath>
#include <filesystem>

#include <visp3/core/vpMath.h>

#include "Kr120Config.h"
#include "ServoLoop.h"

namespace p2pvs
{

Kr120Params loadKr120ParamsNamedIn(const std::string &configFile, const std::string &robotFile)
{
  std::filesystem::path path(robotFile);
  if (path.is_relative())
    path = std::filesystem::path(configFile).parent_path() / path;
  return loadKr120ParamsFile(path.string());
}

std::unique_ptr<Kr120Robot> makeKr120Robot(const ServoConfig &c)
{
  const ConfigNode &opts = *c.robotOptions;
  const std::string file = opts.getString("config", std::string("kr120r2500pro.yaml"));
  opts.finish();
  const Kr120Params params = loadKr120ParamsNamedIn(c.file, file);

  // The goal must be reachable too, or the run is doomed from the start; say so before simulating anything.
  Kr120Model model(params, c.cMt);
  const vpHomogeneousMatrix wMtGoal = c.wMh * c.desiredCMh.inverse() * c.cMt;
  const Kr120IkResult goal = solveIk(model, wMtGoal, Kr120Frame::tool, params.home);
  if (!goal.ok)
    throw ConfigError(c.file + ": key 'poses.desired_cMh' with 'poses.wMh': the KR120 cannot reach the goal (" +
                      goal.reason + ")");
  Kr120IkResult start;
  std::unique_ptr<Kr120Robot> robot =
      Kr120Robot::atPose(params, c.cMt, ServoLoop::initialWMt(c), Kr120Frame::tool, &start);
  if (!robot)
    throw ConfigError(c.file + ": key 'poses.initial_cMh' with 'poses.wMh': the KR120 cannot reach the start (" +
                      start.reason + ")");
  return robot;
}

std::vector<std::string> kr120LogColumns()
{
  std::vector<std::string> cols;
  for (int i = 1; i <= 6; ++i)
    cols.push_back("A" + std::to_string(i));
  for (int i = 1; i <= 6; ++i)
    cols.push_back("A" + std::to_string(i) + "_err");
  cols.insert(cols.end(), {"track_pos", "track_ang", "robot_scale"});
  return cols;
}

std::vector<double> kr120LogValues(const Kr120Robot &robot)
{
  std::vector<double> v;
  for (double q : robot.jointAngles())
    v.push_back(vpMath::deg(q));
  for (double e : robot.trackingError())
    v.push_back(vpMath::deg(e));
  v.push_back(1000 * robot.toolPositionTrackingError());
  v.push_back(vpMath::deg(robot.toolAngleTrackingError()));
  v.push_back(robot.lastDiffIk().commandScale);
  return v;
}

Kr120RunMonitor::Kr120RunMonitor(const Kr120Robot &robot) : m_robot(robot), m_start(robot.jointAngles())
{
  m_minMargin.fill(INFINITY);
  observe();
}

void Kr120RunMonitor::observe()
{
  const JointVector q = m_robot.jointAngles(), e = m_robot.trackingError();
  for (int i = 0; i < 6; ++i) {
    const Kr120Joint &j = m_robot.params().joints[i];
    const double margin = std::min(q[i] - j.qMin, j.qMax - q[i]);
    m_minMargin[i] = std::min(m_minMargin[i], margin);
    m_limitCrossed |= !(margin >= 0);
    m_maxTracking[i] = std::max(m_maxTracking[i], std::abs(e[i]));
  }
  m_maxToolTracking = std::max(m_maxToolTracking, m_robot.toolPositionTrackingError());
}

nlohmann::json Kr120RunMonitor::summary() const
{
  using nlohmann::json;
  json joints = json::array();
  for (int i = 0; i < 6; ++i) {
    const Kr120Joint &j = m_robot.params().joints[i];
    joints.push_back({{"name", j.name},
                      {"min", vpMath::deg(j.qMin)},
                      {"max", vpMath::deg(j.qMax)},
                      {"max_speed", vpMath::deg(j.vMax)},
                      {"start", vpMath::deg(m_start[i])},
                      {"min_margin", vpMath::deg(m_minMargin[i])},
                      {"max_tracking_error", vpMath::deg(m_maxTracking[i])}});
  }
  return {{"joints", joints},
          {"limit_crossed", m_limitCrossed},
          {"max_tool_tracking_error_mm", 1000 * m_maxToolTracking},
          {"units", {{"joints", "deg, deg/s"}}}};
}

} // namespace p2pvs
