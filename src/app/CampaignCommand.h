// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <CLI/CLI.hpp>

namespace p2pvs
{

//! `p2pvs campaign CONFIG --runs N --out DIR [--shard K/N] [--threads T] [--replay INDEX]` and `p2pvs merge`.
void addCampaignCommands(CLI::App &app);

} // namespace p2pvs
