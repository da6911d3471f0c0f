// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <optional>

#include <visp3/core/vpColVector.h>

#include <p2pvs/devices/D435Constants.h>
#include <p2pvs/vision/HolePriors.h>

namespace p2pvs
{

/*!
  The depth sensor's axial noise model sigma_z = z^2 s / (fx B) (docs/d435.md#noise, Intel's formula).
  Every distance threshold of the detector is a multiple of it at the depth concerned, so the same settings
  hold from 0.3 m to 1.2 m.
*/
struct DepthNoiseModel {
  double subpixel = d435::kSubpixel;      //!< s, Intel's subpixel RMS
  double baseline = d435::kBaseline;      //!< B (m)
  double fx = d435::kDepth848x480.fx;     //!< focal length of the depth stream (px)
  double quantisation = d435::kDepthUnit; //!< depth unit (m); added to thresholds so they never drop below one step
  /*!
    The stereo matcher's subpixel step (px) the depth was computed from: the disparity fx B / z rounded to a multiple
    of it (the D4's 1/32 px) before the depth was written in units of quantisation. The two roundings together leave
    a wall at one depth a mean offset the noise does not average out; the plane's covariance then carries it
    (docs/detector.md#the-depths-two-roundings). 0: the depth is rounded to its unit only (the default).
  */
  double disparityStep = 0;

  double sigma(double z) const { return d435::axialNoise(z, fx, subpixel, baseline); }
};

/*!
  The depth sensor's foreground fattening across depth edges (HoleDetectorParams::fattening): a stereo matcher's
  window straddling a near and a far surface matches the near one's texture, so a pixel within radiusPixels of a
  surface nearer by more than jump reads that surface (docs/d435.md#edge-smearing). At a hole's mouth the wall then
  grows into the opening by radiusPixels wherever it hides the bore, and not where the bore's side is seen close
  behind it (no jump there). The detector undoes it before the rim is taken (docs/detector.md#edge-fattening).
*/
struct EdgeFattening {
  int radiusPixels = 0; //!< px (a (2r+1)^2 square); 0: the sensor fattens nothing (the default), nothing undone
  double jump = 0.02;   //!< m; a surface this much farther than a neighbour within the radius is fattened over
};

//! Where the mouth's centre of a bore drilled at an angle is taken (HoleDetectorParams::tiltedMouth).
enum class TiltedMouth {
  RimCircle,     //!< the rim circle's centre on the wall
  AxisCrossing,  //!< where the bore cylinder's axis meets the wall
  RimAcrossBore, //!< the rim put back on the mouth along the cylinder's axis, its circle in the bore's cross-section
};

struct HoleDetectorParams {
  double expectedDiameter = 0.05;  //!< m (the project's default hole, docs/experiment.md#setup)
  double diameterTolerance = 0.15; //!< accepted |d - expected| / expected
  DepthNoiseModel noise;

  double planeSigmas = 3; //!< wall inlier threshold, in sigma_z at the wall's far depth
  int planeStride = 6;    //!< the plane is fitted on every n-th pixel of every n-th row
  int planeMaxIterations = 200;
  double planeMinInlierFraction = 0.3; //!< of the sampled valid points
  //! In a search window the plane's grid is made finer, down to every pixel, until it holds this many pixels:
  //! the window's patch of wall is narrower than a frame's, and its normal's error grows as its width shrinks.
  int planeWindowSamples = 3000;
  /*!
    The plane's covariance also from its own residuals, summed over tiles of the wall: the inliers' extent is cut
    into this many tiles a side, and where the residuals' scores per tile say the plane is less certain than the
    noise model (points of another surface within the inlier distance far from the hole, the depth step's moire)
    the covariance grows by that much (WallPlane.cpp, docs/detector.md#the-plane). 0: the noise model alone.
  */
  int planeResidualTiles = 8;

  double openingSigmas = 3;           //!< a pixel deeper than the wall by this many sigma_z belongs to an opening
  double rimClusterPixels = 2.5;      //!< rim points closer than this many pixel footprints are one rim
  double circleThresholdPixels = 1.5; //!< circle inlier distance, in pixel footprints at the hole
  double minRimFraction = 0.5;        //!< circle inliers needed, as a fraction of the circumference in pixels
  int minCoverageSectors = 14;        //!< of 16 angular sectors around the centre that must hold circle inliers
  //! The rim's edges sit on the pixel grid, and the grid's pattern round one mouth does not average out over its
  //! points: the centre keeps a view-dependent error of this many pixel footprints (std, along each direction in
  //! the wall), on top of the circle fit's own. Set from the detector's errors against the truth of the analytic
  //! scene (test/vision/test_covariance.cpp): a tenth of a pixel.
  double rimSystematicPixels = 0.1;
  /*!
    The same where the circle is weighed against the known diameter (diameterSigma), at range rimSystematicRange;
    at a range r it is that times (r / rimSystematicRange)^rimSystematicPower, never over rimSystematicPixels. With
    the radius held, the grid's pattern pulls the centre less near the hole (most of what it moved was the radius's
    trade-off with the centre on a half-seen rim), and about as much as before far from it. Set against the truth:
    the mouth's mean NEES (of 3) is 1.63 over the analytic scene's views at 0.5 to 1 m
    (test/vision/test_covariance.cpp), 2.52 round the servo's rendered goal view at 0.6 m
    (test/app_full/test_rendered_nees.cpp), and in the whole chain's frames 3.1 to 4.1 at the paper's start (0.91 m)
    and 2.4 to 2.5 at the goal. A constant 0.04 gave 6 to 7.5 at the start, where the filter then gated clean frames
    out; a constant 0.1 gave 1.30 on the analytic scene.
  */
  double rimSystematicPixelsWithDiameter = 0.03;
  double rimSystematicRange = 0.6; //!< m, where rimSystematicPixelsWithDiameter holds
  double rimSystematicPower = 3;   //!< how it grows with the range beyond
  /*!
    How the circle's fit weighs a rim point placed on a pixel edge (where the wall hides the bore, or no depth):
    as a point of this many pixel footprints (std) on top of its segment's own spread. Its error is the grid's, the
    same in every frame at one view, while the points measured in depth on the bore's side (where the bore's side
    is seen) have the depth noise's, which averages out over frames: where both are on a rim, the latter place the
    circle. Chosen against the truth on rendered frames of the servo's goal view (0.6 m ahead, 0.15 m aside): at 3,
    the centre's mean error over noise is 0.03 to 0.04 mm at each of five shifts of that view by 0 to 0.5 mm, where
    at 1 and below it follows the grid's pattern on the hidden side, by up to 0.08 mm.
  */
  double rimEdgePixels = 3;
  /*!
    How well the hole's diameter is known (m, std): a bore is reamed to its nominal diameter within a few
    hundredths of a millimetre. When the wall's normal is the hole's axis, the rim circle is fitted with its radius
    weighed against expectedDiameter / 2 by diameterSigma / 2 (fitRimCircle's radiusPrior). Seen from aside, as at
    the servo's goal view (0.6 m ahead, 0.15 m aside), the points measured in depth cover only the seen half of the
    rim, where a circle's radius and its centre along the view's tilt are one trade-off: on rendered frames of that
    view, with the noise the free circle is 0.026 mm too small and 0.036 mm off towards the seen half on average
    (with the same pixels' noise-free depths, 0.001 mm), and 0.002 mm off with this prior. 0: no prior. A tilted
    bore's mouth is an ellipse on the wall: the free circle is kept there, and the prior weighs the circle its rim
    makes in the bore's cross-section (tiltedMouth).
  */
  double diameterSigma = 0.04e-3;

  bool fitBoreAxis = true;   //!< try a cylinder on the bore's points to catch holes not normal to the wall
  double boreMinTiltDeg = 4; //!< below this the wall normal is the better axis estimate
  //! The cylinder is searched within this of the wall normal; a frame whose fit finds none says the axis is
  //! somewhere in that cone (HoleDetection::covariance).
  double boreMaxTiltDeg = 30;
  /*!
    Where the mouth's centre is taken when the bore's axis is (tilted beyond boreMinTiltDeg). The rim circle on the
    wall is pulled towards the tilt: its points measured on the bore's visible side, put on the wall along the
    wall's normal, lie off the mouth by their depth times the tilt's tangent. The cylinder's axis meets the wall at
    the mouth's centre, but that crossing is the axis's position extrapolated from the bore's points over some
    centimetres: 0.2 to 0.6 mm of scatter a frame on the servo's views (test_tilted_rendered). The rim put back on
    the mouth along the cylinder's axis keeps the rim's precision (a few hundredths of a millimetre) and loses
    the tilt's pull; an error of the axis moves it only by the rim points' depth, millimetres, times that error.
  */
  TiltedMouth tiltedMouth = TiltedMouth::RimAcrossBore;
  int boreMinPoints = 150;
  int boreMaxPoints = 400; //!< the bore is subsampled to this many points
  double boreSigmas = 2;   //!< cylinder inlier distance, in sigma_z at the hole
  /*!
    Where the bore's cylinder is not found and the priors declare the target's axis at an angle to the wall (beyond
    boreMinTiltDeg), the axis and the mouth are fitted to the mouth itself, the cut of the bore's known profile
    (expectedDiameter, and chamferWidth as a 45 deg chamfer) by the part's surface (docs/detector.md#the-axis-from-
    the-mouth). False: the wall's normal, as before.
  */
  bool mouthProfileAxis = true;

  int minValidPoints = 2000; //!< fewer valid depth points than this: too few to work on

  //! When set, the opening whose centre is nearest to this point (camera frame, m) is chosen; when unset,
  //! several fitting openings are "ambiguous".
  std::optional<vpColVector> expectedPosition;

  //! With an expected position in front of the camera, the hole is first looked for in a square window centred
  //! on its projection, of half-size this many expected diameters at its depth, clipped to the image; when the
  //! window holds no hole the full frame is searched. 0: always the full frame. The window must hold the mouth
  //! (one diameter) plus the prediction's error and enough wall around it for the plane: 2.5 to 3.
  double searchWindowDiameters = 0;

  /*!
    The declared entry chamfer's radial width (m, Hole::Chamfer::width): the mouth then has two edges, the bore's
    (expectedDiameter) and the chamfer's outer one on the wall (expectedDiameter + 2 chamferWidth). The rim circle
    is taken as the edge whose radius its free fit is nearer to (HoleDetection::edge), the radius prior is set to
    that edge's, and HoleDetection::radius is the bore's. 0: no chamfer (the default), a single edge.
  */
  double chamferWidth = 0;

  /*!
    The part's holes as priors (HolePriors): openings of the target's diameter are looked for (expectedDiameter is
    then the target's), each judged by the gates, and the target is chosen by them, never by expectedPosition;
    without an expectedPosition the search window is centred on the target's predicted mouth. Unset: as without
    (one hole, or the nearest to expectedPosition).
  */
  std::optional<HolePriors> priors;

  //! The sensor's edge fattening, to undo on the rim (EdgeFattening; the D435's edge_smearing and smear_radius, set
  //! where the sensor's settings are known: detectorParamsFor). Default: none.
  EdgeFattening fattening;
  /*!
    The sensor gives flying pixels (D435Settings::flyingFraction > 0): a share of the pixels at a depth edge read a
    depth between the two surfaces. Where the wall hides the bore, such a pixel beside the rim passes for the bore's
    side seen behind the mouth, and its point, projected on the wall, lies inside the mouth by its depth times the
    ray's slope, with the weight of a point measured in depth. With this set, no rim point is taken from depth: each
    is the pixel edge's (docs/detector.md#flying-pixels-at-the-rim), and the centre's covariance gets the edge-only
    rim's term (FlyingRimCovariance.h). false: not told (the default).
  */
  bool flyingPixels = false;
  //! The share of a depth edge's pixels that fly (D435Settings::flyingFraction), for the edge-only rim's covariance
  //! (FlyingRimCovariance.h): it sets how often the rim is bumped out. 0: not told (the default).
  double flyingFraction = 0;
  //! m; the step at an edge from which its pixels fly (D435Settings::flyingJump), for the same covariance.
  double flyingJump = 0.02;
  //! rad; beyond this incidence a surface reads no depth (D435Settings::grazingLimit, when the camera's incidence
  //! term is on): the bore's side seen at grazing incidence is an opening, for the edge-only rim's covariance
  //! (FlyingRimCovariance.h). Default: a right angle (not told).
  double grazingLimit = 1.5707963267948966;
};

} // namespace p2pvs
