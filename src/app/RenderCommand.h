// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <CLI/CLI.hpp>

namespace p2pvs
{

/*!
  `p2pvs render CONFIG.yaml --camera-pose x,y,z,a,b,c --out DIR`: one simulated D435 capture of the config's
  scene with the camera at cMh (KUKA convention, m and deg); writes depth.png (16-bit, mm), colour.png,
  depth_preview.png and cloud.pcd.
*/
void addRenderCommand(CLI::App &app);

} // namespace p2pvs
