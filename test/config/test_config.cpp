// SPDX-License-Identifier: GPL-2.0-or-later
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include <visp3/core/vpMath.h>

#include <p2pvs/config/DetectConfig.h>
#include <p2pvs/config/ServoConfig.h>

#include "support/ErrorOf.h"

using p2pvs::ConfigError;
using p2pvs::ConfigNode;

namespace
{

std::string paperConfigText()
{
  std::ifstream in("config/paper_experiment.yaml"); // tests run from the source tree
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The paper's config with one line (matched by a regex) replaced.
std::string broken(const std::string &pattern, const std::string &replacement)
{
  const std::string text = paperConfigText();
  const std::string out = std::regex_replace(text, std::regex(pattern), replacement);
  EXPECT_NE(out, text) << "the pattern " << pattern << " matched nothing";
  return out;
}

std::string errorOf(const std::string &text)
{
  return p2pvs::test::errorOf<ConfigError>(
      [&] { p2pvs::loadServoConfig(ConfigNode::loadString(text, "broken.yaml")); });
}

} // namespace

TEST(ServoConfig, ThePapersConfigHasTheValuesOfSectionFour)
{
  const p2pvs::RunSpec c = p2pvs::loadServoConfig(ConfigNode::loadString(paperConfigText(), "paper")).run;
  EXPECT_DOUBLE_EQ(c.tau, 0.004);
  EXPECT_DOUBLE_EQ(c.vMax, 0.05);
  EXPECT_DOUBLE_EQ(c.wMax, vpMath::rad(40));
  ASSERT_TRUE(std::holds_alternative<p2pvs::BetaPolicySpec>(c.policy));
  EXPECT_DOUBLE_EQ(std::get<p2pvs::BetaPolicySpec>(c.policy).betaP, 0.001);
  EXPECT_DOUBLE_EQ(std::get<p2pvs::BetaPolicySpec>(c.policy).betaR, 0.001);
  EXPECT_DOUBLE_EQ(c.startDelay, 4.0);
  EXPECT_DOUBLE_EQ(c.duration, 40.0);
  EXPECT_NEAR(c.initialCMh[2][3], 0.9, 1e-15);
  EXPECT_NEAR(c.desiredCMh[1][3], 0.15, 1e-15);
  EXPECT_NEAR(c.cMt[1][3], 0.15, 1e-15);
  EXPECT_TRUE(std::holds_alternative<p2pvs::KinematicSpec>(c.robot));
  EXPECT_TRUE(std::holds_alternative<p2pvs::IdealCameraSpec>(c.camera));
}

struct BrokenCase {
  const char *what;
  const char *pattern;
  const char *replacement;
  const char *mustMention; // the key (or part of the message) the error has to name
};

class BrokenConfig : public ::testing::TestWithParam<BrokenCase>
{
};

TEST_P(BrokenConfig, IsRejectedWithAMessageNamingTheFileAndTheKey)
{
  const BrokenCase &b = GetParam();
  const std::string msg = errorOf(broken(b.pattern, b.replacement));
  ASSERT_FALSE(msg.empty()) << b.what << ": accepted";
  EXPECT_NE(msg.find("broken.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find(b.mustMention), std::string::npos) << b.what << ": " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    ADozenAndMore, BrokenConfig,
    ::testing::Values(
        BrokenCase{"tau not a number", "tau: 0.004", "tau: fast", "'servo.tau'"},
        BrokenCase{"negative v_max", "v_max: 0.05", "v_max: -0.05", "'servo.v_max'"},
        BrokenCase{"zero w_max", "w_max: 40.0", "w_max: 0", "'servo.w_max'"},
        BrokenCase{"misspelt top-level key", "duration: 40.0", "durration: 40.0", "'durration'"},
        BrokenCase{"unknown key in servo", "  tau: 0.004", "  tau: 0.004\n  gain: 2", "'servo.gain'"},
        BrokenCase{"pose with five numbers", "initial_cMh: \\[0.11, 0.005, 0.9, 0, 8, 27\\]",
                   "initial_cMh: [0.11, 0.005, 0.9, 0, 8]", "'poses.initial_cMh'"},
        BrokenCase{"pose with a word", "desired_cMh: \\[0, 0.15", "desired_cMh: [zero, 0.15", "'poses.desired_cMh'"},
        BrokenCase{"unknown control form", "form: pseudo_inverse_tool", "form: pseudo", "locked_roll_5x5"},
        BrokenCase{"unknown robot", "robot: kinematic", "robot: kuka", "'robot'"},
        BrokenCase{"option a mode does not take", "camera: ideal", "camera: {type: ideal, fps: 30}", "'camera.fps'"},
        BrokenCase{"start after the end", "start_delay: 4.0", "start_delay: 50.0", "'start_delay'"},
        BrokenCase{"zero beta", "beta_p: 0.001", "beta_p: 0", "'servo.saturation.beta_p'"},
        BrokenCase{"unknown policy", "type: beta ", "type: pid ", "'servo.saturation.type'"},
        BrokenCase{"servo section missing", "servo:", "servo_settings:", "'servo'"},
        BrokenCase{"hole behind the camera", "initial_cMh: \\[0.11, 0.005, 0.9", "initial_cMh: [0.11, 0.005, -0.9",
                   "'poses.initial_cMh'"},
        BrokenCase{"fractional seed", "seed: 1 ", "seed: 1.5 ", "'seed'"},
        BrokenCase{"list instead of a number", "tolerance: 0.0001", "tolerance: [0.0001]", "'tolerance'"},
        BrokenCase{"timeout shorter than the stop", "timeout: 5.0", "timeout: 0.1", "'measurement.timeout'"},
        BrokenCase{"negative max age", "max_age: 0.1", "max_age: -1", "'measurement.max_age'"},
        BrokenCase{"a frame rate the D435 has not", "camera: ideal", "camera: {type: d435, fps: 45}", "'camera.fps'"},
        BrokenCase{"a negative search window", "camera: ideal", "camera: {type: d435, search_window: -1}",
                   "'camera.search_window'"},
        BrokenCase{"a search window smaller than the hole", "camera: ideal", "camera: {type: d435, search_window: 0.5}",
                   "'camera.search_window'"},
        BrokenCase{"a bore check every zero frames", "camera: ideal", "camera: {type: d435, bore_check_every: 0}",
                   "'camera.bore_check_every'"},
        BrokenCase{"a D435 option misspelt", "camera: ideal", "camera: {type: d435, nosie: false}", "'camera.nosie'"},
        BrokenCase{"not YAML", "servo:", "servo: [unclosed", "not valid YAML"}));

TEST(ServoConfig, ATopLevelThatIsNotAMappingOrAMissingFileIsAClearError)
{
  EXPECT_NE(errorOf("- 1\n- 2\n").find("mapping"), std::string::npos);
  try {
    p2pvs::loadRunSpecFile("no/such/file.yaml");
    FAIL() << "accepted a missing file";
  } catch (const ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find("no/such/file.yaml"), std::string::npos);
  }
}

TEST(ServoConfig, AnEndlessOrHugeFileIsAClearErrorNotAllTheMemory)
{
  // /dev/zero never ends: the loader reads one byte past its cap and stops there.
  try {
    p2pvs::loadServoConfigFile("/dev/zero");
    FAIL() << "accepted /dev/zero";
  } catch (const ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: larger than"), std::string::npos) << e.what();
  }
  // Text one byte past the cap, whatever it holds, is refused before it is parsed.
  const std::string huge = paperConfigText() + std::string(ConfigNode::kMaxConfigBytes, '#');
  EXPECT_NE(errorOf(huge).find("larger than"), std::string::npos);
  EXPECT_EQ(errorOf(paperConfigText() + "#"), ""); // a comment more changes nothing
}

TEST(ServoConfig, AKeyThatIsAListOrAMappingIsAConfigError)
{
  // YAML allows `? [x]` or `{[x]: 1}`: such a key is named with its line, not YAML's own exception.
  EXPECT_NE(errorOf(paperConfigText() + "? [a, b]\n: 1\n").find("a key at the top level (line "), std::string::npos);
  const std::string inServo = broken("servo:\n", "servo:\n  {x: 1}: 2\n");
  EXPECT_NE(errorOf(inServo).find("a key in 'servo' (line "), std::string::npos) << errorOf(inServo);
  EXPECT_NE(errorOf(inServo).find("is a mapping: expected a plain name"), std::string::npos) << errorOf(inServo);
}

TEST(ServoConfig, ModesAreAStringOrAMappingWithAType)
{
  const std::string text = broken("robot: kinematic", "robot: {type: kinematic}");
  EXPECT_TRUE(std::holds_alternative<p2pvs::KinematicSpec>(p2pvs::loadServoConfig(ConfigNode::loadString(text, "x")).run.robot));
  const std::string minimal =
      "servo: {}\nposes: {initial_cMh: [0, 0, 1, 0, 0, 0], desired_cMh: [0, 0, 0.5, 0, 0, 0]}\n";
  const p2pvs::RunSpec c = p2pvs::loadServoConfig(ConfigNode::loadString(minimal, "minimal")).run;
  EXPECT_TRUE(std::holds_alternative<p2pvs::IdealCameraSpec>(c.camera));
  EXPECT_EQ(c.form, p2pvs::ControlForm::PseudoInverseTool);
}

TEST(ServoConfig, TheD435SearchWindowIsOnByDefaultAndCanBeTurnedOff)
{
  const std::string minimal =
      "servo: {}\nposes: {initial_cMh: [0, 0, 1, 0, 0, 0], desired_cMh: [0, 0, 0.5, 0, 0, 0]}\n";
  const p2pvs::RunSpec on =
      p2pvs::loadServoConfig(ConfigNode::loadString(minimal + "camera: {type: d435}\n", "on")).run;
  ASSERT_TRUE(p2pvs::d435Of(on));
  EXPECT_EQ(p2pvs::d435Of(on)->searchWindow, 3);
  const p2pvs::RunSpec off =
      p2pvs::loadServoConfig(ConfigNode::loadString(minimal + "camera: {type: d435, search_window: 0}\n", "off")).run;
  EXPECT_EQ(p2pvs::d435Of(off)->searchWindow, 0);
}

// The detector is told the matcher's disparity step for the covariance (docs/detector.md#the-depths-two-roundings):
// from the `detector` section for recorded frames, else from the rendered camera's settings.
TEST(DetectConfig, TheDisparityStepComesFromTheDetectorSectionOrTheRenderedCamera)
{
  EXPECT_EQ(p2pvs::loadDetectorParams(ConfigNode::loadString("{}", "d.yaml")).noise.disparityStep, 0.0);
  EXPECT_EQ(
      p2pvs::loadDetectorParams(ConfigNode::loadString("{disparity_step: 0.03125}", "d.yaml")).noise.disparityStep,
      0.03125);
  EXPECT_THROW(p2pvs::loadDetectorParams(ConfigNode::loadString("{disparity_step: 0.9}", "d.yaml")), ConfigError);
  const std::string path = testing::TempDir() + "detect_disparity_step.yaml";
  std::ofstream(path) << "camera: {type: d435, disparity_step: 0.03125}\n";
  EXPECT_EQ(p2pvs::loadDetectConfigFile(path, std::nullopt).detector.noise.disparityStep, 0.03125);
  std::ofstream(path) << "camera: {type: d435, disparity_step: 0.03125}\ndetector: {disparity_step: 0}\n";
  EXPECT_EQ(p2pvs::loadDetectConfigFile(path, std::nullopt).detector.noise.disparityStep, 0.0);
  std::ofstream(path) << "camera: {type: d435}\n";
  EXPECT_EQ(p2pvs::loadDetectConfigFile(path, std::nullopt).detector.noise.disparityStep, 0.0);
}
