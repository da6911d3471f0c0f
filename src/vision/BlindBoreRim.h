// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <vector>

#include "RimExtraction.h"
#include "VisionTypes.h"
#include <p2pvs/vision/HoleDetectorParams.h>
#include <p2pvs/vision/HolePriors.h>

namespace p2pvs
{

/*!
  The rim of a blind bore whose depth and entry chamfer are declared (HolePrior::depth, chamferWidth, chamferDepth;
  docs/detector.md#a-blind-bores-bottom). The rim's measured points (RimPoint::fromDepth) are the bore's side
  projected on the wall along its normal, on the mouth's circle; but a bottom within the bore-side depth gate
  passes for side too, and lies inside the circle by the bore's depth times the view's tangent. A blind bore's
  bottom is at its declared depth: a measured point within the depth's noise of it (openingSigmas sigma_z plus a
  depth step) that lands inside its pixel edge is the bottom (the far wall's points near the bottom's corner land on
  the mouth, outside the edge they were seen beyond), and is replaced by its pixel edge's ray taken to the bore's lip,
  the depth where the chamfer meets the bore when the chamfer is shallower than the opening threshold (the wall's pixels
  then include it), and projected on the wall along its normal. A side point on the chamfer's cone, shallower than the
  chamfer, is moved in to the bore's radius. The other points are kept: the far side's measured points lie on the mouth,
  where its pixel edges (the plain edge rim) lie the wall's visible depth times the view's tangent inside it.
  Returns the rim in out, point for point as rim.
*/
void blindBoreRim(const std::vector<RimPoint> &rim, const WallPlane &plane, const HoleDetectorParams &params,
                  const HolePrior &hole, std::vector<RimPoint> &out);

} // namespace p2pvs
