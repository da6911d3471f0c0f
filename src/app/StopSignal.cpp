// SPDX-License-Identifier: GPL-2.0-or-later
#include "StopSignal.h"

#include <csignal>

namespace p2pvs
{

namespace
{

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only touch a lock-free atomic");

extern "C" void onStopSignal(int)
{
  g_stop.store(true);
}

} // namespace

const std::atomic<bool> &installStopSignals()
{
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  return g_stop;
}

} // namespace p2pvs
