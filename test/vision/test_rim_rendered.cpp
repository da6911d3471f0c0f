// SPDX-License-Identifier: GPL-2.0-or-later
// The rim points themselves against the renderer's ground-truth mouth, at the servo's goal view
// (config/paper_experiment_full.yaml: 0.6 m ahead, 0.15 m beside the optical axis), where the camera sees the bore's
// side behind the lower half of the mouth: over noise draws and sub-pixel shifts of the view, the points there must
// lie on the mouth's circle on average. A bias there that depends on the noise does not average out over frames, and
// the servo ends that far off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "support/RimResiduals.h"

using namespace p2pvs;

namespace
{

test::HalfResiduals residualsAtTheGoal(bool noise, int frames)
{
  const Scene scene = test::renderedWall();
  const CameraIntrinsics K = test::detectorIntrinsics(d435Camera());
  const HoleDetectorParams params;
  D435Settings settings;
  settings.noise = noise;
  SimulatedD435 camera(scene, d435Camera(), settings);
  // Shifts of up to a pixel footprint (1.4 mm) across the view, on a 7 x 7 lattice: the grid's pattern round the
  // mouth changes from one to the next, the depth noise's bias would not.
  return test::rimResidualsAtTheGoal(camera, params, frames, 7,
                                     [&](const Cloud &cloud, const WallPlane &plane, std::vector<RimPoint> &rim) {
                                       std::vector<PixelClass> labels;
                                       classifyPixels(cloud, plane, params, labels);
                                       extractRimPoints(cloud, labels, K, plane, params, rim);
                                     });
}

} // namespace

TEST(RimRendered, WhereTheBoresSideIsSeenTheRimPointsLieOnTheMouthWhateverTheNoise)
{
  constexpr int kFrames = 49;
  const double footprint = 0.6 / test::detectorIntrinsics(d435Camera()).fx;
  const test::HalfResiduals clean = residualsAtTheGoal(false, kFrames), noisy = residualsAtTheGoal(true, kFrames);
  std::printf("goal view, mean distance of the rim points to the true mouth: seen side %+.3f px (no noise %+.3f px, "
              "%d points), hidden side %+.3f px (no noise %+.3f px, %d points)\n",
              noisy.seen / footprint, clean.seen / footprint, noisy.seenPoints, noisy.hidden / footprint,
              clean.hidden / footprint, noisy.hiddenPoints);
  // A twentieth of a pixel: half the grid's share of the centre's error that the detection's covariance allows
  // (HoleDetectorParams::rimSystematicPixels). The standard error of these means is a few thousandths of a pixel.
  const double tolerance = 0.05 * footprint;
  EXPECT_LT(std::abs(noisy.seen), tolerance);
  EXPECT_LT(std::abs(clean.seen), tolerance);
  EXPECT_LT(std::abs(noisy.hidden), tolerance);
  EXPECT_LT(std::abs(noisy.seen - clean.seen), tolerance) << "the noise moves the seen side's rim";
}
