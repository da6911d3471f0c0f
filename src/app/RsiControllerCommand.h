// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <CLI/CLI.hpp>

namespace p2pvs
{

/*!
  `p2pvs rsi-controller CONFIG --out DIR`: a simulated KUKA controller (RSI, 4 ms, #RELATIVE corrections in the tool
  frame) in front of the scenario's robot, for tests and demos of `p2pvs servo` with `robot: kuka_rsi`. Writes
  DIR/controller.json (its statistics, the true final pose against the hole) and DIR/controller.csv (each cycle).
*/
void addRsiControllerCommand(CLI::App &app);

} // namespace p2pvs
