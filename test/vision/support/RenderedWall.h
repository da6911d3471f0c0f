// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <p2pvs/sim/CameraModel.h>
#include <p2pvs/sim/Scene.h>
#include <p2pvs/vision/HoleDetector.h>

namespace p2pvs::test
{

//! A 1.2 m x 2 m styrofoam wall as in config/scene.yaml, 0.3 m thick, no floor, the hole at its centre with its
//! axis tilted tiltX (rad) about the wall's x.
inline Scene renderedWall(double tiltX = 0)
{
  Scene s;
  s.floor.enabled = false;
  s.wall.width = 1.2;
  s.wall.height = 2.0;
  s.wall.thickness = 0.3;
  Hole h;
  h.wMh = holeOnWall(s.wall, 0, 0, tiltX, 0);
  s.holes.push_back(h);
  return s;
}

//! The detector's intrinsics of a rendered camera.
inline CameraIntrinsics detectorIntrinsics(const CameraModel &cam)
{
  return {cam.intrinsics.get_px(), cam.intrinsics.get_py(),     cam.intrinsics.get_u0(),
          cam.intrinsics.get_v0(), static_cast<int>(cam.width), static_cast<int>(cam.height)};
}

} // namespace p2pvs::test
