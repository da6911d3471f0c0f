// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <optional>
#include <string>

#include "VisionTypes.h"
#include <p2pvs/vision/HoleDetectorParams.h>

namespace p2pvs
{

/*!
  The dominant plane of the cloud by sample consensus on a strided subsample, refined by least squares on its
  inliers. The inlier threshold is planeSigmas sigma_z at the far end of the wall in view, so a tilted wall keeps
  its noisier far side. Empty, with why, when no plane holds enough of the points.
*/
std::optional<WallPlane> fitWallPlane(const Cloud &cloud, const HoleDetectorParams &params, std::string &why);

} // namespace p2pvs
