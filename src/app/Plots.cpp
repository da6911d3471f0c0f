// SPDX-License-Identifier: GPL-2.0-or-later
#include "Plots.h"

#include <cstdlib>
#include <filesystem>

#include <sys/wait.h>

namespace p2pvs
{

std::string scriptsDirectory()
{
  namespace fs = std::filesystem;
  if (const char *env = std::getenv("P2PVS_SCRIPTS_DIR"))
    return env;
  for (const char *dir : {P2PVS_SOURCE_SCRIPTS_DIR, P2PVS_INSTALLED_SCRIPTS_DIR})
    if (fs::exists(fs::path(dir) / "plot_servo.py"))
      return dir;
  return P2PVS_SOURCE_SCRIPTS_DIR;
}

int runPlotScript(const std::string &script, const std::string &outDir)
{
  // Debian's interpreter, not whatever python3 is first on PATH: it is the one that sees python3-matplotlib.
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + scriptsDirectory() + "/" + script + "' '" + outDir + "'";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 1;
}

} // namespace p2pvs
