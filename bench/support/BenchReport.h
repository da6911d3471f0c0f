// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// What every benchmark program here prints besides its own figures: Google Benchmark's table with each benchmark's
// times kept for the ratios against the baseline of the same run, and the machine's load, since a shared machine
// stretches wall-clock times.
#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace p2pvs::bench
{

//! The first line of /proc/loadavg (empty where there is none).
inline std::string loadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string line;
  std::getline(in, line);
  return line;
}

//! One benchmark's time per iteration, in the benchmark's own unit.
struct BenchTimes {
  double cpu = 0;  //!< CPU time of the benchmark's thread: its cost even when other work shares the core
  double real = 0; //!< wall-clock time: what a caller waits
};

/*!
  Google Benchmark's console table, keeping each benchmark's times by name (iteration runs only, not aggregates)
  so that the program can print ratios after the table.
*/
class TimesReporter : public benchmark::ConsoleReporter
{
public:
  void ReportRuns(const std::vector<Run> &runs) override
  {
    for (const Run &r : runs)
      if (r.run_type == Run::RT_Iteration)
        m_times[r.benchmark_name()] = {r.GetAdjustedCPUTime(), r.GetAdjustedRealTime()};
    ConsoleReporter::ReportRuns(runs);
  }

  //! Every benchmark run so far, by name, in name order.
  const std::map<std::string, BenchTimes> &times() const { return m_times; }

  //! The times of one benchmark, or nullptr if it did not run (filtered out, say).
  const BenchTimes *find(const std::string &name) const
  {
    const auto it = m_times.find(name);
    return it == m_times.end() ? nullptr : &it->second;
  }

private:
  std::map<std::string, BenchTimes> m_times;
};

} // namespace p2pvs::bench
