// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <chrono>
#include <string>

namespace p2pvs
{

//! Progress of long work on stderr: a bar with the time left on a terminal, a plain line every 10% in a log.
class Progress
{
public:
  Progress(std::string what, int total);
  void update(int done);
  void finish();

private:
  std::string m_what;
  int m_total;
  bool m_tty;
  int m_lastDecile = -1;
  std::chrono::steady_clock::time_point m_start;
};

} // namespace p2pvs
