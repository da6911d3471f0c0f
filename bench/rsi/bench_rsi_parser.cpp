// SPDX-License-Identifier: GPL-2.0-or-later
// The cost of the RSI telegram codec per telegram: parsing a controller's <Rob> (pretty-printed with RSol, AIPos,
// ASPos; and compact), writing a <Sen> reply, and a rejected datagram. The baseline, measured in the same run, is
// the floor of any parser: strtod on the same 24 numbers. Prints Google Benchmark's table, then the ratios of CPU
// times.
#include <benchmark/benchmark.h>

#include "support/BenchReport.h"
#include "support/ParseFloor.h"

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

#include <p2pvs/rsi/Telegram.h>

using namespace p2pvs::rsi;

namespace
{

const std::string kController = "<Rob TYPE=\"KUKA\">\n"
                                "  <RIst X=\"1312.5049\" Y=\"-12.0001\" Z=\"1620.2500\" A=\"179.9000\" B=\"-0.5000\" "
                                "C=\"90.0000\"/>\n"
                                "  <RSol X=\"1312.0000\" Y=\"-12.0000\" Z=\"1620.0000\" A=\"179.9000\" B=\"-0.5000\" "
                                "C=\"90.0000\"/>\n"
                                "  <AIPos A1=\"0.1000\" A2=\"-90.0000\" A3=\"90.0000\" A4=\"0.0000\" A5=\"45.0000\" "
                                "A6=\"-6.5000\"/>\n"
                                "  <ASPos A1=\"0.1000\" A2=\"-90.0000\" A3=\"90.0000\" A4=\"0.0000\" A5=\"45.0000\" "
                                "A6=\"-6.5000\"/>\n"
                                "  <Delay D=\"42\"/>\n"
                                "  <IPOC>123645634563</IPOC>\n"
                                "</Rob>";
const std::string kCompact = "<Rob Type=\"KUKA\"><RIst X=\"1312.5049\" Y=\"-12.0001\" Z=\"1620.2500\" A=\"179.9\" "
                             "B=\"-0.5\" C=\"90\"/><Delay D=\"0\"/><IPOC>4</IPOC></Rob>";
const char *kNumbers[24] = {"1312.5049", "-12.0001", "1620.2500", "179.9000", "-0.5000", "90.0000",
                            "1312.0000", "-12.0000", "1620.0000", "179.9000", "-0.5000", "90.0000",
                            "0.1000",    "-90.0000", "90.0000",   "0.0000",   "45.0000", "-6.5000",
                            "0.1000",    "-90.0000", "90.0000",   "0.0000",   "45.0000", "-6.5000"};

void BM_Baseline_strtod24(benchmark::State &state)
{
  p2pvs::bench::strtodFloor(state, kNumbers);
}
BENCHMARK(BM_Baseline_strtod24);

void BM_ParseControllerTelegram(benchmark::State &state)
{
  for (auto _ : state) {
    auto r = parseRobotTelegram(kController);
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * kController.size()));
}
BENCHMARK(BM_ParseControllerTelegram);

void BM_ParseCompactTelegram(benchmark::State &state)
{
  for (auto _ : state) {
    auto r = parseRobotTelegram(kCompact);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ParseCompactTelegram);

void BM_RejectTruncatedTelegram(benchmark::State &state)
{
  const std::string truncated = kController.substr(0, kController.size() - 10);
  for (auto _ : state) {
    auto r = parseRobotTelegram(truncated);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_RejectTruncatedTelegram);

void BM_WriteSensorReply(benchmark::State &state)
{
  SensorReply s;
  TelegramType::make("ImFree", s.type);
  s.rkorr = {0.123456, -0.05, 0.2, 0.01, -0.002, 0.15};
  s.ipoc = 123645634563u;
  TelegramBuffer buffer;
  for (auto _ : state) {
    WriteResult w = writeSensorReply(s, buffer.data(), buffer.size());
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(buffer.data());
  }
}
BENCHMARK(BM_WriteSensorReply);

} // namespace

int main(int argc, char **argv)
{
  benchmark::Initialize(&argc, argv);
  p2pvs::bench::TimesReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // CPU time: on a machine shared with other work the wall time also counts the time the thread waited.
  const p2pvs::bench::BenchTimes *base = reporter.find("BM_Baseline_strtod24");
  if (base && base->cpu > 0) {
    std::cout << "\nCPU time per call, and its ratio to strtod of the controller telegram's 24 numbers (same run):\n";
    for (const auto &[name, t] : reporter.times())
      std::cout << "  " << std::left << std::setw(30) << name << std::right << std::setw(8) << std::fixed
                << std::setprecision(0) << t.cpu << " ns CPU " << std::setw(8) << t.real << " ns wall  "
                << std::setprecision(2) << t.cpu / base->cpu << "x\n";
  }
  std::cout << "load average after: " << p2pvs::bench::loadAverage() << "\n";
  return 0;
}
