// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <CLI/CLI.hpp>

namespace p2pvs
{

//! `p2pvs servo CONFIG.yaml --out DIR`: runs a servo from a config and writes log.csv, summary.json and the plots.
void addServoCommand(CLI::App &app);

} // namespace p2pvs
