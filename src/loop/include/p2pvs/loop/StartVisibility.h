// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/sim/CameraModel.h>
#include <p2pvs/sim/D435.h>

namespace p2pvs
{

struct RunSpec;

/*!
  What decides whether a depth camera can see a hole from a start: the camera's pinhole model, the D435's valid
  range and stereo geometry, and the hole's size. Units: m.
*/
struct StartVisibility {
  CameraModel camera;     //!< intrinsics and image size
  D435Settings settings;  //!< minRange, baseline, leftBand are used
  double diameter = 0.05; //!< m, of the hole's mouth
  //! The wall the detector needs around the mouth, as a ring of this radius over the mouth's radius (the wall
  //! plane and the rim's outside are measured on it): 2, half a diameter of wall all round.
  double wallRing = 2.0;
};

//! The visibility model of a run: its D435's camera and settings (for an ideal camera, the default D435's, so that
//! the same starts can be compared), and the diameter of its scene's first hole.
StartVisibility startVisibilityFor(const RunSpec &spec);

//! The verdict, with the first reason a start fails.
struct VisibilityVerdict {
  bool visible = false; //!< the start passes every test
  std::string reason; //!< empty when visible
};

//! True when the hole's mouth circle, seen from cMh, lies wholly inside the camera's image, in front of it.
bool mouthInView(const vpHomogeneousMatrix &cMh, double diameter, const CameraModel &camera);

/*!
  Whether the camera sees the hole at cMh well enough to detect it:
  - the mouth's circle (32 points) lies in front of the camera and inside the image (mouthInView);
  - with the D435's left band, every one of those points is seen by the right imager too: its column there,
    \f$ u - f_x B / z \f$, is in the image;
  - the wall, out to the ring of radius wallRing * diameter / 2 about the mouth's centre, is farther than the
    D435's minimum range: since z is affine over the wall plane, its minimum over that disc is on the ring, and
    the ring's nearest point must be beyond minRange by three times the axial noise there, so that the rim's
    wall reads as depth and not as a hole.
  The wall is taken as the plane z_h = 0 through the mouth (a bore tilted in the wall tilts its axis, not its mouth's
  plane, by the few degrees that do not matter here).
*/
VisibilityVerdict startVisible(const vpHomogeneousMatrix &cMh, const StartVisibility &model);

} // namespace p2pvs
