// SPDX-License-Identifier: GPL-2.0-or-later
#include "ScanCommand.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "Plots.h"
#include "Progress.h"
#include "Scan.h"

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
};

int runScanCommand(const ScanOptions &o)
{
  ScanConfig c = loadScanConfigFile(o.config);
  if (o.trials > 0)
    c.trials = o.trials;
  if (o.threads >= 0)
    c.threads = o.threads;
  std::filesystem::create_directories(o.out);
  const size_t n = scanGrid(c).size();
  Progress progress("scan", static_cast<int>(n));
  const std::vector<ScanRow> rows = runScan(c, [&progress](int done, int) { progress.update(done); });
  progress.finish();
  writeScanCsv((std::filesystem::path(o.out) / "scan.csv").string(), rows);
  int found = 0, inView = 0, foundInView = 0, trials = 0, reachable = 0;
  for (const ScanRow &r : rows) {
    reachable += r.reachable.value_or(false);
    found += r.found;
    trials += r.trials;
    inView += r.inView ? r.trials : 0;
    foundInView += r.inView ? r.found : 0;
  }
  std::cout << n << " viewpoints x " << c.trials << " trials: found " << found << "/" << trials << " frames; "
            << foundInView << "/" << inView << " of those with the whole hole in view; ";
  if (c.reach)
    std::cout << reachable << "/" << n << " viewpoints reachable by the KR120; ";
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
  sub->add_option("config", o->config, "Scan config (YAML), e.g. config/scan.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", o->out, "Output folder for scan.csv and the plots")->required();
  sub->add_option("--trials", o->trials, "Noise seeds per viewpoint (default: scan.trials)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--threads", o->threads, "Worker threads (0: every core)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--no-plots", o->noPlots, "Skip the PNG plots");
  sub->callback([o]() { throw CLI::RuntimeError(runScanCommand(*o)); });
}

} // namespace p2pvs
