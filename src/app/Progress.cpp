// SPDX-License-Identifier: GPL-2.0-or-later
#include "Progress.h"

#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace p2pvs
{

Progress::Progress(std::string what, int total)
    : m_what(std::move(what)), m_total(total), m_tty(isatty(fileno(stderr)) != 0),
      m_start(std::chrono::steady_clock::now())
{
}

void Progress::update(int done)
{
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  const double left = done > 0 ? elapsed * (m_total - done) / done : 0.0;
  if (m_tty) {
    const int width = 30, filled = m_total ? width * done / m_total : width;
    std::fprintf(stderr, "\r%s [%s%s] %d/%d, %.0f s left   ", m_what.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, m_total, left);
    std::fflush(stderr);
    return;
  }
  const int decile = m_total ? 10 * done / m_total : 10;
  if (decile != m_lastDecile) {
    m_lastDecile = decile;
    std::fprintf(stderr, "%s: %d/%d done, %.0f s elapsed, about %.0f s left\n", m_what.c_str(), done, m_total, elapsed,
                 left);
  }
}

void Progress::finish()
{
  if (m_tty)
    std::fprintf(stderr, "\n");
}

} // namespace p2pvs
