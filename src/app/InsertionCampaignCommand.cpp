// SPDX-License-Identifier: GPL-2.0-or-later
#include "InsertionCampaignCommand.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <visp3/core/vpMath.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/InsertionCampaign.h>

#include "InsertionReport.h"
#include "Plots.h"
#include "Progress.h"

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

void writeCaseHeader(std::ostream &o)
{
  o << "clearance,lateral_mm,tilt_deg,chamfer_mm,insert_speed,strategy,outcome,inserted,stop_reason,time,"
       "final_depth_mm,final_lateral_mm,final_tilt_deg,peak_force,peak_axial_force,peak_lateral_force,peak_torque,"
       "max_penetration_um,search_cycles,simulated_cycles\n";
}

void writeSummaryColumns(std::ostream &o, const InsertionSummary &s)
{
  o << toString(s.outcome) << "," << (s.outcome == InsertionOutcome::inserted) << ",\"" << s.stopReason << "\","
    << s.time << "," << 1e3 * s.finalDepth << "," << 1e3 * s.finalLateral << "," << vpMath::deg(s.finalTilt) << ","
    << s.peakForce << "," << s.peakAxialForce << "," << s.peakLateralForce << "," << s.peakTorque << ","
    << 1e6 * s.maxPenetration << "," << s.searchCycles << "," << s.simulatedCycles;
}

int runGrid(const Options &o, const RunSpec &spec)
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
  std::cout << cases.size() << " insertion cases on " << o.threads << " thread(s)\n";
  Progress progress("insertion cases", static_cast<int>(cases.size()));
  const std::vector<InsertionSummary> results =
      runInsertionCases(spec, cases, o.threads, [&](int done, int) { progress.update(done); });
  progress.finish();
  std::ofstream csv(fs::path(o.out) / "insertion_cases.csv");
  writeCaseHeader(csv);
  int inserted = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const InsertionCase &k = cases[i];
    const RunSpec caseSpec = insertionCaseSpec(spec, k);
    const InsertionSpec &s = *caseSpec.insertion;
    csv << k.clearance << "," << 1e3 * k.lateral << "," << vpMath::deg(k.tilt) << ","
        << 1e3 * s.physics.bore.chamferWidth << "," << s.insertSpeed << "," << strategyName(k.strategy) << ",";
    writeSummaryColumns(csv, results[i]);
    csv << "\n";
    inserted += results[i].outcome == InsertionOutcome::inserted;
  }
  csv.close();
  std::cout << inserted << "/" << cases.size() << " inserted; wrote " << o.out << "/insertion_cases.csv\n";
  if (!o.noPlots && runPlotScript("plot_insertion_campaign.py", o.out) != 0) {
    std::cerr << "error: the success map could not be made (scripts/plot_insertion_campaign.py)\n";
    return 3;
  }
  return 0;
}

int runChain(const Options &o, const RunSpec &spec, const CampaignSpec &campaign)
{
  const int last = o.first + o.chain;
  std::cout << "whole chain: runs " << o.first << " to " << last - 1 << " on " << o.threads << " thread(s)\n";
  Progress progress("whole-chain runs", o.chain);
  const std::vector<ChainRun> rows =
      runChainCampaign(spec, campaign, o.first, last, o.threads, [&](int done, int) { progress.update(done); });
  progress.finish();
  std::ofstream csv(fs::path(o.out) / "chain_runs.csv");
  csv << "index,seed,servo_status,converged,final_error_max,start_lateral_mm,start_tilt_deg,outcome,inserted,"
         "stop_reason,time,final_depth_mm,final_lateral_mm,final_tilt_deg,peak_force,peak_axial_force,"
         "peak_lateral_force,peak_torque,max_penetration_um,search_cycles,simulated_cycles\n";
  int inserted = 0;
  nlohmann::json outcomes = nlohmann::json::object();
  double peakForce = 0, maxTime = 0;
  for (const ChainRun &r : rows) {
    csv << r.servo.index << "," << r.servo.seed << ",\"" << r.servo.status << "\"," << r.servo.converged << ","
        << r.servo.finalErrorMax << "," << 1e3 * r.insertion.startLateral << "," << vpMath::deg(r.insertion.startTilt)
        << ",";
    writeSummaryColumns(csv, r.insertion);
    csv << "\n";
    inserted += r.insertion.outcome == InsertionOutcome::inserted;
    const std::string name = toString(r.insertion.outcome);
    outcomes[name] = outcomes.value(name, 0) + 1;
    peakForce = std::max(peakForce, r.insertion.peakForce);
    maxTime = std::max(maxTime, r.insertion.time);
  }
  // Wilson's 95 % interval of the success rate.
  const double n = std::max(1, o.chain), p = inserted / n, z = 1.959963984540054;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  nlohmann::json j;
  j["runs"] = o.chain;
  j["first"] = o.first;
  j["inserted"] = inserted;
  j["success_rate"] = p;
  j["wilson95"] = {centre - half, centre + half};
  j["outcomes"] = outcomes;
  j["peak_force_max"] = peakForce;
  j["phase_time_max"] = maxTime;
  j["strategy"] = strategyName(spec.insertion->strategy);
  j["config"] = spec.source;
  std::ofstream(fs::path(o.out) / "chain_summary.json") << std::setw(2) << j << "\n";
  std::cout << inserted << "/" << o.chain << " inserted (Wilson 95% " << centre - half << " to " << centre + half
            << "); wrote " << o.out << "/chain_runs.csv, chain_summary.json\n";
  return 0;
}

int runCommand(const Options &o)
{
  const ServoConfigFile f = loadServoConfigFile(o.config);
  if (!f.run.insertion) {
    std::cerr << "error: " << o.config << " has no insertion section\n";
    return 2;
  }
  fs::create_directories(o.out);
  return o.chain > 0 ? runChain(o, f.run, f.campaign) : runGrid(o, f.run);
}

} // namespace

void addInsertionCampaignCommand(CLI::App &app)
{
  auto o = std::make_shared<Options>();
  CLI::App *sub = app.add_subcommand(
      "insertion-campaign", "The insertion phase over a grid of clearance, residual error, tilt, chamfer, speed and "
                            "strategy (or --chain N whole-chain runs)");
  sub->add_option("config", o->config, "Servo config with an insertion section, e.g. config/insertion_peg.yaml")
      ->required()
      ->check(CLI::ExistingFile);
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
  sub->callback([o]() { throw CLI::RuntimeError(runCommand(*o)); });
}

} // namespace p2pvs
