// SPDX-License-Identifier: GPL-2.0-or-later
#include "Kr120TestConfig.h"

#include <cmath>
#include <stdexcept>

#include <visp3/core/vpRotationMatrix.h>
#include <yaml-cpp/yaml.h>

namespace p2pvs::test
{

namespace
{
constexpr double deg = M_PI / 180;

std::array<double, 3> vec3(const YAML::Node &n)
{
  if (!n || !n.IsSequence() || n.size() != 3)
    throw std::runtime_error("kr120 test config: expected a 3-vector");
  return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
}

// KUKA (x, y, z, a, b, c): R = Rz(a) Ry(b) Rx(c).
vpHomogeneousMatrix pose(const YAML::Node &n)
{
  std::array<double, 3> t = vec3(n["xyz"]), abc = vec3(n["abc_deg"]);
  vpRotationMatrix R(vpRzyxVector(abc[0] * deg, abc[1] * deg, abc[2] * deg));
  return vpHomogeneousMatrix(vpTranslationVector(t[0], t[1], t[2]), R);
}
} // namespace

Kr120Params loadKr120TestParams(const std::string &path)
{
  YAML::Node y = YAML::LoadFile(path);
  Kr120Params p;
  p.wMb = pose(y["base"]);
  p.gravity = vec3(y["gravity"]);
  for (int i = 0; i < 6; ++i) {
    YAML::Node j = y["joints"][i];
    Kr120Joint &jt = p.joints[i];
    jt.name = j["name"].as<std::string>();
    jt.origin = vec3(j["origin"]);
    jt.axis = vec3(j["axis"]);
    jt.qMin = j["limits_deg"][0].as<double>() * deg;
    jt.qMax = j["limits_deg"][1].as<double>() * deg;
    jt.vMax = j["max_speed_deg_s"].as<double>() * deg;
    jt.aMax = j["max_accel_deg_s2"].as<double>() * deg;
    YAML::Node l = y["links"][i];
    p.links[i].name = l["name"].as<std::string>();
    p.links[i].mass = l["mass"].as<double>();
    p.links[i].com = vec3(l["com"]);
    p.links[i].inertia = vec3(l["inertia"]);
  }
  p.l6Mflange = pose(y["flange"]);
  p.flangeMf = pose(y["tool0"]);
  p.fMc = pose(y["camera_mount"]);
  p.payloadMass = y["payload"]["mass"].as<double>();
  p.payloadCom = vec3(y["payload"]["com"]);
  p.servo.naturalFrequency = 2 * M_PI * y["servo"]["natural_frequency_hz"].as<double>();
  p.servo.dampingRatio = y["servo"]["damping_ratio"].as<double>();
  p.diffIk.singularThreshold = y["diff_ik"]["singular_threshold"].as<double>();
  p.diffIk.dampingMax = y["diff_ik"]["damping_max"].as<double>();
  p.diffIk.limitMargin = y["diff_ik"]["limit_margin_deg"].as<double>() * deg;
  p.ik.maxIterations = y["ik"]["max_iterations"].as<int>();
  p.ik.positionTolerance = y["ik"]["position_tolerance"].as<double>();
  p.ik.angleTolerance = y["ik"]["angle_tolerance_deg"].as<double>() * deg;
  p.ik.restarts = y["ik"]["restarts"].as<int>();
  p.integrator.method = y["integrator"]["method"].as<std::string>();
  p.integrator.step = y["integrator"]["step"].as<double>();
  p.integrator.accuracy = y["integrator"]["accuracy"].as<double>();
  for (int i = 0; i < 6; ++i)
    p.home[i] = y["home_deg"][i].as<double>() * deg;
  return p;
}

vpHomogeneousMatrix paperCMt()
{
  return vpHomogeneousMatrix(0, 0.15, 0, 0, 0, 0);
}

} // namespace p2pvs::test
