// SPDX-License-Identifier: GPL-2.0-or-later
// scene.part in a config: typed once, every bad input a ConfigError naming the file and the key.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <p2pvs/config/DetectConfig.h>
#include <p2pvs/config/ScanConfig.h>
#include <p2pvs/config/SceneConfig.h>
#include <p2pvs/config/ServoConfig.h>

#include "support/ErrorOf.h"

using namespace p2pvs;

namespace
{

std::string dir()
{
  const std::filesystem::path d = std::filesystem::temp_directory_path() / "p2pvs_test_part_config";
  std::filesystem::create_directories(d);
  return d.string();
}

std::string plateMesh()
{
  return std::filesystem::absolute("config/parts/plate.stl").string();
}

//! A render config of the plate with `part` as its scene.part body (after `mesh:`) and `extra` at the top.
std::string write(const std::string &name, const std::string &part, const std::string &extra = "")
{
  const std::string path = dir() + "/" + name + ".yaml";
  std::ofstream(path) << extra << "scene:\n  part:\n" << part;
  return path;
}

const std::string kHoles = "    holes:\n"
                           "      a16: {at: [-45, -20, 0], axis: [0, 0, 1], diameter: 16, depth: 12, through: true}\n"
                           "      d17: {at: [36, 20, 0], axis: [0, 0, 1], diameter: 17, depth: 12, through: true}\n";

std::string plate(const std::string &more = "    target: d17\n", const std::string &unit = "mm")
{
  return "    mesh: " + plateMesh() + "\n    unit: " + unit + "\n" + kHoles + more;
}

std::string errorOf(const std::string &path)
{
  return test::errorOf<ConfigError>([&] { loadRenderConfigFile(path); });
}

} // namespace

TEST(PartConfig, APartIsTheSceneAndItsTargetTheHole)
{
  const std::string path = write("ok", plate("    target: d17\n    pose: [1, 2, 3, 90, 0, 0]\n"));
  const RenderConfig c = loadRenderConfigFile(path);
  ASSERT_TRUE(c.scene.part);
  EXPECT_FALSE(c.scene.wall.enabled);
  EXPECT_TRUE(c.scene.holes.empty());
  ASSERT_EQ(c.scene.part->holes.size(), 2u);
  EXPECT_EQ(c.scene.part->targetHole().name, "d17");
  EXPECT_DOUBLE_EQ(c.scene.part->targetHole().diameter, 0.017);
  // The run's hole is the target in the world: Rz(90 deg) turns the part's (36, 20) mm into (-20, 36) mm.
  EXPECT_NEAR(c.wMh[0][3], 1 - 0.020, 1e-12);
  EXPECT_NEAR(c.wMh[1][3], 2 + 0.036, 1e-12);
  EXPECT_NEAR(c.wMh[2][3], 3, 1e-12);
  EXPECT_NEAR(servoHole(c.scene)->diameter, 0.017, 1e-15);
}

TEST(PartConfig, HolesFromTheMeshAreTheList)
{
  const std::string path = write("from_mesh", "    mesh: " + plateMesh() +
                                                  "\n    unit: mm\n    holes: {from_mesh: {diameter: [10, 30]}}\n"
                                                  "    target: m2\n");
  const RenderConfig c = loadRenderConfigFile(path);
  ASSERT_EQ(c.scene.part->holes.size(), 4u);
  // Sorted by x: a16 (-45), b20 (-15), c16 (10), d17 (36).
  EXPECT_NEAR(c.scene.part->targetHole().diameter, 0.020, 5e-5);
  EXPECT_NEAR(c.scene.part->targetHole().pMh[0][3], -0.015, 1e-4);
}

TEST(PartConfig, PlainFromMeshTakesTheDefaultRange)
{
  const std::string path = write("plain", "    mesh: " + plateMesh() +
                                              "\n    unit: mm\n    holes: from_mesh\n"
                                              "    target: m4\n");
  const RenderConfig c = loadRenderConfigFile(path);
  ASSERT_EQ(c.scene.part->holes.size(), 4u);
  EXPECT_NEAR(c.scene.part->targetHole().diameter, 0.017, 5e-5);
  const std::string bad = write("plain_bad", "    mesh: " + plateMesh() + "\n    unit: mm\n    holes: all\n");
  EXPECT_NE(errorOf(bad).find("key 'scene.part.holes'"), std::string::npos) << errorOf(bad);
}

TEST(PartConfig, BadPartsAreErrorsNamingTheKey)
{
  auto expect = [](const std::string &path, const std::string &key, const std::string &what) {
    const std::string e = errorOf(path);
    EXPECT_NE(e.find(path), std::string::npos) << e;
    EXPECT_NE(e.find("key '" + key + "'"), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  expect(write("unit", plate("    target: d17\n", "inch")), "scene.part.unit", "one of 'mm', 'm'");
  expect(write("nounit", "    mesh: " + plateMesh() + "\n" + kHoles), "scene.part.unit", "missing");
  expect(write("target", plate("    target: e5\n")), "scene.part.target", "one of 'a16', 'd17'");
  expect(write("notarget", plate("")), "scene.part.target", "missing");
  expect(write("missing", "    mesh: nowhere.stl\n    unit: mm\n" + kHoles + "    target: d17\n"), "scene.part.mesh",
         "no such mesh file");
  // A hole declared where the plate has none, and one off the part altogether.
  expect(write("outside", plate("      e5: {at: [0, 0, 0], axis: [0, 0, 1], diameter: 10, depth: 12}\n"
                                "    target: d17\n")),
         "scene.part.holes.e5.at", "the point on its axis at half its depth is inside material");
  expect(write("far", plate("      e5: {at: [500, 0, 0], axis: [0, 0, 1], diameter: 10, depth: 12}\n"
                            "    target: d17\n")),
         "scene.part.holes.e5.at", "no material around it");
  expect(write("chamfer", plate("      e5: {at: [-15, -20, 0], axis: [0, 0, 1], diameter: 20, depth: 12, "
                                "chamfer: [1, 0]}\n    target: d17\n")),
         "scene.part.holes.e5.chamfer", "both positive or both 0");
  expect(write("axis", plate("      e5: {at: [-15, -20, 0], axis: [0, 0, 0], diameter: 20, depth: 12}\n"
                             "    target: d17\n")),
         "scene.part.holes.e5.axis", "a non-zero direction");
  expect(write("limit", plate("    target: d17\n    max_triangles: 1000\n")), "scene.part.mesh",
         "more than the limit of 1000 (scene.part.max_triangles)");
  expect(write("none", "    mesh: " + plateMesh() + "\n    unit: mm\n    holes: {from_mesh: {diameter: [40, 60]}}\n"),
         "scene.part.holes.from_mesh", "none found");
  // One source for each thing: the wall or the part; the part's target or poses.wMh.
  const std::string wall = dir() + "/wall.yaml";
  std::ofstream(wall) << "scene:\n  wall: {size: [1, 1, 0.3]}\n  part:\n" << plate();
  expect(wall, "scene.wall", "no wall keys with scene.part");
  const std::string pose = dir() + "/pose.yaml";
  std::ofstream(pose) << "poses: {wMh: [0, 0, 0, 0, 0, 0]}\nscene:\n  part:\n" << plate();
  expect(pose, "poses.wMh", "no wMh with scene.part");
}

TEST(PartConfig, BadMeshFilesAreErrorsNamingTheFileAndTheKey)
{
  const std::string d = dir();
  auto meshError = [&](const std::string &file, const std::string &content, const std::string &what) {
    std::ofstream(d + "/" + file, std::ios::binary) << content;
    const std::string path =
        write("mesh_" + file, "    mesh: " + file + "\n    unit: mm\n    holes: {from_mesh: {}}\n");
    const std::string e = errorOf(path);
    EXPECT_NE(e.find("key 'scene.part.mesh'"), std::string::npos) << e;
    EXPECT_NE(e.find(d + "/" + file), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  meshError("empty.stl", "", "an empty file");
  meshError("text.obj", "hello, world\n", "");
  // A tetrahedron in binary STL with one coordinate NaN (VTK's OBJ reader reads "nan" as 0; STL keeps the bits).
  {
    const float p[4][3] = {{0, 0, 0}, {10, 0, 0}, {0, std::nanf(""), 0}, {0, 0, 10}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
    std::string stl(80, ' ');
    const std::uint32_t n = 4;
    stl.append(reinterpret_cast<const char *>(&n), 4);
    for (const auto &f : faces) {
      const float normal[3] = {0, 0, 0};
      stl.append(reinterpret_cast<const char *>(normal), 12);
      for (int k = 0; k < 3; ++k)
        stl.append(reinterpret_cast<const char *>(p[f[k]]), 12);
      stl.append(2, '\0');
    }
    meshError("nan.stl", stl, "is not finite");
  }
  meshError("open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n", "open edges");
  meshError("cloud.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n",
            "");
}

TEST(PartConfig, TheInsertionBoreIsTheTargetHolesProfile)
{
  const std::string base = "duration: 5\nservo: {}\nposes: {initial_cMh: [0, 0, 0.5, 0, 0, 0], "
                           "desired_cMh: [0, 0, 0.4, 0, 0, 0]}\ninsertion:\n  depth: 0.01\n"
                           "  tool: {diameter: 0.0165}\n";
  const std::string ok = dir() + "/servo.yaml";
  std::ofstream(ok) << base << "scene:\n  part:\n" << plate();
  const RunSpec run = loadServoConfigFile(ok).run;
  ASSERT_TRUE(run.insertion);
  EXPECT_DOUBLE_EQ(run.insertion->physics.bore.diameter, 0.017);
  EXPECT_DOUBLE_EQ(run.insertion->physics.bore.depth, 0.012);
  EXPECT_DOUBLE_EQ(run.insertion->physics.bore.chamferWidth, 0.0);
  EXPECT_NEAR(run.wMh[0][3], 0.036, 1e-12);
  const std::string bad = dir() + "/servo_bore.yaml";
  std::ofstream(bad) << base << "  bore: {diameter: 0.05}\nscene:\n  part:\n" << plate();
  try {
    loadServoConfigFile(bad);
    ADD_FAILURE() << "a bore size with a part";
  } catch (const ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find("key 'insertion.bore.diameter'"), std::string::npos) << e.what();
  }
}

TEST(PartConfig, TheShippedConfigsLoadForEveryCommand)
{
  for (const char *name : {"flange", "boss_r150", "boss_r50", "plate"}) {
    SCOPED_TRACE(name);
    const std::string base = std::string("config/parts/") + name;
    const DetectConfig detect = loadDetectConfigFile(base + ".yaml", std::nullopt);
    ASSERT_TRUE(detect.render.scene.part);
    // The detector expects the target's diameter.
    EXPECT_DOUBLE_EQ(detect.detector.expectedDiameter, detect.render.scene.part->targetHole().diameter);
    const ScanConfig scan = loadScanConfigFile(base + "_scan.yaml");
    EXPECT_TRUE(scan.render.scene.part);
    const ServoConfigFile servo = loadServoConfigFile(base + "_servo.yaml");
    ASSERT_TRUE(servo.run.scene.part);
    // The servo's hole is the target's, in the world.
    const vpHomogeneousMatrix wMh = servo.run.scene.part->wMh(servo.run.scene.part->target);
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 4; ++j)
        EXPECT_DOUBLE_EQ(servo.run.wMh[i][j], wMh[i][j]);
    EXPECT_EQ(servo.campaign.runs, 100);
  }
}
