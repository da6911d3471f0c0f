// SPDX-License-Identifier: GPL-2.0-or-later
#include "BlindBoreRim.h"

#include <algorithm>

namespace p2pvs
{

void blindBoreRim(const std::vector<RimPoint> &rim, const WallPlane &plane, const HoleDetectorParams &params,
                  const HolePrior &hole, std::vector<RimPoint> &out)
{
  out = rim;
  const double w = std::max(0.0, hole.chamferWidth), h = std::max(0.0, hole.chamferDepth);
  for (RimPoint &q : out) {
    const double z = q.onEdge.z();
    const double threshold = openingThreshold(params, z);
    const Eigen::Vector3d in =
        q.toOpening.norm() > 0 ? Eigen::Vector3d(q.toOpening.normalized()) : Eigen::Vector3d::Zero();
    // A measured point inside its pixel edge is no side: the side, projected on the wall along the normal, lands on
    // the mouth, outwards of the edge it was seen beyond (the far side), or behind the lip, unseen (the near side).
    // It is the bottom, whose depth times the view's tangent puts it inwards, or a pixel that mixes the bottom with
    // the side (seen along the axis the side is narrower than a pixel).
    if (q.fromDepth && q.depth > h && (q.p - q.onEdge).dot(in) > 0) {
      // The ray over the lip. The chamfer shallower than the threshold is wall, so the lip is where it
      // meets the bore (depth h, the bore's radius); deeper, the lip is its outer edge on the wall (radius + w).
      const double t = h < threshold ? h : 0.0;
      const double along = plane.n.dot(q.onEdge);
      Eigen::Vector3d p = q.onEdge;
      if (along > 0)
        p = q.onEdge * (1 + t / along) - t * plane.n;
      if (!(h < threshold))
        p += w * in;
      q.p = p;
      q.fromDepth = false;
      q.depth = 0;
    } else if (q.fromDepth && h > 0 && q.depth < h) {
      // On the chamfer's cone: radius r + w (1 - t / h) at depth t.
      q.p += w * (1 - q.depth / h) * in;
    }
  }
}

} // namespace p2pvs
