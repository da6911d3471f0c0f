// SPDX-License-Identifier: GPL-2.0-or-later
// `camera: {type: pose_stream, ...}` in a servo config: read into PoseStreamCameraSpec, bad values named.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/posestream/PoseStreamSender.h>

#include "support/ErrorOf.h"

using namespace p2pvs;

namespace
{

//! The paper's config with its `camera: ideal` line replaced by `camera`.
std::string withCamera(const std::string &camera, const std::string &extra = "")
{
  std::ifstream in("config/paper_experiment.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::size_t at = text.find("\ncamera: ideal");
  EXPECT_NE(at, std::string::npos);
  text = text.substr(0, at + 1) + camera + "\n" + extra + text.substr(text.find('\n', at + 1) + 1);
  return text;
}

RunSpec load(const std::string &text)
{
  return loadServoConfig(ConfigNode::loadString(text, "stream.yaml")).run;
}

std::string errorOf(const std::string &text)
{
  return test::errorOf<ConfigError>([&] { load(text); });
}

} // namespace

TEST(PoseStreamConfig, ReadsEveryKey)
{
  const RunSpec c = load(withCamera(
      "camera: {type: pose_stream, bind: 192.168.1.3, port: 49160, sender: '192.168.1.20:6000', latency: 0.03}"));
  const PoseStreamCameraSpec *p = std::get_if<PoseStreamCameraSpec>(&c.camera);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->bind, "192.168.1.3");
  EXPECT_EQ(p->port, 49160);
  EXPECT_EQ(p->sender, "192.168.1.20");
  EXPECT_EQ(p->senderPort, 6000);
  EXPECT_EQ(p->latency, 0.03);
  EXPECT_STREQ(cameraName(c.camera), "pose_stream");
}

TEST(PoseStreamConfig, DefaultsAreAllInterfacesAnySenderPortNoLatency)
{
  const RunSpec c = load(withCamera("camera: {type: pose_stream, port: 49160, sender: 10.0.0.5}"));
  const PoseStreamCameraSpec *p = std::get_if<PoseStreamCameraSpec>(&c.camera);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->bind, "0.0.0.0");
  EXPECT_EQ(p->sender, "10.0.0.5");
  EXPECT_EQ(p->senderPort, 0);
  EXPECT_EQ(p->latency, 0);
}

TEST(PoseStreamConfig, NamesTheKeyThatIsWrong)
{
  EXPECT_NE(errorOf(withCamera("camera: pose_stream")).find("camera.port"), std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, sender: 10.0.0.5}")).find("camera.port"),
            std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, port: 0, sender: 10.0.0.5}")).find("camera.port"),
            std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, port: 70000, sender: 10.0.0.5}")).find("camera.port"),
            std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, port: 49160}")).find("camera.sender"), std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, port: 49160, sender: camera.local}")).find("camera.sender"),
            std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, port: 49160, sender: '10.0.0.5:0'}")).find("camera.sender"),
            std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, port: 49160, sender: 10.0.0.5, bind: '0.0.0.0:5'}"))
                .find("camera.bind"),
            std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, port: 49160, sender: 10.0.0.5, latency: -1}"))
                .find("camera.latency"),
            std::string::npos);
  EXPECT_NE(errorOf(withCamera("camera: {type: pose_stream, port: 49160, sender: 10.0.0.5, fps: 30}")).find("fps"),
            std::string::npos);
}

TEST(PoseStreamConfig, TheFusedFilterNeedsACovarianceThatTheStreamDoesNotCarry)
{
  const std::string text = withCamera("camera: {type: pose_stream, port: 49160, sender: 10.0.0.5}");
  const std::size_t at = text.find("\nmeasurement:");
  ASSERT_NE(at, std::string::npos);
  const std::size_t next = text.find('\n', at + 1) + 1;
  const std::string fused = text.substr(0, next) + "  filter: fused\n" + text.substr(next);
  EXPECT_NE(errorOf(fused).find("measurement.filter"), std::string::npos) << errorOf(fused);
}

TEST(PoseStreamConfig, TheRigListensWhereTheConfigSaysAndCountsInTheSummaryHook)
{
  // A free port: bound by a probe, released, then configured (nothing else on the machine takes it meanwhile).
  std::uint16_t port = 0;
  {
    rsi::UdpSocket probe;
    std::string error;
    ASSERT_TRUE(probe.bind({"127.0.0.1", 0}, error)) << error;
    port = probe.localPort();
  }
  const RunSpec c = load(withCamera("camera: {type: pose_stream, bind: 127.0.0.1, port: " + std::to_string(port) +
                                    ", sender: 127.0.0.1}"));
  Rig rig = makeRig(c);
  ASSERT_TRUE(rig.sensor);
  EXPECT_EQ(rig.sensor->name(), "pose_stream");
  ASSERT_TRUE(rig.cameraCounters);
  EXPECT_EQ(rig.robot->name(), "kinematic");
  ASSERT_EQ(rig.logColumns.size(), 3u);
  EXPECT_EQ(rig.logColumns[0], "stream_seq");

  // A second rig on the same port cannot listen: a clear error, not a crash.
  try {
    makeRig(c);
    ADD_FAILURE() << "the port was bound twice";
  } catch (const RigError &e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(port)), std::string::npos) << e.what();
  }

  auto s = posestream::PoseStreamSender::open({"127.0.0.1", port}, {"127.0.0.1", 0});
  ASSERT_TRUE(s.sender) << s.error;
  posestream::PoseMessage m;
  m.t = 1;
  m.found = true;
  m.z = 600;
  m.y = 150;
  ASSERT_TRUE(s.sender->send(m));
  double accepted = 0;
  for (int i = 0; i < 10000 && accepted == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    for (const auto &[name, value] : rig.cameraCounters())
      if (name == "accepted")
        accepted = value;
  }
  EXPECT_EQ(accepted, 1);
  const HoleMeasurement h = rig.sensor->measure(vpHomogeneousMatrix(), 0.5);
  ASSERT_TRUE(h.found);
  EXPECT_NEAR(h.cMh[1][3], 0.15, 1e-12);
  EXPECT_NEAR(h.cMh[2][3], 0.6, 1e-12);
  EXPECT_LE(h.stamp, 0.5);
}
