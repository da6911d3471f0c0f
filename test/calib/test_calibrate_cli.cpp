// SPDX-License-Identifier: GPL-2.0-or-later
// `p2pvs calibrate` as a user runs it, on a small dataset drawn here (support/WriteDataset.h): its files, the
// recovered mount and the servo's cMt against the truth, and each bad input refused with exit 2 and nothing written.
#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include <nlohmann/json.hpp>
#include <visp3/core/vpPoseVector.h>
#include <visp3/core/vpRzyxVector.h>

#include "support/CliRunner.h"
#include "support/WriteDataset.h"

namespace fs = std::filesystem;
using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

class CalibrateCli : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    s_dir = tempDir("test_calibrate_cli", "dataset");
    std::mt19937 rng(11);
    const SyntheticCell cell;
    writeDataset(s_dir, cell, spreadViews(cell, 10, rng), 2.0);
    // View 11 sees a bare wall: the target is not found there.
    vpImageIo::write(vpImage<unsigned char>(cell.height, cell.width, 128), (s_dir / "image-11.png").string());
    vpArray2D<double>::saveYAML((s_dir / "pose_rPe_11.yaml").string(), vpPoseVector(0.5, 0, 0.8, 0, 3.1, 0));
  }
  //! A copy of the dataset to break.
  static fs::path copy(const std::string &name)
  {
    const fs::path d = tempDir("test_calibrate_cli", name);
    fs::copy(s_dir, d, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    return d;
  }
  static void expectRefused(const fs::path &data, const std::string &named, const std::string &extra = "")
  {
    const fs::path out = data.parent_path() / (data.filename().string() + "_out");
    fs::remove_all(out);
    const CliRun r = runP2pvs("calibrate " + data.string() + " --out " + out.string() + " --no-plots " + extra);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << "the message should name " << named << ":\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << "something was written";
  }
  static fs::path s_dir;
};

fs::path CalibrateCli::s_dir;

//! "cMt: [x, y, z, a, b, c]" of cMt.yaml as a pose, read with ViSP's Rzyx angles (R = Rz(a) Ry(b) Rx(c)).
vpHomogeneousMatrix cMtOf(const fs::path &file)
{
  std::ifstream f(file);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::smatch m;
  const std::string num = R"(\s*(-?[0-9.eE+-]+)\s*)";
  const std::regex re("\n  cMt: \\[" + num + "," + num + "," + num + "," + num + "," + num + "," + num + "\\]");
  EXPECT_TRUE(std::regex_search(text, m, re)) << text;
  if (m.size() != 7)
    return vpHomogeneousMatrix();
  double v[6];
  for (int i = 0; i < 6; ++i)
    v[i] = std::stod(m[i + 1].str());
  const vpRotationMatrix R(vpRzyxVector(vpMath::rad(v[3]), vpMath::rad(v[4]), vpMath::rad(v[5])));
  return vpHomogeneousMatrix(vpTranslationVector(v[0], v[1], v[2]), R);
}

} // namespace

TEST_F(CalibrateCli, WritesTheMountItsChecksAndTheServosCameraToTool)
{
  const fs::path out = tempDir("test_calibrate_cli", "out"); // exists: the files are moved into it
  // The tool 0.25 m out along the flange's z, turned 90° about it (KUKA a).
  const CliRun r = runP2pvs("calibrate " + s_dir.string() + " --out " + out.string() + " --tool 0,0,0.25,90,0,0");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("poses.cMt: ["), std::string::npos) << r.output;
  for (const char *f : {"eMc.yaml", "eMc.txt", "residuals.csv", "calibration.json", "residuals.png", "cMt.yaml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  const SyntheticCell cell;
  vpPoseVector p;
  ASSERT_TRUE(vpPoseVector::loadYAML((out / "eMc.yaml").string(), p));
  const vpHomogeneousMatrix eMc(p);
  // 10 drawn views, each cMo good to 0.11° (test_drawn.cpp): measured 0.30 mm and 0.022° off, inside the reported
  // 95% region (0.44 mm, 0.046°); the bounds are 1 mm and 0.1°.
  EXPECT_LT(translationErrorMm(eMc, cell.eMc), 1.0);
  EXPECT_LT(rotationErrorDeg(eMc, cell.eMc), 0.1);
  vpHomogeneousMatrix fromTxt;
  std::ifstream txt(out / "eMc.txt");
  fromTxt.load(txt);
  EXPECT_LT(translationErrorMm(fromTxt, eMc), 1e-3);

  const vpHomogeneousMatrix eMt(vpTranslationVector(0, 0, 0.25), vpRotationMatrix(vpRzyxVector(M_PI / 2, 0, 0)));
  const vpHomogeneousMatrix cMt = cMtOf(out / "cMt.yaml");
  const vpHomogeneousMatrix cMtTrue = cell.eMc.inverse() * eMt;
  EXPECT_LT(translationErrorMm(cMt, cMtTrue), 1.2); // the mount's error, moved to the tool
  EXPECT_LT(rotationErrorDeg(cMt, cMtTrue), 0.2);
  // The line is the mount's inverse times the tool, to the digits it is printed with.
  EXPECT_LT(translationErrorMm(cMt, eMc.inverse() * eMt), 0.01);

  std::ifstream jf(out / "calibration.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_EQ(j["views"].size(), 11u);
  EXPECT_FALSE(j["views"][10]["used"].get<bool>());
  EXPECT_EQ(j["views"][10]["refusal"]["name"], "target_not_found");
  EXPECT_EQ(j["residuals"]["per_pose"].size(), 10u);
  EXPECT_EQ(j["uncertainty"]["covariance"].size(), 6u);
  EXPECT_GT(j["uncertainty"]["translation_95_mm"].get<double>(), 0);
  EXPECT_LT(j["park_minus_visp"]["rotation_deg"].get<double>(), 0.05);
  ASSERT_EQ(j["warnings"].size(), 1u) << j["warnings"].dump();
  EXPECT_EQ(j["warnings"][0]["name"], "target_not_found");
  EXPECT_EQ(j["warnings"][0]["index"], 11);
  EXPECT_NE(r.output.find("image-11.png"), std::string::npos) << r.output;
  std::ifstream csv(out / "residuals.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);)
    ++lines;
  EXPECT_EQ(lines, 11);
}

TEST_F(CalibrateCli, AMissingImageIsRefusedByName)
{
  const fs::path d = copy("missing");
  fs::remove(d / "image-3.png");
  expectRefused(d, "image-3.png");
}

TEST_F(CalibrateCli, AnUnreadableImageIsRefusedByName)
{
  const fs::path d = copy("unreadable");
  std::ofstream(d / "image-2.png") << "not a png";
  expectRefused(d, "image-2.png");
}

TEST_F(CalibrateCli, APoseFileThatIsNotASixVectorIsRefusedByName)
{
  const fs::path d = copy("badpose");
  std::ofstream(d / "pose_rPe_4.yaml")
      << "rows: 5\ncols: 1\ndata:\n  - [0.1]\n  - [0.2]\n  - [0.3]\n  - [0]\n  - [0]\n";
  expectRefused(d, "pose_rPe_4.yaml");
}

TEST_F(CalibrateCli, IntrinsicsOfAnotherImageSizeAreRefused)
{
  const fs::path d = copy("intrinsics");
  fs::remove(d / "camera.xml");
  vpXmlParserCamera xml;
  xml.save(SyntheticCell().cam, (d / "camera.xml").string(), "Camera", 640, 480);
  expectRefused(d, "camera.xml");
}

TEST_F(CalibrateCli, FewerThanThreeUsableViewsAreRefused)
{
  const fs::path d = copy("few");
  for (int i = 3; i <= 11; ++i) {
    fs::remove(d / ("image-" + std::to_string(i) + ".png"));
    fs::remove(d / ("pose_rPe_" + std::to_string(i) + ".yaml"));
  }
  expectRefused(d, "at least 3");
}

TEST_F(CalibrateCli, ABadTargetOrOptionIsRefused)
{
  const fs::path d = copy("badtarget");
  std::ofstream(d / "target.yaml") << "kind: chessboard\ncols: 9\nrows: 6\n";
  expectRefused(d, "'square'");
  expectRefused(d, "--chessboard", "--chessboard 9by6 --square 0.03");
  expectRefused(d, "--tool", "--tool 1,2,3");
  expectRefused(d, "--robot-accuracy", "--robot-accuracy 0.7");
  expectRefused(d, "--robot-accuracy", "--robot-accuracy -0.7,0.1");
}

TEST_F(CalibrateCli, TheRobotsStatedAccuracyIsAddedToTheUncertainty)
{
  const fs::path out = tempDir("test_calibrate_cli", "accuracy");
  const CliRun r = runP2pvs("calibrate " + s_dir.string() + " --out " + out.string() +
                            " --no-plots --bootstrap 30 --robot-accuracy 0.74,0.095");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("the robot's stated accuracy"), std::string::npos) << r.output;
  std::ifstream jf(out / "calibration.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  const nlohmann::json &u = j["uncertainty"];
  ASSERT_TRUE(u.contains("robot_accuracy")) << u.dump();
  EXPECT_DOUBLE_EQ(u["robot_accuracy"]["translation_mm"].get<double>(), 0.74);
  EXPECT_DOUBLE_EQ(u["robot_accuracy"]["rotation_deg"].get<double>(), 0.095);
  const nlohmann::json &S = u["covariance"], &B = u["robot_accuracy"]["bootstrap_covariance"],
                       &Y = u["robot_accuracy"]["systematic_covariance"];
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      EXPECT_NEAR(S[a][b].get<double>(), B[a][b].get<double>() + Y[a][b].get<double>(), 1e-15);
  // A 0.74 mm flange error moves the mount by as much: the translation's region grows by at least that.
  EXPECT_GT(u["translation_95_mm"].get<double>(), u["robot_accuracy"]["bootstrap_translation_95_mm"].get<double>());
  EXPECT_GT(std::sqrt(Y[0][0].get<double>() + Y[1][1].get<double>() + Y[2][2].get<double>()), 0.74e-3);
}

TEST_F(CalibrateCli, AnAprilTagBoardDatasetGivesTheMountToo)
{
  const fs::path d = tempDir("test_calibrate_cli", "tags");
  SyntheticCell cell;
  cell.target = tagBoard();
  std::mt19937 rng(12);
  writeDataset(d, cell, spreadViews(cell, 8, rng), 2.0);
  const fs::path out = d.parent_path() / (d.filename().string() + "_out");
  fs::remove_all(out);
  const CliRun r = runP2pvs("calibrate " + d.string() + " --out " + out.string() + " --no-plots --bootstrap 30");
  ASSERT_EQ(r.code, 0) << r.output;
  vpPoseVector p;
  ASSERT_TRUE(vpPoseVector::loadYAML((out / "eMc.yaml").string(), p));
  // 8 views of 24 corners, each cMo good to 0.11° (test_drawn.cpp): the bounds of the chessboard's case.
  EXPECT_LT(translationErrorMm(vpHomogeneousMatrix(p), cell.eMc), 2.0);
  EXPECT_LT(rotationErrorDeg(vpHomogeneousMatrix(p), cell.eMc), 0.2);
  std::ifstream jf(out / "calibration.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  ASSERT_EQ(j["views"].size(), 8u);
  for (const nlohmann::json &v : j["views"]) {
    EXPECT_TRUE(v["used"].get<bool>()) << v.dump();
    EXPECT_EQ(v["tags"].size(), 6u) << v.dump();
    EXPECT_EQ(v["points"], 24);
  }
  EXPECT_EQ(j["target"]["kind"], "apriltag_board");
}

TEST_F(CalibrateCli, RotationsAboutParallelAxesAreRefused)
{
  const fs::path d = tempDir("test_calibrate_cli", "parallel");
  const SyntheticCell cell;
  std::vector<vpHomogeneousMatrix> views; // tilted alike, only rolled about the line of sight
  for (int i = 0; i < 5; ++i)
    views.push_back(viewOf(boardCentre(cell.target) + vpTranslationVector(0.01 * i - 0.02, 0.005 * i, 0), 0.5,
                           vpMath::rad(20), 0.4, vpMath::rad(-30 + 15 * i)));
  writeDataset(d, cell, views, 2.0);
  fs::remove_all(d.parent_path() / (d.filename().string() + "_out"));
  expectRefused(d, d.string() + ": the flange rotations are all about parallel axes");
}
