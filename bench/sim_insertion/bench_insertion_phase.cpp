// SPDX-License-Identifier: GPL-2.0-or-later
// The insertion phase's cost on one core: the c = 0.01 peg going in with the compliant strategy from 0.6 mm off the
// axis (the contact guides it in through the chamfer), against the 40 mm tube going in untouched (the contact
// simulation's free flight) as the baseline, back to back. Each iteration is one whole phase from a 30 mm stand-off
// on the kinematic robot. Counters: "rtf" simulated seconds per CPU second (1 = real time), "cycle_ms" CPU ms per
// 4 ms control cycle with the contact simulated, "contact_cycles" such cycles per phase.
#include <ctime>

#include <benchmark/benchmark.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/InsertionCampaign.h>

namespace
{

using namespace p2pvs;

double cpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void phase(benchmark::State &state, double clearance, double lateral)
{
  const RunSpec base = loadServoConfigFile("config/insertion_peg.yaml").run;
  InsertionCase k;
  k.clearance = clearance;
  k.lateral = lateral;
  k.strategy = CompliantStrategy{};
  double simulated = 0, cpuInContact = 0;
  long contactCycles = 0, phases = 0;
  for (auto _ : state) {
    const double t0 = cpuSeconds();
    const InsertionSummary s = runInsertionCase(base, k);
    const double spent = cpuSeconds() - t0;
    if (s.outcome != InsertionOutcome::inserted) {
      state.SkipWithError("the phase did not insert");
      break;
    }
    simulated += s.time;
    contactCycles += s.simulatedCycles;
    // Nearly all of the phase's CPU time goes to its contact cycles; the free approach is a few ms.
    cpuInContact += spent;
    ++phases;
  }
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["contact_cycles"] = phases ? double(contactCycles) / phases : 0;
  state.counters["cycle_ms"] = contactCycles ? 1e3 * cpuInContact / contactCycles : 0;
}

void TubeUntouched(benchmark::State &state)
{
  phase(state, 0.2, 0.0);
}

void PegThroughTheChamfer(benchmark::State &state)
{
  phase(state, 0.01, 0.6e-3);
}

} // namespace

BENCHMARK(TubeUntouched)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(PegThroughTheChamfer)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_MAIN();
