// SPDX-License-Identifier: GPL-2.0-or-later
// The detector's covariance on the simulator's rendered D435 frames, against the simulator's truth: round the view
// the servo holds at the end, over small moves of it and noise draws, its normalised estimation error squared must
// average near its number of degrees of freedom, as on the analytic scene (test/vision/test_covariance.cpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include <visp3/core/vpMath.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/Rig.h>

#include "support/Nees.h"

TEST(RenderedNees, NearItsDimensionRoundTheGoalView)
{
  const p2pvs::RunSpec c = p2pvs::loadRunSpecFile("config/paper_experiment_full.yaml");
  const p2pvs::D435CameraSpec &d = *p2pvs::d435Of(c);
  // The servo's last seconds: the camera within a few millimetres and half a degree of its goal.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> shift(-2e-3, 2e-3), turn(-vpMath::rad(0.5), vpMath::rad(0.5));
  p2pvs::test::NeesSums sums;
  for (unsigned int seed = 1; seed <= 60; ++seed) {
    const vpHomogeneousMatrix cMh =
        vpHomogeneousMatrix(shift(rng), shift(rng), shift(rng), turn(rng), turn(rng), turn(rng)) * c.desiredCMh;
    p2pvs::D435Config d435 = d.d435;
    d435.settings.seed = seed;
    p2pvs::D435HoleSensor sensor(c.scene, d435, d.fps, p2pvs::servoDetectorParams(c, d), d.boreCheckEvery);
    if (!sensor.measure(c.wMh * cMh.inverse(), 0.0).found)
      continue;
    sums.add(p2pvs::test::detectionNees(sensor.lastDetection(), cMh));
  }
  ASSERT_GE(sums.frames, 55);
  std::printf("  goal view, %d frames: mean NEES %.2f (dof 5), position %.2f (3), axis %.2f (2)\n", sums.frames,
              sums.all / sums.frames, sums.position / sums.frames, sums.axis / sums.frames);
  // The analytic scene's band: a factor of two either way.
  EXPECT_GT(sums.all / sums.frames, 2.5);
  EXPECT_LT(sums.all / sums.frames, 10.0);
}
