// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// Ground truth computed from the geometry, independently of the renderer: ray casts against the wall plane and a
// straight bore, in a world where the wall's front face is z = 0 and the wall lies at z > 0.

#include <cmath>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/sim/CameraModel.h>
#include <p2pvs/sim/Scene.h>

namespace p2pvs::test
{

//! A wall filling the world's z >= 0 half space near the origin, floor off: the camera looks at it along +z.
inline Scene wallScene(bool withHole, double holeX = 0.0, double holeY = 0.0, double size = 8.0)
{
  Scene s;
  s.floor.enabled = false;
  s.wall.width = size;
  s.wall.height = size;
  s.wall.thickness = 0.3;
  if (withHole) {
    Hole h;
    h.wMh = holeOnWall(s.wall, holeX, holeY);
    s.holes.push_back(h);
  }
  return s;
}

//! Camera at (x, y, -distance) with its optical axis along +z_w, then rotated by (rx, ry) about its own axes.
inline vpHomogeneousMatrix facing(double distance, double x = 0, double y = 0, double rx = 0, double ry = 0)
{
  return vpHomogeneousMatrix(x, y, -distance, 0, 0, 0) * vpHomogeneousMatrix(0, 0, 0, rx, 0, 0) *
         vpHomogeneousMatrix(0, 0, 0, 0, ry, 0);
}

struct Ray {
  vpColVector origin, direction; // world; direction scaled so that its z_c component is 1
};

inline Ray pixelRay(const CameraModel &cam, const vpHomogeneousMatrix &wMc, double u, double v)
{
  vpColVector dc(3);
  dc[0] = (u - cam.intrinsics.get_u0()) / cam.intrinsics.get_px();
  dc[1] = (v - cam.intrinsics.get_v0()) / cam.intrinsics.get_py();
  dc[2] = 1.0;
  Ray r;
  r.origin = vpColVector(wMc.getTranslationVector());
  r.direction = vpColVector(wMc.getRotationMatrix() * dc);
  return r;
}

//! z_c of the first hit of a ray on the plane z_w = 0 (the ray parameter, since the direction has unit z_c).
inline double planeHit(const Ray &r)
{
  return -r.origin[2] / r.direction[2];
}

/*!
  First hit of a ray on a wall (front face z = 0) with a straight blind bore along +z of radius rad and depth L at
  (hx, hy). Returns the ray parameter, i.e. z_c; 0 when there is no hit in front of the camera.
*/
inline double wallWithBoreHit(const Ray &r, double hx, double hy, double rad, double L, vpColVector *hit = nullptr)
{
  const double t0 = planeHit(r);
  if (!(t0 > 0))
    return 0;
  const vpColVector p0 = r.origin + t0 * r.direction;
  double t = t0;
  if (std::hypot(p0[0] - hx, p0[1] - hy) < rad) {
    // Inside the bore: leave through its side (the larger root) unless the bottom comes first.
    const double ox = r.origin[0] - hx, oy = r.origin[1] - hy, dx = r.direction[0], dy = r.direction[1];
    const double a = dx * dx + dy * dy, b = 2 * (ox * dx + oy * dy), c = ox * ox + oy * oy - rad * rad;
    const double tBottom = (L - r.origin[2]) / r.direction[2];
    t = tBottom;
    if (a > 1e-15) {
      const double tSide = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
      t = std::min(tSide, tBottom);
    }
  }
  if (hit)
    *hit = r.origin + t * r.direction;
  return t;
}

} // namespace p2pvs::test
