// SPDX-License-Identifier: GPL-2.0-or-later
// The rim points themselves against the renderer's ground-truth mouth, at the servo's goal view
// (config/paper_experiment_full.yaml: 0.6 m ahead, 0.15 m beside the optical axis), where the camera sees the bore's
// side behind the lower half of the mouth: over noise draws and sub-pixel shifts of the view, the points there must
// lie on the mouth's circle on average. A bias there that depends on the noise does not average out over frames, and
// the servo ends that far off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <p2pvs/sim/SimulatedD435.h>

#include "DepthCloud.h"
#include "RimExtraction.h"
#include "WallPlane.h"
#include "support/RenderedWall.h"

using namespace p2pvs;

namespace
{

//! The mean distance (m) of the rim points to the true mouth's circle, per half of the mouth, and their counts.
struct HalfResiduals {
  double seen = 0, hidden = 0; //!< the lower half (the bore's side seen behind it), the upper one
  int seenPoints = 0, hiddenPoints = 0;
};

HalfResiduals residualsAtTheGoal(bool noise, int frames)
{
  const Scene scene = test::renderedWall();
  const CameraIntrinsics K = test::detectorIntrinsics(d435Camera());
  const HoleDetectorParams params;
  D435Settings settings;
  settings.noise = noise;
  SimulatedD435 camera(scene, d435Camera(), settings);
  HalfResiduals r;
  for (int frame = 0; frame < frames; ++frame) {
    camera.model().reseed(static_cast<std::uint64_t>(frame + 1));
    // Shifts of up to a pixel footprint (1.4 mm) across the view, on a 7 x 7 lattice: the grid's pattern round the
    // mouth changes from one to the next, the depth noise's bias would not.
    const double step = 0.6 / K.fx / 7;
    const vpHomogeneousMatrix cMh(step * (frame % 7), 0.15 + step * ((frame / 7) % 7), 0.6, 0, 0, 0);
    const vpHomogeneousMatrix wMc = scene.holes[0].wMh * cMh.inverse();
    Cloud cloud;
    depthToCloud(camera.capture(wMc, false).depth.mm, K, 0.001, cloud);
    std::string why;
    const std::optional<WallPlane> plane = fitWallPlane(cloud, params, why);
    if (!plane) {
      ADD_FAILURE() << "no wall plane: " << why;
      continue;
    }
    std::vector<PixelClass> labels;
    std::vector<RimPoint> rim;
    classifyPixels(cloud, *plane, params, labels);
    extractRimPoints(cloud, labels, K, *plane, params, rim);
    const Eigen::Vector3d centre(cMh[0][3], cMh[1][3], cMh[2][3]); // the hole frame is the camera's, shifted
    for (const RimPoint &q : rim) {
      const Eigen::Vector2d d = (q.p - centre).head<2>();
      const double residual = d.norm() - 0.025;
      if (std::abs(residual) > 0.006) // the rims of other edges in view
        continue;
      if (d.y() > 0.25 * 0.025) {
        r.seen += residual;
        ++r.seenPoints;
      } else if (d.y() < -0.25 * 0.025) {
        r.hidden += residual;
        ++r.hiddenPoints;
      }
    }
  }
  r.seen /= std::max(1, r.seenPoints);
  r.hidden /= std::max(1, r.hiddenPoints);
  return r;
}

} // namespace

TEST(RimRendered, WhereTheBoresSideIsSeenTheRimPointsLieOnTheMouthWhateverTheNoise)
{
  constexpr int kFrames = 49;
  const double footprint = 0.6 / test::detectorIntrinsics(d435Camera()).fx;
  const HalfResiduals clean = residualsAtTheGoal(false, kFrames), noisy = residualsAtTheGoal(true, kFrames);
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
