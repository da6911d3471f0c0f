// SPDX-License-Identifier: GPL-2.0-or-later
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include <cmath>

#include <visp3/core/vpMath.h>

#include <p2pvs/config/SceneConfig.h>

#include "support/ErrorOf.h"

using namespace p2pvs;

namespace
{

std::string sceneText()
{
  std::ifstream in("config/scene.yaml"); // tests run from the source tree
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string edited(const std::string &pattern, const std::string &replacement)
{
  const std::string text = sceneText();
  const std::string out = std::regex_replace(text, std::regex(pattern), replacement);
  EXPECT_NE(out, text) << "the pattern " << pattern << " matched nothing";
  return out;
}

RenderConfig load(const std::string &text)
{
  return loadRenderConfig(ConfigNode::loadString(text, "scene.yaml"));
}

std::string errorOf(const std::string &text)
{
  return test::errorOf<ConfigError>([&] { load(text); });
}

} // namespace

TEST(SceneConfig, TheShippedSceneLoadsWithTheHoleAtWMh)
{
  const RenderConfig c = load(sceneText());
  ASSERT_EQ(c.scene.holes.size(), 1u);
  EXPECT_DOUBLE_EQ(c.scene.holes[0].diameter, 0.05);
  EXPECT_DOUBLE_EQ(c.scene.holes[0].depth, 0.15);
  const vpHomogeneousMatrix hMs = c.scene.holes[0].wMh.inverse() * c.scene.wall.wMs;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(hMs[i][j], i == j ? 1.0 : 0.0, 1e-12) << "a hole at the face centre, untilted";
  EXPECT_TRUE(c.scene.floor.enabled);
  // The floor is 1 m below the hole (y down) and faces up (-y).
  EXPECT_NEAR(c.scene.floor.wMf[1][3], 1.0, 1e-12);
  EXPECT_NEAR(c.scene.floor.wMf[1][2], -1.0, 1e-12);
  EXPECT_EQ(c.scene.clutter.size(), 1u);
  EXPECT_EQ(c.d435.camera.width, 848u);
  EXPECT_TRUE(c.d435.settings.noise && c.d435.settings.stereoShadow && c.d435.settings.leftBand);
}

TEST(SceneConfig, ATiltedHoleKeepsItsFrameAndTheWallFollows)
{
  const RenderConfig c = load(edited("tilt: \\[0, 0\\]              # the axis", "tilt: [10, -5]  # the axis"));
  const Hole &h = c.scene.holes[0];
  const vpHomogeneousMatrix sMh = c.scene.wall.wMs.inverse() * h.wMh;
  EXPECT_NEAR(sMh[2][3], 0.0, 1e-12) << "the mouth is on the face";
  EXPECT_NEAR(sMh[2][2], std::cos(vpMath::rad(10)) * std::cos(vpMath::rad(5)), 1e-9);
  EXPECT_NEAR(h.wMh[0][3], 0.0, 1e-12);
}

TEST(SceneConfig, ASecondHoleIsOnTheFaceWhereAsked)
{
  const RenderConfig c = load(edited("enabled: false", "enabled: true"));
  ASSERT_EQ(c.scene.holes.size(), 2u);
  const vpHomogeneousMatrix sMh = c.scene.wall.wMs.inverse() * c.scene.holes[1].wMh;
  EXPECT_NEAR(sMh[0][3], 0.3, 1e-12);
  EXPECT_NEAR(sMh[2][3], 0.0, 1e-12);
}

TEST(SceneConfig, ImpossibleGeometryAndTyposNameTheKey)
{
  EXPECT_NE(errorOf(edited("depth: 0.15 ", "depth: 0.45 ")).find("deeper than the wall"), std::string::npos);
  EXPECT_NE(errorOf(edited("depth: 0.15 ", "depth: 0.45 ")).find("'scene'"), std::string::npos);
  EXPECT_NE(errorOf(edited("diameter: 0.05", "diameter: -0.05")).find("'scene.hole.diameter'"), std::string::npos);
  EXPECT_NE(errorOf(edited("hole_at: \\[0.0, 0.0\\]", "hole_at: [0.59, 0.0]")).find("off the wall"), std::string::npos);
  EXPECT_NE(errorOf(edited("colour: \\[0.92", "color: [0.92")).find("'scene.wall.color'"), std::string::npos);
  EXPECT_NE(errorOf(edited("resolution: 848x480", "resolution: 800x600")).find("'camera.resolution'"),
            std::string::npos);
  EXPECT_NE(errorOf(edited("shape: box ", "shape: sphere ")).find("'scene.clutter.1.shape'"), std::string::npos);
  EXPECT_NE(errorOf(edited("range: \\[0.3, 3.0\\]", "range: [3.0, 0.3]")).find("'camera.range'"), std::string::npos);
}

TEST(SceneConfig, MaterialsChamferAndAngleNoise)
{
  // The shipped scene: matte everywhere, no chamfer, no angle term: the defaults of the typed structs.
  const RenderConfig plain = load(sceneText());
  EXPECT_EQ(plain.scene.wall.material, Material{});
  EXPECT_FALSE(plain.scene.holes[0].boreMaterial);
  EXPECT_EQ(plain.scene.holes[0].chamfer, Hole::Chamfer{});
  EXPECT_FALSE(hasActiveMaterial(plain.scene));
  EXPECT_EQ(plain.d435.settings.angleNoise, AngleNoise::None);

  std::string text = edited("material: matte ", "material: machined ");
  text = std::regex_replace(text, std::regex("width: 0 "), "width: 0.001 ");
  text = std::regex_replace(text, std::regex("angle: 45 "), "angle: 30 ");
  text = std::regex_replace(text, std::regex("# material: bore_deep"), "material: bore_deep");
  text = std::regex_replace(text, std::regex("smear_jump: 0.02 "), "angle_noise: ahn\n  smear_jump: 0.02 ");
  const RenderConfig c = load(text);
  EXPECT_EQ(c.scene.wall.material, materialPreset(MaterialPreset::Machined));
  ASSERT_TRUE(c.scene.holes[0].boreMaterial);
  EXPECT_EQ(*c.scene.holes[0].boreMaterial, materialPreset(MaterialPreset::BoreDeep));
  EXPECT_DOUBLE_EQ(c.scene.holes[0].chamfer.width, 0.001);
  EXPECT_NEAR(c.scene.holes[0].chamfer.angle, vpMath::rad(30), 1e-15);
  EXPECT_TRUE(hasActiveMaterial(c.scene));
  EXPECT_EQ(c.d435.settings.angleNoise, AngleNoise::Ahn);

  EXPECT_NE(errorOf(edited("material: matte ", "material: shiny ")).find("'scene.wall.material'"), std::string::npos);
  EXPECT_NE(errorOf(edited("angle: 45 ", "angle: 90 ")).find("'scene.hole.chamfer.angle'"), std::string::npos);
  EXPECT_NE(errorOf(edited("width: 0 ", "width: 0.2 ")).find("chamfer is deeper than the bore"), std::string::npos);
}
