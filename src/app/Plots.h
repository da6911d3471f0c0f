// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

namespace p2pvs
{

//! Where the plotting scripts are: next to the sources in a build tree, in share/p2pvs once installed.
std::string scriptsDirectory();

//! Runs scripts/<script> on an output folder with Debian's /usr/bin/python3 (matplotlib). Returns its exit code.
int runPlotScript(const std::string &script, const std::string &outDir);

} // namespace p2pvs
