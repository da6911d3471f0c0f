// SPDX-License-Identifier: GPL-2.0-or-later
// `robot: {type: kuka_rsi}` and the rsi-controller's config, read by the config room: the shipped files load, the
// values land where they belong, bad values are refused with the key named.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <variant>

#include <p2pvs/config/RsiConfig.h>
#include <p2pvs/config/ServoConfig.h>

namespace p2pvs
{
namespace
{

std::string readFile(const std::string &path)
{
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

//! config/rsi/servo_rsi.yaml with one line replaced.
ServoConfigFile servoWith(const std::string &from, const std::string &to)
{
  std::string text = readFile("config/rsi/servo_rsi.yaml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos)
    text.replace(at, from.size(), to);
  return loadServoConfig(ConfigNode::loadString(text, "config/rsi/servo_rsi.yaml"));
}

TEST(RsiConfig, TheShippedServoConfigIsAKukaRsiRobotOnTheServosPeriod)
{
  const RunSpec spec = loadRunSpecFile("config/rsi/servo_rsi.yaml");
  const KukaRsiSpec *k = kukaRsiOf(spec);
  ASSERT_NE(k, nullptr);
  EXPECT_STREQ(robotName(spec.robot), "kuka_rsi");
  EXPECT_EQ(k->endpoint.listen.port, 49152);
  EXPECT_EQ(k->endpoint.sensorType, "ImFree");
  EXPECT_DOUBLE_EQ(k->endpoint.cyclePeriod, spec.tau);
  EXPECT_DOUBLE_EQ(k->maxCumulativeRotation, M_PI / 2);
  // The same poses as the paper's experiment.
  const RunSpec paper = loadRunSpecFile("config/paper_experiment.yaml");
  EXPECT_EQ(spec.initialCMh, paper.initialCMh);
  EXPECT_EQ(spec.desiredCMh, paper.desiredCMh);
  EXPECT_EQ(spec.wMh, paper.wMh);
}

TEST(RsiConfig, TheShippedCellConfigIsAKukaOverRsiFedByAPoseStream)
{
  // config/rsi/servo_rsi_pose_stream.yaml: both halves of a real cell outside p2pvs.
  const RunSpec spec = loadRunSpecFile("config/rsi/servo_rsi_pose_stream.yaml");
  const KukaRsiSpec *k = kukaRsiOf(spec);
  ASSERT_NE(k, nullptr);
  const auto *stream = std::get_if<PoseStreamCameraSpec>(&spec.camera);
  ASSERT_NE(stream, nullptr);
  // The robot listens where the shipped ETHERNET object sends, on the controller's clock, under SCHED_FIFO.
  const std::string ethernet = readFile("config/rsi/p2pvs_rsi_ethernet.xml");
  EXPECT_NE(ethernet.find("<PORT>" + std::to_string(k->endpoint.listen.port) + "</PORT>"), std::string::npos);
  EXPECT_NE(ethernet.find("<SENTYPE>" + k->endpoint.sensorType + "</SENTYPE>"), std::string::npos);
  EXPECT_EQ(k->endpoint.listen.host, "0.0.0.0");
  EXPECT_NE(k->endpoint.controller.host, "127.0.0.1"); // a controller on the RSI network, not this PC
  EXPECT_DOUBLE_EQ(k->endpoint.cyclePeriod, spec.tau);
  EXPECT_GT(k->endpoint.realtime.fifoPriority, 0);
  // The localiser: another machine, on a port of its own (not the RSI port).
  EXPECT_NE(stream->sender, "127.0.0.1");
  EXPECT_NE(stream->port, k->endpoint.listen.port);
  EXPECT_EQ(stream->bind, "0.0.0.0");
  EXPECT_EQ(spec.measurement.filter, MeasurementFilter::None);
  // A 30 Hz stream may lose a message without the servo stopping.
  EXPECT_GT(spec.measurement.maxAge, 2.0 / 30);
  // The task is the paper's: the same goal and tool.
  const RunSpec paper = loadRunSpecFile("config/paper_experiment.yaml");
  EXPECT_EQ(spec.desiredCMh, paper.desiredCMh);
  EXPECT_EQ(spec.cMt, paper.cMt);
}

TEST(RsiConfig, BadRobotValuesAreRefusedWithTheirKey)
{
  const auto refused = [](const std::string &from, const std::string &to, const std::string &key) {
    try {
      servoWith(from, to);
      ADD_FAILURE() << "accepted: " << to;
    } catch (const ConfigError &e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused("host: 0.0.0.0", "host: robot.local", "robot.listen.host");
  refused("port: 49152", "port: 0", "robot.listen.port");
  refused("sentype: ImFree", "sentype: \"Im Free\"", "robot.sentype");
  refused("link_lost_after: 0.1 ", "link_lost_after: 0.004 ", "robot.link_lost_after");
  refused("max_cumulative_translation: 0.5", "max_cumulative_translation: -1", "robot.max_cumulative_translation");
  refused("cpu: -1", "cpu: -1\n  typo_key: 1", "typo_key");
}

TEST(RsiConfig, TheShippedControllerConfigsLoadTheirScenarios)
{
  const RsiControllerSpec c = loadRsiControllerConfigFile("config/rsi/controller.yaml");
  EXPECT_TRUE(std::holds_alternative<KinematicSpec>(c.scenario.robot));
  EXPECT_EQ(c.controller.sensor.port, 49152);
  EXPECT_EQ(c.controller.ipocStep, 4u);
  EXPECT_EQ(c.controller.timeout, 100u);
  EXPECT_DOUBLE_EQ(c.controller.posCorr.upperX, 500);
  const RsiControllerSpec k = loadRsiControllerConfigFile("config/rsi/controller_kr120.yaml");
  EXPECT_TRUE(std::holds_alternative<Kr120Spec>(k.scenario.robot));
  // The KR120 servo config's hole is the controller scenario's.
  EXPECT_EQ(loadRunSpecFile("config/rsi/servo_rsi_kr120.yaml").wMh, k.scenario.wMh);
}

TEST(RsiConfig, AControllerFaultInSecondsBecomesCycles)
{
  std::string text = readFile("config/rsi/controller.yaml");
  text.replace(text.find("silent_from: 0 "), 15, "silent_from: 2 ");
  text.replace(text.find("silent_for: 0 "), 14, "silent_for: 0.5");
  text.replace(text.find("scenario: ../paper_experiment.yaml"), 34, "scenario: ../config/paper_experiment.yaml");
  const RsiControllerSpec c = loadRsiControllerConfig(ConfigNode::loadString(text, "config/x.yaml"));
  EXPECT_EQ(c.controller.faults.silentFrom, 500u);
  EXPECT_EQ(c.controller.faults.silentCycles, 125u);
}

} // namespace
} // namespace p2pvs
