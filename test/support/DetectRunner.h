// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// `p2pvs detect` run in-process by the tests that need its output (test/vision, test/posestream).
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "DetectCommand.h"

namespace p2pvs::test
{

//! Runs `p2pvs detect ARGS...` in-process: its exit code, and what it printed on stdout.
inline int runDetect(std::vector<std::string> args, std::string &out)
{
  CLI::App app;
  addDetectCommand(app);
  args.insert(args.begin(), "detect");
  std::vector<const char *> argv{"p2pvs"};
  for (const std::string &a : args)
    argv.push_back(a.c_str());
  std::ostringstream captured;
  std::streambuf *old = std::cout.rdbuf(captured.rdbuf());
  int code = 0;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::RuntimeError &e) {
    code = e.get_exit_code();
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  out = captured.str();
  return code;
}

} // namespace p2pvs::test
