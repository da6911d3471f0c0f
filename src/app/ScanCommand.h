// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <CLI/CLI.hpp>

namespace p2pvs
{

//! `p2pvs scan CONFIG.yaml --out DIR`: the viewpoint scan of Sec. III-B (scan.csv, scan.png, scan_errors.png).
void addScanCommand(CLI::App &app);

} // namespace p2pvs
