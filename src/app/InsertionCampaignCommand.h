// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <CLI/CLI.hpp>

namespace p2pvs
{

/*!
  `p2pvs insertion-campaign CONFIG --out DIR [grid options]`: the insertion phase over a grid of clearance, the
  servo's residual lateral error and tilt, chamfer, speed and strategy (insertion_cases.csv, success_map.png); with
  `--chain N`, N seeded runs of the whole chain instead (servo then insertion, chain_runs.csv, chain_summary.json).
*/
void addInsertionCampaignCommand(CLI::App &app);

} // namespace p2pvs
