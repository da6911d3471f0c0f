// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// The baseline of the wire protocols' parser benchmarks (bench_pose_message, bench_rsi_parser): the floor of any
// text parser is converting the message's numbers, so strtod on the same numbers, in the same run.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdlib>

namespace p2pvs::bench
{

//! A benchmark's body: strtod on each of numbers per iteration, summed so that the calls are not optimised away.
template <std::size_t N> void strtodFloor(benchmark::State &state, const char *const (&numbers)[N])
{
  for (auto _ : state) {
    double sum = 0;
    for (const char *n : numbers)
      sum += std::strtod(n, nullptr);
    benchmark::DoNotOptimize(sum);
  }
}

} // namespace p2pvs::bench
