// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/config/RsiConfig.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <visp3/core/vpMath.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/rsi/Telegram.h>
#include <p2pvs/rsi/UdpSocket.h>

namespace p2pvs
{

namespace
{

//! `{host: 127.0.0.1, port: 49152}`: a numeric IPv4 address; port 0 only where `anyPort` (any port of that host).
rsi::UdpAddress readAddress(const ConfigNode &parent, const std::string &key, const rsi::UdpAddress &fallback,
                            bool anyPort)
{
  const ConfigNode n = parent.childOrEmpty(key);
  rsi::UdpAddress a;
  a.host = n.getString("host", fallback.host);
  const int port = n.getInt("port", fallback.port, Bounds::range(anyPort ? 0 : 1, 65535));
  a.port = static_cast<std::uint16_t>(port);
  sockaddr_in check;
  if (!rsi::makeSocketAddress(a, check))
    n.fail("host", "a numeric IPv4 address (e.g. 192.168.1.3), never a name that needs a resolver");
  n.finish();
  return a;
}

std::string readType(const ConfigNode &n, const std::string &key, const std::string &fallback)
{
  const std::string s = n.getString(key, fallback);
  rsi::TelegramType t;
  if (!rsi::TelegramType::make(s, t))
    n.fail(key, "1 to 31 letters, digits, '_' or '-' (the SENTYPE of the RSI configuration)");
  return s;
}

std::uint64_t readCount(const ConfigNode &n, const std::string &key, std::uint64_t fallback)
{
  return static_cast<std::uint64_t>(n.getInt(key, static_cast<int>(fallback), Bounds::nonNegative()));
}

rsi::FaultPlan readFaults(const ConfigNode &f, double cycle)
{
  rsi::FaultPlan p;
  p.dropTelegramEvery = readCount(f, "drop_telegram_every", p.dropTelegramEvery);
  p.dropReplyEvery = readCount(f, "drop_reply_every", p.dropReplyEvery);
  p.duplicateEvery = readCount(f, "duplicate_every", p.duplicateEvery);
  p.wrongIpocEvery = readCount(f, "wrong_ipoc_every", p.wrongIpocEvery);
  p.garbageEvery = readCount(f, "garbage_every", p.garbageEvery);
  p.oversizedEvery = readCount(f, "oversized_every", p.oversizedEvery);
  p.delayEvery = readCount(f, "delay_every", p.delayEvery);
  p.delaySeconds = f.getDouble("delay", p.delaySeconds, Bounds::nonNegative(), "s");
  const double silentFrom = f.getDouble("silent_from", 0.0, Bounds::nonNegative(), "s");
  const double silentFor = f.getDouble("silent_for", 0.0, Bounds::nonNegative(), "s");
  p.silentFrom = static_cast<std::uint64_t>(std::llround(silentFrom / cycle));
  p.silentCycles = static_cast<std::uint64_t>(std::llround(silentFor / cycle));
  p.seed = readCount(f, "seed", p.seed);
  f.finish();
  return p;
}

} // namespace

KukaRsiSpec readKukaRsi(const ConfigNode &o, double tau)
{
  KukaRsiSpec k;
  rsi::EndpointOptions &e = k.endpoint;
  e.cyclePeriod = tau;
  e.listen = readAddress(o, "listen", e.listen, false);
  e.controller = readAddress(o, "controller", e.controller, true);
  e.sensorType = readType(o, "sentype", e.sensorType);
  e.lateReplyAfter = o.getDouble("late_reply_after", e.lateReplyAfter, Bounds::positive(), "s");
  e.linkLostAfter = o.getDouble("link_lost_after", e.linkLostAfter, Bounds::positive(), "s");
  if (e.linkLostAfter <= tau)
    o.fail("link_lost_after", "more than one cycle (servo.tau = " + std::to_string(tau) + " s)");
  e.firstTelegramTimeout =
      o.getDouble("first_telegram_timeout", e.firstTelegramTimeout, Bounds::nonNegative(), "s (0: wait for ever)");
  e.decimals = o.getInt("decimals", e.decimals, Bounds::range(3, 9));
  e.realtime.fifoPriority = o.getInt("fifo_priority", e.realtime.fifoPriority, Bounds::range(0, 99));
  e.realtime.cpu = o.getInt("cpu", e.realtime.cpu, Bounds::range(-1, 1023));
  k.periodTolerance = o.getDouble("period_tolerance", k.periodTolerance, Bounds{0.0, 10.0, true});
  k.maxCumulativeTranslation =
      o.getDouble("max_cumulative_translation", k.maxCumulativeTranslation, Bounds::positive(), "m");
  k.maxCumulativeRotation = vpMath::rad(
      o.getDouble("max_cumulative_rotation", vpMath::deg(k.maxCumulativeRotation), Bounds{0.0, 180.0, true}, "deg"));
  o.finish();
  return k;
}

RsiControllerSpec loadRsiControllerConfig(const ConfigNode &root)
{
  RsiControllerSpec s;
  s.source = root.file();
  std::filesystem::path scenario(root.getString("scenario"));
  if (scenario.is_relative())
    scenario = std::filesystem::path(root.file()).parent_path() / scenario;
  s.scenario = loadRunSpecFile(scenario.string());
  if (kukaRsiOf(s.scenario))
    root.fail("scenario", "a servo config whose robot is kinematic or kr120 (the robot behind the controller)");
  s.duration = root.getDouble("duration", s.duration, Bounds::nonNegative(), "s (0: until stopped)");

  rsi::ControllerOptions &c = s.controller;
  c.sensor = readAddress(root, "sensor", c.sensor, false);
  c.listen = readAddress(root, "listen", c.listen, true);
  c.sensorType = readType(root, "sentype", c.sensorType);
  c.robotType = readType(root, "robot_type", c.robotType);
  c.cyclePeriod = root.getDouble("cycle", c.cyclePeriod, Bounds{0.0, 1.0, true}, "s");
  c.wallPeriod = root.getDouble("wall_period", c.wallPeriod, Bounds::range(0, 1), "s (0: the cycle itself)");
  c.ipocStart = static_cast<std::uint64_t>(
      root.getDouble("ipoc_start", static_cast<double>(c.ipocStart), Bounds::range(0, 9.0e15)));
  c.ipocStep =
      static_cast<std::uint64_t>(root.getInt("ipoc_step", static_cast<int>(c.ipocStep), Bounds::range(1, 1000)));
  c.timeout = static_cast<std::uint64_t>(root.getInt("timeout", static_cast<int>(c.timeout), Bounds::range(1, 100000)));
  c.holdOn = root.getBool("hold_on", c.holdOn);
  c.decimals = root.getInt("precision", c.decimals, Bounds::range(1, 9));
  s.realtime.fifoPriority = root.getInt("fifo_priority", s.realtime.fifoPriority, Bounds::range(0, 99));
  s.realtime.cpu = root.getInt("cpu", s.realtime.cpu, Bounds::range(-1, 1023));

  const ConfigNode pc = root.childOrEmpty("poscorr");
  rsi::PosCorrLimits &l = c.posCorr;
  const auto range = [&](const std::string &key, double &lo, double &hi) {
    const std::vector<double> v = pc.getVector(key, 2, std::vector<double>{lo, hi}, "[lower, upper] (mm)");
    if (!(v[0] <= 0 && v[1] >= 0))
      pc.fail(key, "[lower, upper] with lower <= 0 <= upper (mm)");
    lo = v[0];
    hi = v[1];
  };
  range("x", l.lowerX, l.upperX);
  range("y", l.lowerY, l.upperY);
  range("z", l.lowerZ, l.upperZ);
  l.maxRotAngle = pc.getDouble("max_rotation", l.maxRotAngle, Bounds::range(0, 180), "deg");
  pc.finish();
  const ConfigNode mon = root.childOrEmpty("poscorrmon");
  c.posCorrMon.maxTrans = mon.getDouble("max_translation", c.posCorrMon.maxTrans, Bounds::nonNegative(), "mm (0: off)");
  c.posCorrMon.maxRotAngle =
      mon.getDouble("max_rotation", c.posCorrMon.maxRotAngle, Bounds::range(0, 180), "deg (0: off)");
  mon.finish();
  c.faults = readFaults(root.childOrEmpty("faults"), c.cyclePeriod);
  root.finish();
  return s;
}

RsiControllerSpec loadRsiControllerConfigFile(const std::string &path)
{
  return loadRsiControllerConfig(ConfigNode::loadFile(path));
}

} // namespace p2pvs
