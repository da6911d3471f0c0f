// SPDX-License-Identifier: GPL-2.0-or-later
// The run's seed draws the rendered camera's noise: a campaign gives each run its own seed, and each run must see
// its own noise, while one seed gives the same frames again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Rig.h>

namespace
{

vpHomogeneousMatrix firstDetection(p2pvs::RunSpec c, unsigned int seed)
{
  c.seed = seed;
  p2pvs::Rig rig = p2pvs::makeRig(c);
  const p2pvs::HoleMeasurement m = rig.sensor->measure(c.wMh * c.initialCMh.inverse(), 0.0);
  EXPECT_TRUE(m.found) << m.reason;
  return m.cMh;
}

double largestDifference(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  double d = 0;
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int k = 0; k < 4; ++k)
      d = std::max(d, std::abs(a[r][k] - b[r][k]));
  return d;
}

} // namespace

TEST(RigSeed, TheRunsSeedDrawsTheCamerasNoise)
{
  const p2pvs::RunSpec c = p2pvs::loadRunSpecFile("config/paper_experiment_full.yaml");
  const vpHomogeneousMatrix one = firstDetection(c, 7), again = firstDetection(c, 7), other = firstDetection(c, 8);
  EXPECT_EQ(largestDifference(one, again), 0.0);
  // The D435's noise is 3 mm per pixel at 0.9 m: another draw moves the mouth's estimate by far more than rounding.
  EXPECT_GT(largestDifference(one, other), 1e-6);
}
