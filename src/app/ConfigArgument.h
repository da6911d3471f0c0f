// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace p2pvs
{

/*!
  A command's config file, its first positional argument: required, and refused by the command line itself when
  no such file exists (CLI11's message names the argument and the path; exit code 105), before any YAML is read.
*/
inline CLI::Option *addConfigArgument(CLI::App *command, std::string &config, const std::string &description)
{
  return command->add_option("config", config, description)->required()->check(CLI::ExistingFile);
}

} // namespace p2pvs
