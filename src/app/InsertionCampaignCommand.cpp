// SPDX-License-Identifier: GPL-2.0-or-later
#include "InsertionCampaignCommand.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <visp3/core/vpMath.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/InsertionCampaign.h>

#include "CampaignIo.h"
#include "ConfigArgument.h"
#include "CsvTable.h"
#include "InsertionReport.h"
#include "Plots.h"
#include "Progress.h"
#include "ResumableWork.h"
#include "StopSignal.h"

namespace fs = std::filesystem;

namespace p2pvs
{

namespace
{

struct Options {
  std::string config;
  std::string out;
  std::vector<double> clearance{0.01, 0.2};
  std::vector<double> lateralMm{0, 0.25, 0.5, 1, 1.5, 2, 3};
  std::vector<double> tiltDeg{0, 0.5, 1, 2, 3};
  std::vector<double> chamferMm;
  std::vector<double> speed;
  std::vector<std::string> strategies{"feed", "compliant", "spiral"};
  int chain = 0;
  int first = 0;
  int threads = 1;
  bool noPlots = false;
  bool resume = false;
};

//! The strategy named on the command line: the config's own options when it names the same one, else defaults.
InsertionStrategy strategyNamed(const std::string &name, const InsertionStrategy &config)
{
  if (name == strategyName(config))
    return config;
  if (name == "feed")
    return FeedStrategy{};
  if (name == "servo_then_feed")
    return ServoThenFeedStrategy{};
  if (name == "compliant")
    return CompliantStrategy{};
  if (name == "spiral")
    return SpiralStrategy{};
  throw CLI::ValidationError("--strategies", "feed, servo_then_feed, compliant or spiral, got '" + name + "'");
}

const char *const kCaseHeader =
    "case,clearance,lateral_mm,tilt_deg,chamfer_mm,insert_speed,strategy,outcome,inserted,stop_reason,time,"
    "final_depth_mm,final_lateral_mm,final_tilt_deg,peak_force,peak_axial_force,peak_lateral_force,peak_torque,"
    "max_penetration_um,search_cycles,simulated_cycles";
const char *const kChainHeader =
    "index,seed,servo_status,converged,final_error_max,start_lateral_mm,start_tilt_deg,outcome,inserted,"
    "stop_reason,time,final_depth_mm,final_lateral_mm,final_tilt_deg,peak_force,peak_axial_force,"
    "peak_lateral_force,peak_torque,max_penetration_um,search_cycles,simulated_cycles";

void writeSummaryColumns(std::ostream &o, const InsertionSummary &s)
{
  o << toString(s.outcome) << "," << (s.outcome == InsertionOutcome::inserted) << "," << csvQuoted(s.stopReason) << ","
    << s.time << "," << 1e3 * s.finalDepth << "," << 1e3 * s.finalLateral << "," << vpMath::deg(s.finalTilt) << ","
    << s.peakForce << "," << s.peakAxialForce << "," << s.peakLateralForce << "," << s.peakTorque << ","
    << 1e6 * s.maxPenetration << "," << s.searchCycles << "," << s.simulatedCycles;
}

std::vector<InsertionCase> gridCases(const Options &o, const RunSpec &spec)
{
  std::vector<InsertionCase> cases;
  const std::vector<double> chamfers = o.chamferMm.empty() ? std::vector<double>{-1} : o.chamferMm;
  const std::vector<double> speeds = o.speed.empty() ? std::vector<double>{-1} : o.speed;
  for (const std::string &name : o.strategies)
    for (double c : o.clearance)
      for (double ch : chamfers)
        for (double v : speeds)
          for (double tilt : o.tiltDeg)
            for (double lat : o.lateralMm) {
              InsertionCase k;
              k.clearance = c;
              k.lateral = lat * 1e-3;
              k.tilt = vpMath::rad(tilt);
              k.chamfer = ch < 0 ? -1 : ch * 1e-3;
              k.speed = v;
              k.strategy = strategyNamed(name, spec.insertion->strategy);
              cases.push_back(k);
            }
  return cases;
}

std::string caseRow(int index, const InsertionCase &k, const RunSpec &spec, const InsertionSummary &result)
{
  const RunSpec caseSpec = insertionCaseSpec(spec, k);
  const InsertionSpec &s = *caseSpec.insertion;
  std::ostringstream row;
  row << index << "," << k.clearance << "," << 1e3 * k.lateral << "," << vpMath::deg(k.tilt) << ","
      << 1e3 * s.physics.bore.chamferWidth << "," << s.insertSpeed << "," << strategyName(k.strategy) << ",";
  writeSummaryColumns(row, result);
  return row.str();
}

std::string chainRow(const ChainRun &r)
{
  std::ostringstream row;
  row << r.servo.index << "," << r.servo.seed << "," << csvQuoted(r.servo.status) << "," << r.servo.converged << ","
      << r.servo.finalErrorMax << "," << 1e3 * r.insertion.startLateral << "," << vpMath::deg(r.insertion.startTilt)
      << ",";
  writeSummaryColumns(row, r.insertion);
  if (r.servo.mount)
    row << mountErrorValues(r.servo);
  return row.str();
}

//! Wilson's 95 % interval of a success rate of k in n.
std::pair<double, double> wilson95(int k, int n)
{
  const double nn = std::max(1, n), p = k / nn, z = 1.959963984540054;
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  return {centre - half, centre + half};
}

//! How many rows of `t` say inserted, and how many rows say each outcome.
int countInserted(const CsvTable &t, nlohmann::json *outcomes = nullptr)
{
  const size_t outcome = t.column("outcome");
  int inserted = 0;
  for (const auto &row : t.rows) {
    inserted += row[outcome] == "inserted";
    if (outcomes)
      (*outcomes)[row[outcome]] = outcomes->value(row[outcome], 0) + 1;
  }
  return inserted;
}

int runGrid(const Options &o, const RunSpec &spec, const std::vector<std::string> &files)
{
  const std::vector<InsertionCase> cases = gridCases(o, spec);
  const int total = static_cast<int>(cases.size());
  // The command line's lists decide the cases, as the config does.
  const Provenance p{"insertion-campaign",
                     files,
                     {{"mode", "grid"},
                      {"clearance", o.clearance},
                      {"lateral_mm", o.lateralMm},
                      {"tilt_deg", o.tiltDeg},
                      {"chamfer_mm", o.chamferMm},
                      {"speed", o.speed},
                      {"strategies", o.strategies}}};
  RowJournal journal = openJournal(o.out, "insertion_cases.csv", kCaseHeader, p, o.resume);
  const std::vector<int> todo = missingIndices(journal, 0, total);
  const int already = total - static_cast<int>(todo.size());
  std::cout << total << " insertion cases on " << o.threads << " thread(s)";
  if (o.resume)
    std::cout << " (resuming: " << already << " on disk)";
  std::cout << "\n";
  Progress progress("insertion cases", total);
  BatchHooks<InsertionCaseResult> hooks;
  hooks.progress = [&progress, already](int done, int) { progress.update(already + done); };
  hooks.onRow = [&](const InsertionCaseResult &r) {
    journal.append(r.index, caseRow(r.index, cases[r.index], spec, r.summary));
  };
  hooks.stop = &installStopSignals();
  runInsertionCases(spec, cases, todo, o.threads, hooks);
  progress.finish();
  journal.finish();
  const CsvTable t = readCsvTable(journal.path());
  const int done = static_cast<int>(t.rows.size()), inserted = countInserted(t);
  nlohmann::json j;
  j["cases"] = total;
  j["finished"] = done;
  j["inserted"] = inserted;
  j["interrupted"] = done < total;
  j["config"] = spec.source;
  std::ofstream(fs::path(o.out) / "summary.json") << std::setw(2) << j << "\n";
  if (done < total)
    return reportInterrupted("insertion cases", done, total, o.out);
  std::cout << inserted << "/" << total << " inserted; wrote " << o.out << "/insertion_cases.csv\n";
  if (!o.noPlots && runPlotScript("plot_insertion_campaign.py", o.out) != 0) {
    std::cerr << "error: the success map could not be made (scripts/plot_insertion_campaign.py)\n";
    return 3;
  }
  return 0;
}

int runChain(const Options &o, const RunSpec &spec, const CampaignSpec &campaign, const std::vector<std::string> &files)
{
  const int last = o.first + o.chain;
  const Provenance p{"insertion-campaign", files, {{"mode", "chain"}, {"first", o.first}, {"chain", o.chain}}};
  RowJournal journal = openJournal(
      o.out, "chain_runs.csv",
      kChainHeader + std::string(campaign.mountError.any() ? std::string(",") + kMountErrorColumns : ""), p, o.resume);
  const std::vector<int> todo = missingIndices(journal, o.first, last);
  const int already = o.chain - static_cast<int>(todo.size());
  std::cout << "whole chain: runs " << o.first << " to " << last - 1 << " on " << o.threads << " thread(s)";
  if (o.resume)
    std::cout << " (resuming: " << already << " on disk)";
  std::cout << "\n";
  Progress progress("whole-chain runs", o.chain);
  BatchHooks<ChainRun> hooks;
  hooks.progress = [&progress, already](int done, int) { progress.update(already + done); };
  hooks.onRow = [&journal](const ChainRun &r) { journal.append(r.servo.index, chainRow(r)); };
  hooks.stop = &installStopSignals();
  runChainCampaign(spec, campaign, todo, o.threads, hooks);
  progress.finish();
  journal.finish();
  // From the rows on disk, so that a resumed campaign's summary is that of one run in one go.
  const CsvTable t = readCsvTable(journal.path());
  nlohmann::json outcomes = nlohmann::json::object();
  const int done = static_cast<int>(t.rows.size()), inserted = countInserted(t, &outcomes);
  double peakForce = 0, maxTime = 0;
  for (const auto &row : t.rows) {
    peakForce = std::max(peakForce, std::stod(row[t.column("peak_force")]));
    maxTime = std::max(maxTime, std::stod(row[t.column("time")]));
  }
  const auto [lo, hi] = wilson95(inserted, done);
  nlohmann::json j;
  j["runs"] = done;
  j["first"] = o.first;
  j["inserted"] = inserted;
  j["success_rate"] = inserted / static_cast<double>(std::max(1, done));
  j["wilson95"] = {lo, hi};
  j["outcomes"] = outcomes;
  j["peak_force_max"] = peakForce;
  j["phase_time_max"] = maxTime;
  j["strategy"] = strategyName(spec.insertion->strategy);
  j["config"] = spec.source;
  j["interrupted"] = done < o.chain;
  j["runs_missing"] = o.chain - done;
  if (campaign.mountError.any()) {
    // The camera mount errors drawn (docs/calibration.md): the tool's final true alignment over the runs.
    std::vector<double> lateral, axis;
    for (const auto &row : t.rows) {
      lateral.push_back(std::stod(row[t.column("servo_lateral_mm")]));
      axis.push_back(std::stod(row[t.column("servo_axis_deg")]));
    }
    j["mount_error"] = {
        {"translation_sd_mm", 1e3 * campaign.mountError.translation},
        {"rotation_sd_deg", vpMath::deg(campaign.mountError.rotation)},
        {"servo_final_lateral_mm_max", lateral.empty() ? 0.0 : *std::max_element(lateral.begin(), lateral.end())},
        {"servo_final_axis_deg_max", axis.empty() ? 0.0 : *std::max_element(axis.begin(), axis.end())}};
  }
  std::ofstream(fs::path(o.out) / "chain_summary.json") << std::setw(2) << j << "\n";
  if (done < o.chain)
    return reportInterrupted("whole-chain runs", done, o.chain, o.out);
  std::cout << inserted << "/" << o.chain << " inserted (Wilson 95% " << lo << " to " << hi << "); wrote " << o.out
            << "/chain_runs.csv, chain_summary.json\n";
  return 0;
}

int runCommand(const Options &o)
{
  // First: a signal from here on stops the work cleanly, however early it comes.
  installStopSignals();
  const ServoConfigFile f = loadServoConfigFile(o.config);
  if (!f.run.insertion) {
    std::cerr << "error: " << o.config << " has no insertion section\n";
    return 2;
  }
  return o.chain > 0 ? runChain(o, f.run, f.campaign, f.files) : runGrid(o, f.run, f.files);
}

} // namespace

void addInsertionCampaignCommand(CLI::App &app)
{
  auto o = std::make_shared<Options>();
  CLI::App *sub = app.add_subcommand(
      "insertion-campaign", "The insertion phase over a grid of clearance, residual error, tilt, chamfer, speed and "
                            "strategy (or --chain N whole-chain runs)");
  addConfigArgument(sub, o->config, "Servo config with an insertion section, e.g. config/insertion_peg.yaml");
  sub->add_option("--out", o->out, "Output folder")->required();
  sub->add_option("--clearance", o->clearance, "Clearance ratios c = (D - d)/D")->delimiter(',');
  sub->add_option("--lateral-mm", o->lateralMm, "Residual lateral errors of the servo (mm)")->delimiter(',');
  sub->add_option("--tilt-deg", o->tiltDeg, "Residual tilts (deg)")->delimiter(',');
  sub->add_option("--chamfer-mm", o->chamferMm, "45 degree chamfer widths (mm; default: the config's)")->delimiter(',');
  sub->add_option("--speed", o->speed, "Insert speeds (m/s; default: the config's)")->delimiter(',');
  sub->add_option("--strategies", o->strategies, "feed, servo_then_feed, compliant, spiral")->delimiter(',');
  sub->add_option("--chain", o->chain, "Instead of the grid: this many whole-chain runs (servo, then insertion)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--first", o->first, "Index of the first whole-chain run (a slice)")->check(CLI::NonNegativeNumber);
  sub->add_option("--threads", o->threads, "Worker threads (0: every core)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--no-plots", o->noPlots, "No success map");
  sub->add_flag("--resume", o->resume,
                "Continue the interrupted campaign in --out: run only the cases (or chain runs) its CSV lacks");
  sub->callback([o]() { throw CLI::RuntimeError(runCommand(*o)); });
}

} // namespace p2pvs
