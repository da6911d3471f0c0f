// SPDX-License-Identifier: GPL-2.0-or-later
// The detector's covariance against the truth of the analytic scene: over many viewpoints and noise draws, its
// normalised estimation error squared must average near its number of degrees of freedom.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <visp3/core/vpMath.h>

#include <p2pvs/vision/HoleDetector.h>

#include "support/Nees.h"
#include "support/SyntheticDepth.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

//! Random viewpoints of the servo's range (0.5 to 1 m, up to 0.2 m aside, turned up to 15 deg), one noise draw
//! each, on a hole tilted by tiltDeg.
NeesSums neesOverViewpoints(int frames, double tiltDeg, std::uint32_t seed)
{
  SyntheticHole hole;
  const double tilt = vpMath::rad(tiltDeg);
  hole.axis = Eigen::Vector3d(0, std::sin(tilt), std::cos(tilt));
  const SyntheticScene scene{{hole}};
  const CameraIntrinsics K;
  HoleDetector detector;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(0.5, 1.0), l(0.0, 0.2), angle(-15, 15);
  NeesSums sums;
  int tries = 0;
  while (sums.frames < frames && ++tries < 4 * frames) {
    const vpHomogeneousMatrix wMc = scanPose(d(rng), l(rng), angle(rng), angle(rng));
    if (!holeInView(hole, wMc, K, 20))
      continue;
    SensorEffects e;
    e.seed = rng();
    const HoleDetection det = detector.detect(renderDepth(scene, wMc, K, e), K);
    if (!det.found)
      continue;
    EXPECT_EQ(det.covariance.getRows(), 6u);
    sums.add(detectionNees(det, wMc.inverse() * holePose(hole)));
  }
  std::printf("  %.0f deg bore, %d frames: mean NEES %.2f (dof 5), position %.2f (3), axis %.2f (2)\n", tiltDeg,
              sums.frames, sums.all / sums.frames, sums.position / sums.frames, sums.axis / sums.frames);
  return sums;
}

} // namespace

TEST(HoleDetectorCovariance, NeesNearItsDimensionOnANormalHole)
{
  const NeesSums s = neesOverViewpoints(100, 0, 7);
  ASSERT_GE(s.frames, 90);
  // A covariance that is right gives a mean of 5; a factor of two either way is what the detector's systematic
  // errors (pixel edges, one rim per view) are allowed, a covariance off by more misleads a filter that fuses it.
  EXPECT_GT(s.all / s.frames, 2.5);
  EXPECT_LT(s.all / s.frames, 10.0);
}

TEST(HoleDetectorCovariance, NeesNearItsDimensionOnATiltedBore)
{
  // 12 degrees: the axis and, where the cylinder is found, the mouth come from the bore's cylinder, with that fit's
  // covariance; frames where it is not found carry the wide cone of the axis's search.
  const NeesSums s = neesOverViewpoints(100, 12, 11);
  ASSERT_GE(s.frames, 90);
  EXPECT_GT(s.all / s.frames, 2.5);
  EXPECT_LT(s.all / s.frames, 10.0);
}
