// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cstdint>
#include <vector>

#include "VisionTypes.h"
#include <p2pvs/vision/CameraIntrinsics.h>
#include <p2pvs/vision/HoleDetectorParams.h>

namespace p2pvs
{

//! What a pixel shows (one byte a pixel: the labels of a frame are rewritten every frame).
enum class PixelClass : std::uint8_t {
  Wall,    //!< on the wall plane, within openingSigmas sigma_z
  Opening, //!< no depth, or deeper than the wall by more than that
  Front,   //!< in front of the wall by more than that
};

//! Whether two neighbouring pixels make a rim edge: a wall pixel beside an opening pixel, in either order.
constexpr bool isRimPair(PixelClass a, PixelClass b)
{
  return (a == PixelClass::Wall && b == PixelClass::Opening) || (a == PixelClass::Opening && b == PixelClass::Wall);
}

//! Per pixel: on the wall (within openingSigmas sigma_z), an opening (no depth, or deeper than that), or in front.
void classifyPixels(const Cloud &cloud, const WallPlane &plane, const HoleDetectorParams &params,
                    std::vector<PixelClass> &labels);

/*!
  Dropouts on the wall (docs/detector.md#dropouts-on-the-wall). A finish that loses depth on a share of the wall's
  pixels at random (bead-blasted and machined metal, docs/d435.md#materials) makes each lost pixel, and each one read
  too deep, an opening of one pixel with a rim of its own. How peppered the wall is shows in its lone dropouts, pixels
  without depth whose four neighbours are wall: a rim, the image's no-depth bands or a shadow make none, and a wall
  losing a share p of its pixels at random while a share w of them reads on it has p w^3 of them per wall pixel (the
  machined preset at its glare lobe, p = 0.6 and w = 0.25: 0.9%; the bead-blasted one at 30 deg, p = 0.02: 1.9%).
  Above kDropoutTrigger of them per wall pixel the wall's pixels are closed (dilated, then eroded) by a square of
  half-size kDropoutClosingPixels, and every opening pixel the closing covers becomes a wall pixel: a pixel is in the
  closing when every pixel of the square round it has a wall pixel within the square round that one. The closing
  is the same in every direction, so a hole's rim moves alike all round it and its centre stays; an opening
  narrower than the square is closed.
*/
constexpr double kDropoutTrigger = 0.001;
/*!
  The closing's half-size r (px): a (2r+1)^2 square must hold one measured wall pixel wherever the wall is; with a
  share w of the wall measured a gap survives with probability (1 - w)^((2r+1)^2), 7.5e-7 at r = 3 and w = 25%.
*/
constexpr int kDropoutClosingPixels = 3;

//! What closeWallDropouts found and did.
struct DropoutClosing {
  double loneDropoutShare = 0; //!< lone dropouts per wall pixel
  bool closed = false;         //!< the share passed the trigger and the closing was applied
};

//! The labels of the organized cloud with its wall dropouts closed when their share passes trigger (0: never);
//! scratch is reused storage.
DropoutClosing closeWallDropouts(const Cloud &cloud, std::vector<PixelClass> &labels,
                                 std::vector<std::uint32_t> &scratch, double trigger = kDropoutTrigger,
                                 int radius = kDropoutClosingPixels);

/*!
  The sensor's foreground fattening undone (docs/detector.md#edge-fattening): rimLabels is labels with every wall
  pixel that the fattening (HoleDetectorParams::fattening, radius r) can have made wall turned back into an opening.
  A far pixel (an opening pixel behind the wall by more than the fattening's jump, or without depth where its ray a
  jump behind the wall, put back on the wall along n, still falls in the opening) that the fattening left far has no
  surface nearer by the jump within r of it, so every pixel within r of it is truly off the wall: the wall pixels within
  r of the far pixels are the ones the fattening made: every far pixel counts (a 3x3 morphological opening of the far
  pixels, against flying pixels, was measured and dropped: docs/breakmap.md). A flying pixel (a depth drawn between
  the wall and the far surface) and a pixel without depth that the fattening did not make (a grazing bore side past
  the incidence term's limit, a material dropout) are far too and open true wall: docs/detector.md#edge-fattening says
  by how much. With flying pixels declared (HoleDetectorParams::flyingPixels), a far pixel with depth that has the wall
  on three or four of its 4-neighbours is taken as a flying one, not far, and opens nothing: read far, a flying wall
  pixel at the rim (the wall on one side, a fattened pixel on the other) opened the wall beyond it, a bump of 1 + r px
  and 2r + 1 px wide, and a flying fattened pixel the true wall beside it; a far pixel the fattening left far has the
  wall on three sides only at a lone corner of the opening's outline (docs/breakmap.md#flying-pixels-read-far). Where
  the bore's side is seen just behind the wall there is no jump, nothing was fattened, and nothing is opened. Labels
  are unchanged with r = 0; scratch is reused storage.
*/
void unfattenOpenings(const Cloud &cloud, const CameraIntrinsics &K, const WallPlane &plane,
                      const HoleDetectorParams &params, const std::vector<PixelClass> &labels,
                      std::vector<PixelClass> &rimLabels, std::vector<std::uint32_t> &scratch);

//! The labels' opening threshold behind the wall at depth z (m): sigmas sigma_z(z) plus one depth step. The rim's
//! points (extractRimPoints), the blind bore's lip (blindBoreRim) and the edge-only rim's covariance (edgeOnlyRimTerm)
//! take it from here.
inline double openingThreshold(double sigmas, const DepthNoiseModel &noise, double z)
{
  return sigmas * noise.sigma(z) + noise.quantisation;
}

//! The opening threshold of the detector's parameters at depth z (m).
inline double openingThreshold(const HoleDetectorParams &params, double z)
{
  return openingThreshold(params.openingSigmas, params.noise, z);
}

/*!
  A rim point sits on the edge between a wall pixel and a 4-neighbour opening pixel. Where the opening pixel has
  no depth or lies far behind the wall (the wall occludes the bore), the point is placed where the ray through the
  middle of that pixel edge meets the wall plane, not at the measured depth: the plane is known from thousands of
  points, so this removes the depth noise and the half-pixel bias. Where the opening pixel is bore wall just
  behind the surface (the far side of an obliquely seen hole, a crease, not a jump), the first few millimetres of
  bore pass for wall within the noise threshold and the edge sits too far in; there a measured bore point,
  projected along the wall normal, lies on the mouth's circle and is used instead: the pixel one further in along
  the pair when it is behind the wall and lands within a few pixels of the edge (its label, unlike the opening
  pixel's, owes nothing to its own depth noise: the opening pixel's depth passed the threshold because of its noise
  as often as not, and then came with it), else the opening pixel's, when it lies within twice the threshold.
  With the sensor's fattening undone (unfattenOpenings), an opening pixel that reads the wall's depth was fattened:
  its depth is the wall's, not the bore's, and only a pixel behind the wall by the opening threshold is taken.
*/
struct RimPoint {
  Eigen::Vector3d p;         //!< on the wall plane, camera frame (m): where the circle is fitted
  Eigen::Vector3d onEdge;    //!< the pixel edge's ray on the wall: where rims are clustered, gap-free
  Eigen::Vector3d toOpening; //!< on the plane, from the wall pixel towards the opening pixel
  float u, v;                //!< image position of the edge
  //! p is a measured point of the bore's side projected on the wall (its error is the depth noise's, which averages
  //! out over frames), not the pixel edge's ray on the wall (whose error is the grid's, the same in every frame).
  bool fromDepth = false;
  //! How far behind the wall the measured point lies, along n (m): it was p + depth n before its projection, and a
  //! bore drilled at an angle puts it back on the mouth along its own axis instead (MouthAcrossBore.h). 0 at an edge.
  double depth = 0;
};

void extractRimPoints(const Cloud &cloud, const std::vector<PixelClass> &labels, const CameraIntrinsics &K,
                      const WallPlane &plane, const HoleDetectorParams &params, std::vector<RimPoint> &rim);

//! Connected rims: Euclidean clusters of rim points closer than tolerance (m), at least minSize points each.
std::vector<std::vector<int>> clusterRim(const std::vector<RimPoint> &rim, double tolerance, int minSize);

} // namespace p2pvs
