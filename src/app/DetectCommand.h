// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <CLI/CLI.hpp>

namespace p2pvs
{

/*!
  `p2pvs detect CONFIG.yaml --camera-pose x,y,z,a,b,c [--seed N]`: renders the config's scene (as `p2pvs render`
  does) with the camera at cMh and localises the hole; `p2pvs detect --depth FILE.png --intrinsics fx,fy,cx,cy
  [--config CONFIG.yaml]` does it on a recorded 16-bit depth PNG in mm. Prints one JSON object: found, reason,
  cMh (x,y,z,a,b,c; m, deg), radius, ms, quality figures and, when the truth is known, truth,
  position_error_mm and axis_error_deg. Exit code 0 when found, 1 when not, 2 on a usage or config error.
*/
void addDetectCommand(CLI::App &app);

} // namespace p2pvs
