// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <p2pvs/loop/InsertionPhase.h>

namespace p2pvs
{

//! summary.json's `insertion` section (lengths in mm, angles in deg, forces in N, torques in N m, times in s).
nlohmann::json insertionJson(const InsertionSummary &s);

//! Adds the `insertion` section to a summary.json already on disk.
void addInsertionToSummary(const std::string &summaryPath, const InsertionSummary &s);

//! One line for the terminal.
std::string describe(const InsertionSummary &s);

} // namespace p2pvs
