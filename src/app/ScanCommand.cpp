// SPDX-License-Identifier: GPL-2.0-or-later
#include "ScanCommand.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "ConfigArgument.h"
#include "CsvTable.h"
#include "Plots.h"
#include "Progress.h"
#include "ResumableWork.h"
#include "Scan.h"
#include "StopSignal.h"

namespace p2pvs
{

namespace
{

struct ScanOptions {
  std::string config;
  std::string out;
  int trials = 0;
  int threads = -1;
  bool noPlots = false;
  bool resume = false;
};

//! The break map's summary from the rows on disk (this run's and an interrupted one's), then its plot.
int finishBreakMap(const RowJournal &journal, int n, const ScanOptions &o)
{
  const CsvTable t = readCsvTable(journal.path());
  const int done = static_cast<int>(t.rows.size());
  if (done < n)
    return reportInterrupted("cells", done, n, o.out);
  const size_t cBroken = t.column("broken");
  int broken = 0;
  for (const auto &row : t.rows)
    broken += row[cBroken] == "1";
  std::cout << n << " cells: " << n - broken << " hold, " << broken << " broken; wrote " << o.out << "/breakmap.csv\n";
  if (!o.noPlots && runPlotScript("plot_break_map.py", o.out) != 0)
    return 3;
  return 0;
}

int runScanCommand(const ScanOptions &o)
{
  // First: a signal from here on stops the work cleanly, however early it comes.
  const std::atomic<bool> &stop = installStopSignals();
  ScanConfig c = loadScanConfigFile(o.config);
  if (o.trials > 0)
    c.trials = o.trials;
  if (o.threads >= 0)
    c.threads = o.threads;
  const int n = static_cast<int>(scanGrid(c).size());
  const bool breakMap = c.breakMap.has_value();
  RowJournal journal =
      openJournal(o.out, breakMap ? "breakmap.csv" : "scan.csv", breakMap ? kBreakMapCsvHeader : scanCsvHeader(c.fixture.priors),
                  Provenance{breakMap ? "break map" : "scan", c.files, {{"trials", c.trials}}}, o.resume);
  const std::vector<int> todo = missingIndices(journal, 0, n);
  const int already = n - static_cast<int>(todo.size());
  if (o.resume)
    std::cout << "resuming: " << already << " of " << n << " viewpoints on disk\n";
  Progress progress(breakMap ? "break map" : "scan", n);
  BatchHooks<ScanRow> hooks;
  hooks.progress = [&progress, already](int done, int) { progress.update(already + done); };
  hooks.onRow = [&journal, breakMap](const ScanRow &r) {
    journal.append(r.index, breakMap ? breakMapCsvRow(r) : scanCsvRow(r));
  };
  hooks.stop = &stop;
  runScan(c, todo, hooks);
  progress.finish();
  journal.finish();
  if (breakMap)
    return finishBreakMap(journal, n, o);
  // The counts from the rows on disk: those of this run and those an interrupted one left.
  const CsvTable t = readCsvTable(journal.path());
  const size_t cInView = t.column("in_view"), cTrials = t.column("trials"), cFound = t.column("found"),
               cReach = t.column("reachable");
  int found = 0, inView = 0, foundInView = 0, trials = 0, reachable = 0;
  for (const auto &row : t.rows) {
    const int rowTrials = std::stoi(row[cTrials]), rowFound = std::stoi(row[cFound]);
    const bool rowInView = row[cInView] == "1";
    reachable += row[cReach] == "1";
    found += rowFound;
    trials += rowTrials;
    inView += rowInView ? rowTrials : 0;
    foundInView += rowInView ? rowFound : 0;
  }
  const int done = static_cast<int>(t.rows.size());
  if (done < n)
    return reportInterrupted("viewpoints", done, n, o.out);
  std::cout << n << " viewpoints x " << c.trials << " trials: found " << found << "/" << trials << " frames; "
            << foundInView << "/" << inView << " of those with the whole hole in view; ";
  if (c.reach)
    std::cout << reachable << "/" << n << " viewpoints reachable by the KR120; ";
  if (c.fixture.priors) {
    const size_t cRight = t.column("right_hole"), cWrong = t.column("wrong_hole"), cAmbiguous = t.column("ambiguous");
    int right = 0, wrong = 0, ambiguous = 0;
    for (const auto &row : t.rows) {
      right += std::stoi(row[cRight]);
      wrong += std::stoi(row[cWrong]);
      ambiguous += std::stoi(row[cAmbiguous]);
    }
    std::cout << "right hole " << right << ", wrong hole " << wrong << ", ambiguous " << ambiguous << " frames; ";
  }
  std::cout << "wrote " << o.out << "/scan.csv\n";
  if (!o.noPlots && runPlotScript("plot_scan.py", o.out) != 0)
    return 3;
  return 0;
}

} // namespace

void addScanCommand(CLI::App &app)
{
  auto o = std::make_shared<ScanOptions>();
  CLI::App *sub = app.add_subcommand("scan", "The viewpoint scan of Sec. III-B: where the rendered D435 and the "
                                             "detector find the hole");
  addConfigArgument(sub, o->config,
                    "Scan config (YAML), e.g. config/scan.yaml; with a break_map: section, the break map "
                    "(config/break_map.yaml, docs/breakmap.md)");
  sub->add_option("--out", o->out, "Output folder for scan.csv and the plots")->required();
  sub->add_option("--trials", o->trials, "Noise seeds per viewpoint (default: scan.trials)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--threads", o->threads, "Worker threads (0: every core)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--no-plots", o->noPlots, "Skip the PNG plots");
  sub->add_flag("--resume", o->resume, "Continue the interrupted scan in --out: only the viewpoints scan.csv lacks");
  sub->callback([o]() { throw CLI::RuntimeError(runScanCommand(*o)); });
}

} // namespace p2pvs
