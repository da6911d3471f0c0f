// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// How the RSI benchmarks print a latency distribution: one line of p50, p99 and the maximum in microseconds.
#include <cstdio>

#include <p2pvs/rsi/DurationHistogram.h>

namespace p2pvs::bench
{

//! One line: the label padded to width, then p50, p99 and max in microseconds and the sample count.
inline void printLatency(const char *what, const rsi::DurationSummary &d, int width = 40)
{
  std::printf("  %-*s p50 %8.1f us   p99 %8.1f us   max %9.1f us   (n=%llu)\n", width, what, d.p50 * 1e6, d.p99 * 1e6,
              d.max * 1e6, static_cast<unsigned long long>(d.count));
}

} // namespace p2pvs::bench
