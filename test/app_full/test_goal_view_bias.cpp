// SPDX-License-Identifier: GPL-2.0-or-later
// The detector's bias at the servo's goal view, on the frames the loop's sensor makes there (the rendered D435, its
// search window, the known diameter): the mean error of the detected hole over seeded noise draws, against the
// simulator's truth. The servo drives the measured pose to its goal, so a constant error of the detection there is
// the chain's final lateral error (docs/breakmap.md#the-whole-chain-on-machined-metal).
#include <gtest/gtest.h>

#include <cstdio>

#include "GoalViewBias.h"

using p2pvs::test::GoalBias;
using p2pvs::test::goalViewBias;

// With no artefact (the matte wall, no chamfer, the camera's default noise) the goal view's frames are unbiased: the
// mean over 40 frames is within the bound for an untilted bore, 0.05 mm, where the frames' own spread
// (about 0.07 mm rms) leaves a standard error of about 0.01 mm.
TEST(GoalViewBias, WithoutArtefactsWithinTheUntiltedBound)
{
  const GoalBias b = goalViewBias("config/insertion_chain.yaml", 20, 3);
  std::printf(
      "  config/insertion_chain.yaml, %d frames: mean (%.3f, %.3f) mm, |mean| %.3f mm, rms %.3f mm, axis %.4f deg\n",
      b.frames, 1e3 * b.cx, 1e3 * b.cy, 1e3 * b.lateral, 1e3 * b.rmsLateral, b.axisDeg);
  ASSERT_GE(b.frames, 38);
  EXPECT_LT(b.lateral, 0.05e-3);
  EXPECT_LT(b.axisDeg, 0.05);
}

// The shipped machined chain's goal view (docs/breakmap.md#the-whole-chain-on-machined-metal): the detector finds
// the hole in the loop's frames there; the bias it prints is what the servo ends with (0.1 mm is the issue's
// acceptance, not met on this preset).
TEST(GoalViewBias, MachinedChamferedMouthIsFoundAtTheGoalView)
{
  const GoalBias b = goalViewBias("config/insertion_chain_machined.yaml", 20, 3);
  std::printf("  config/insertion_chain_machined.yaml, %d frames: mean (%.3f, %.3f) mm, |mean| %.3f mm, rms %.3f mm, "
              "axis %.4f deg\n",
              b.frames, 1e3 * b.cx, 1e3 * b.cy, 1e3 * b.lateral, 1e3 * b.rmsLateral, b.axisDeg);
  ASSERT_GE(b.frames, 38);
  EXPECT_LT(b.axisDeg, 0.05);
}
