// SPDX-License-Identifier: GPL-2.0-or-later
// The cost of the pose-stream message per datagram: parsing one (compact; with whitespace and extra keys), writing
// one, and refusing garbage. Baselines measured in the same run: strtod on the same 8 numbers (the floor of any
// parser) and nlohmann::json::parse of the same text (a general JSON library, allocating). Prints Google Benchmark's
// table, then the ratios of CPU times.
#include <benchmark/benchmark.h>

#include "support/BenchReport.h"
#include "support/ParseFloor.h"

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include <p2pvs/posestream/PoseMessage.h>

using namespace p2pvs::posestream;

namespace
{

const std::string kCompact =
    R"({"t":1734280000.123456,"seq":4242,"found":true,"x":110.0312,"y":5.0021,"z":900.4403,"a":0.0213,"b":8.0011,"c":27.0004})";
const std::string kVerbose = R"({ "camera": "d435", "t": 1734280000.123456, "seq": 4242, "found": true,
  "x": 110.0312, "y": 5.0021, "z": 900.4403, "a": 0.0213, "b": 8.0011, "c": 27.0004, "ms": 12.5, "note": null }
)";
const char *kNumbers[8] = {"1734280000.123456", "4242",   "110.0312", "5.0021",
                           "900.4403",          "0.0213", "8.0011",   "27.0004"};

void BM_Baseline_strtod8(benchmark::State &state)
{
  p2pvs::bench::strtodFloor(state, kNumbers);
}
BENCHMARK(BM_Baseline_strtod8);

void BM_Baseline_nlohmann(benchmark::State &state)
{
  for (auto _ : state) {
    const nlohmann::json j = nlohmann::json::parse(kCompact);
    double x = j["x"].get<double>();
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_Baseline_nlohmann);

void BM_ParseCompact(benchmark::State &state)
{
  for (auto _ : state) {
    auto r = parsePoseMessage(kCompact);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ParseCompact);

void BM_ParseVerbose(benchmark::State &state)
{
  for (auto _ : state) {
    auto r = parsePoseMessage(kVerbose);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ParseVerbose);

void BM_RefuseGarbage(benchmark::State &state)
{
  const std::string garbage = kCompact.substr(0, 60) + "\xff" + kCompact.substr(60);
  for (auto _ : state) {
    auto r = parsePoseMessage(garbage);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_RefuseGarbage);

void BM_Write(benchmark::State &state)
{
  const PoseMessage m = parsePoseMessage(kCompact).message;
  PoseMessageBuffer buffer;
  for (auto _ : state) {
    std::size_t n = writePoseMessage(m, buffer);
    benchmark::DoNotOptimize(n);
    benchmark::DoNotOptimize(buffer);
  }
}
BENCHMARK(BM_Write);

//! The ratios of CPU times to the two baselines of the same run.
void printRatios(const p2pvs::bench::TimesReporter &reporter)
{
  const p2pvs::bench::BenchTimes *floor = reporter.find("BM_Baseline_strtod8"),
                                 *json = reporter.find("BM_Baseline_nlohmann");
  if (!floor || !json)
    return;
  std::cout << std::fixed << std::setprecision(2) << "\nCPU time against strtod on the 8 numbers / against "
            << "nlohmann::json::parse:\n";
  for (const auto &[name, t] : reporter.times())
    std::cout << "  " << std::left << std::setw(24) << name << " x" << t.cpu / floor->cpu << "  /  x"
              << t.cpu / json->cpu << "\n";
  std::cout << "load average after: " << p2pvs::bench::loadAverage() << "\n";
}

} // namespace

int main(int argc, char **argv)
{
  benchmark::Initialize(&argc, argv);
  p2pvs::bench::TimesReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printRatios(reporter);
  return 0;
}
