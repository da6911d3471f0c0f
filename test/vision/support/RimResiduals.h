// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The rim points of rendered frames at the servo's goal view against the renderer's true mouth, per half of the
// mouth: the fixture of test_rim_rendered.cpp and test_fattening_rendered.cpp. Includes the vision room's private
// headers: only for tests built with them on their include path.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <p2pvs/sim/SimulatedD435.h>
#include <p2pvs/vision/HoleDetector.h>

#include "DepthCloud.h"
#include "RimExtraction.h"
#include "WallPlane.h"
#include "support/RenderedWall.h"

namespace p2pvs::test
{

//! The mean distance (m) of the rim points to the true mouth's circle, per half of the mouth, and their counts.
struct HalfResiduals {
  //! The lower half (the bore's side seen behind it), the upper one (the wall hides the bore there)
  double seen = 0, hidden = 0;
  int seenPoints = 0, hiddenPoints = 0;
};

/*!
  The rim points of frames of renderedWall() (its 50 mm hole) at the servo's goal view (0.6 m ahead, 0.15 m aside),
  shifted frame to frame on a lattice x lattice grid of steps of a pixel footprint / lattice, camera reseeded to
  frame + 1. rimOf(cloud, plane, rim) fills a frame's rim points (after the wall's plane is fitted with params); a
  frame without a plane is a test failure. Points more than 6 mm off the circle (other edges' rims) and within a
  quarter radius of the centre line are left out.
*/
template <class RimOf>
HalfResiduals rimResidualsAtTheGoal(SimulatedD435 &camera, const HoleDetectorParams &params, int frames, int lattice,
                                    RimOf rimOf)
{
  const CameraIntrinsics K = detectorIntrinsics(d435Camera());
  const Scene scene = renderedWall();
  HalfResiduals r;
  for (int frame = 0; frame < frames; ++frame) {
    camera.model().reseed(static_cast<std::uint64_t>(frame + 1));
    const double step = 0.6 / K.fx / lattice;
    const vpHomogeneousMatrix cMh(step * (frame % lattice), 0.15 + step * ((frame / lattice) % lattice), 0.6, 0, 0, 0);
    const vpHomogeneousMatrix wMc = scene.holes[0].wMh * cMh.inverse();
    Cloud cloud;
    depthToCloud(camera.capture(wMc, false).depth.mm, K, 0.001, cloud);
    std::string why;
    const std::optional<WallPlane> plane = fitWallPlane(cloud, params, why);
    if (!plane) {
      ADD_FAILURE() << "no wall plane: " << why;
      continue;
    }
    std::vector<RimPoint> rim;
    rimOf(cloud, *plane, rim);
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

} // namespace p2pvs::test
