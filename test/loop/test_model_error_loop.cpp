// SPDX-License-Identifier: GPL-2.0-or-later
// robot.model_error in the loop: the controller's nominal kinematics moves the real KR120 blind to the stand-off
// and it lands off by what the two models predict; the visual servo, which looks at the hole, still converges.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/FeedForwardMove.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/ServoLoop.h>

namespace p2pvs
{
namespace
{

// The paper's experiment on the KR120 (config/paper_experiment_kr120.yaml's poses), with the uncalibrated arm of
// docs/insertion.md when `withError`.
RunSpec paperOnKr120(bool withError)
{
  std::string text = R"(
servo: {}
poses:
  initial_cMh: [0.11, 0.005, 0.9, 0, 8, 27]
  desired_cMh: [0, 0.15, 0.6, 0, 0, 0]
  cMt: [0, 0.15, 0, 0, 0, 0]
  wMh: [2.4, 0, 0.6, -90, 0, -90]
robot:
  type: kr120
  config: kr120r2500pro.yaml
)";
  if (withError)
    text += R"(
  model_error:
    joint_offsets_deg: [0.02, -0.02, 0.02, -0.03, 0.03, -0.03]
    origin_errors_mm: {A2: [0.3, 0, 0], A3: [0.5, 0, 0.2], A4: [-0.4, 0, 0.2]}
    joint_compliance: [1.0e-7, 2.0e-7, 2.0e-7, 1.0e-6, 1.0e-6, 1.0e-6]
)";
  return loadServoConfig(ConfigNode::loadString(text, "config/model_error_test.yaml")).run;
}

double distance(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  return (a.getTranslationVector() - b.getTranslationVector()).frobeniusNorm();
}

vpHomogeneousMatrix standOff(const RunSpec &c)
{
  return c.wMh * (c.cMt.inverse() * c.desiredCMh).inverse();
}

TEST(ModelErrorLoop, TheConfigKeysReachTheSimulatedArm)
{
  const RunSpec c = paperOnKr120(true);
  const Kr120Spec &k = std::get<Kr120Spec>(c.robot);
  EXPECT_TRUE(k.modelError.any());
  EXPECT_NEAR(k.modelError.jointOffsets[3], -0.03 * M_PI / 180, 1e-12);
  EXPECT_NEAR(k.modelError.originErrors[2][2], 0.2e-3, 1e-12);
  EXPECT_DOUBLE_EQ(k.modelError.jointCompliance[1], 2e-7);
  EXPECT_FALSE(std::get<Kr120Spec>(paperOnKr120(false).robot).modelError.any());
  EXPECT_THROW(loadServoConfig(ConfigNode::loadString(
                   "servo: {}\nposes: {initial_cMh: [0, 0, 1, 0, 0, 0], desired_cMh: [0, 0, 0.5, 0, 0, 0]}\nrobot: "
                   "{type: kr120, model_error: {joint_offsets_deg: [0, 0, "
                   "5, 0, 0, 0]}}",
                   "config/bad.yaml")),
               ConfigError);
  EXPECT_THROW(loadServoConfig(ConfigNode::loadString(
                   "servo: {}\nposes: {initial_cMh: [0, 0, 1, 0, 0, 0], desired_cMh: [0, 0, 0.5, 0, 0, 0]}\nrobot: "
                   "{type: kr120, model_error: {origin_errors_mm: {A7: [0, "
                   "0, 0]}}}",
                   "config/bad.yaml")),
               ConfigError);
}

TEST(ModelErrorLoop, ABlindMoveToTheStandOffLandsOffByWhatTheModelsPredict)
{
  for (bool withError : {false, true}) {
    const RunSpec c = paperOnKr120(withError);
    Rig rig = makeRig(c);
    const FeedForwardResult r = feedForwardMove(*rig.robot, rig.believedWMt, standOff(c), c.tau, c.vMax, c.wMax, 60.0);
    ASSERT_TRUE(r.reached);
    const auto &kr = dynamic_cast<const Kr120Robot &>(*rig.robot);
    const double miss = distance(kr.wMt(), standOff(c));
    // At rest on its last reference, the real arm stands where its static model puts those joint angles.
    const JointVector q = kr.referenceAngles();
    const double predicted = distance(kr.simulatedModel().wMtAtRest(q), kr.model().wMt(q));
    std::printf("model error %s: blind move to the stand-off lands %.3f mm off (models predict %.3f mm)\n",
                withError ? "on" : "off", miss * 1e3, predicted * 1e3);
    if (!withError) {
      EXPECT_LT(miss, 0.05e-3);
      continue;
    }
    // Uncalibrated large arms miss by 1-3 mm (docs/insertion.md); the loop adds only the servo's settling.
    EXPECT_GT(predicted, 0.5e-3);
    EXPECT_LT(predicted, 5e-3);
    EXPECT_NEAR(miss, predicted, 0.1e-3);
  }
}

TEST(ModelErrorLoop, TheServoStillConvergesOnTheRealArm)
{
  const RunSpec c = paperOnKr120(true);
  Rig rig = makeRig(c);
  ServoLoop loop(c, *rig.robot, *rig.sensor);
  const ServoSummary s = loop.run();
  std::printf("servo with model error: status %s, final max|e| %.2e m, lateral %.3f mm, axis %.4f deg\n",
              s.status.c_str(), s.finalErrorMax, s.finalLateralMm, s.finalAxisDeg);
  EXPECT_EQ(s.status, "ok");
  // The camera sees the hole: the real tool ends at the goal as closely as the config's tolerance asks.
  EXPECT_LT(s.finalErrorMax, c.tolerance);
  EXPECT_LT(s.finalLateralMm, 0.1);
}

} // namespace
} // namespace p2pvs
