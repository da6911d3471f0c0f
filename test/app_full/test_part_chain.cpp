// SPDX-License-Identifier: GPL-2.0-or-later
// The whole chain (the Simbody KR120, the rendered D435, the fused filter, the acceleration policy) on a bolt hole of
// the shipped flange, the part believed a few millimetres off: judged by the simulator's truth, the tool ends on the
// right hole of eight alike, within 0.1 mm and 0.05 deg, and under 0.1 mm within 1.5x its time-optimal bound.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <visp3/core/vpThetaUVector.h>

#include "support/ChainTiming.h"
#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/PartPriors.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/ServoLoop.h>

using p2pvs::test::convergedAt;
using p2pvs::test::timeOptimalBound;

namespace
{

namespace fs = std::filesystem;

void replaceOnce(std::string &s, const std::string &from, const std::string &to)
{
  const std::size_t at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

//! config/parts/flange_chain.yaml with `target` the target, written where its relative paths still hold.
std::string chainConfigFor(const std::string &target)
{
  std::ifstream in("config/parts/flange_chain.yaml");
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  const fs::path parts = fs::absolute("config/parts");
  replaceOnce(text, "mesh: flange.stl", "mesh: " + (parts / "flange.stl").string());
  replaceOnce(text, "config: ../kr120r2500pro.yaml", "config: " + (parts / ".." / "kr120r2500pro.yaml").string());
  replaceOnce(text, "target: bolt1", "target: " + target);
  const fs::path dir = fs::temp_directory_path() / ("p2pvs_part_chain_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / ("flange_chain_" + target + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

//! The whole chain on the flange's hole `target`, judged by the truth.
void expectTheChainEndsOnTheHole(const std::string &target)
{
  p2pvs::RunSpec c = p2pvs::loadRunSpecFile(chainConfigFor(target));
  ASSERT_TRUE(c.scene.part);
  ASSERT_TRUE(c.fixture.priors);
  const std::size_t t = c.scene.part->target;
  ASSERT_EQ(c.scene.part->holes[t].name, target);
  // The believed part is off (the config's fixture), well inside the bound, by more than the servo's tolerance.
  ASSERT_GT(c.fixture.error.getTranslationVector().frobeniusNorm(), 1e-3);
  const double bound = timeOptimalBound(c, 1e-4);
  c.duration = c.startDelay + 1.5 * bound + 2.0; // 0.1 mm held for two seconds past 1.5x the bound
  p2pvs::Rig rig = p2pvs::makeRig(c);
  p2pvs::ServoLoop loop(c, *rig.robot, *rig.sensor);
  const p2pvs::ServoSummary s = loop.run();
  EXPECT_EQ(s.status, "ok");
  // Which hole the tool's axis ends on, by the truth: the mouth nearest the line of z_t.
  double across = 0;
  const std::size_t aligned = p2pvs::declaredHoleNearestAxis(c.scene, s.finalWMt, &across);
  EXPECT_EQ(c.scene.part->holes[aligned].name, target);
  EXPECT_LE(across, 1e-4);
  EXPECT_LE(s.finalLateralMm, 0.1);
  EXPECT_LE(s.finalAxisDeg, 0.05);
  const std::optional<double> t01 = convergedAt(s, 1e-4);
  ASSERT_TRUE(t01) << "final max|e| " << s.finalErrorMax << " m";
  EXPECT_LE(*t01, 1.5 * bound) << "bound " << bound << " s";
  std::cout << target << ": lateral " << s.finalLateralMm << " mm, axis " << s.finalAxisDeg << " deg, 0.1 mm at "
            << *t01 << " s, bound " << bound << " s (" << *t01 / bound << "x)\n";
}

} // namespace

TEST(PartChain, OnABoltOfTheFlangeTheToolEndsOnThatHoleWithinATenthOfAMillimetreAndWithinItsBound)
{
  // Not the config's own target: the one named is the one reached, of eight alike.
  expectTheChainEndsOnTheHole("bolt3");
}

TEST(PartChain, OnTheTopBoltWhoseWindowThePartsEdgeCrossesTheAxisIsWithinFiveHundredthsOfADegree)
{
  // bolt7's mouth is 11 mm from the flange's edge, and from the tool's side the camera sees the edge's cylinder: in a
  // window of 3 diameters the wall's fit is one-sided and takes that cylinder's first millimetres, and the axis ended
  // 0.057 deg off, 0.1 mm never reached (docs/parts.md, "Why the upper bolts were off").
  expectTheChainEndsOnTheHole("bolt7");
}

TEST(PartChain, OnTheBlindCentreBoreTheBottomSeenBehindTheLipDoesNotPullTheMouthIn)
{
  // The centre: a 50 mm bore 12 mm deep with a 1 x 45 deg chamfer. Seen from the camera, 0.15 m off the tool's axis,
  // its flat bottom shows behind the near lip within the bore-side depth gate; fitted on its pixel edges instead
  // (the fallback for a rim that fits no gate) the far side's edges lie up the far wall, and the chain ended 0.70 mm
  // off laterally (docs/parts.md, "The centre bore"). The declared depth tells the bottom from the side.
  expectTheChainEndsOnTheHole("centre");
}
