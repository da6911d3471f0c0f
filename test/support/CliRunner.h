// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace p2pvs::test
{

//! A command's exit code and everything it printed (stdout and stderr together).
struct CliRun {
  int code;
  std::string output;
};

//! Runs a shell command as a user would and collects what it prints.
inline CliRun runCommand(const std::string &cmd)
{
  FILE *pipe = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe))
    out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

#ifdef P2PVS_EXE
//! Runs the p2pvs executable this test was built beside (P2PVS_EXE, set by the test's CMakeLists.txt).
inline CliRun runP2pvs(const std::string &args)
{
  return runCommand(std::string(P2PVS_EXE) + " " + args);
}
#endif

//! An empty scratch folder of this test process.
inline std::filesystem::path tempDir(const std::string &suite, const std::string &name)
{
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("p2pvs_" + suite + "_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

} // namespace p2pvs::test
