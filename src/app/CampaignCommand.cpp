// SPDX-License-Identifier: GPL-2.0-or-later
#include "CampaignCommand.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include <p2pvs/config/ConfigNode.h>
#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Campaign.h>

#include "CampaignIo.h"
#include "ConfigArgument.h"
#include "Plots.h"
#include "Progress.h"
#include "ResumableWork.h"
#include "ServoLog.h"
#include "StopSignal.h"

namespace fs = std::filesystem;

namespace p2pvs
{

namespace
{

struct CampaignOptions {
  std::string config;
  std::string out;
  int runs = 0;
  int threads = -1;
  std::string shard;
  int replay = -1;
  bool noPlots = false;
  bool resume = false;
};

//! The whole config is read and checked before any run starts: a typo anywhere is an error now, not per run.
struct Loaded {
  RunSpec servo;
  CampaignSpec campaign;
  std::vector<std::string> files; //!< what the config read, for its provenance
};

Loaded load(const std::string &path)
{
  ServoConfigFile f = loadServoConfigFile(path);
  // A campaign runs many simulated runs side by side; a kuka_rsi robot is one real controller on one port.
  if (kukaRsiOf(f.run))
    throw ConfigError(path + ": key 'robot': expected a simulated robot (kinematic or kr120) for a campaign, got "
                             "kuka_rsi (run it with p2pvs servo)");
  // A live stream sees one robot, in real time: it cannot measure a campaign's random starts.
  if (std::holds_alternative<PoseStreamCameraSpec>(f.run.camera))
    throw ConfigError(path + ": key 'camera': a simulated camera (ideal or d435) for a campaign, not pose_stream");
  return {std::move(f.run), f.campaign, f.files};
}

std::pair<int, int> parseShard(const std::string &text)
{
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos)
      throw std::invalid_argument("");
    return {std::stoi(text.substr(0, slash)), std::stoi(text.substr(slash + 1))};
  } catch (const std::exception &) {
    throw CLI::ValidationError("--shard", "expected K/N with whole numbers, e.g. 3/8, got '" + text + "'");
  }
}

void writeSummary(const fs::path &dir, const nlohmann::json &j)
{
  std::ofstream out(dir / "summary.json");
  out << j.dump(2) << '\n';
}

int replay(const Loaded &l, const CampaignOptions &o)
{
  fs::create_directories(o.out);
  CampaignRow row;
  ServoSummary s;
  {
    ServoLog log((fs::path(o.out) / "log.csv").string());
    row = runCampaignRun(
        l.servo, l.campaign, o.replay, [&log](const CycleRecord &r) { log.write(r); }, &s);
  }
  writeRunsCsv((fs::path(o.out) / "runs.csv").string(), {row});
  std::cout << "run " << row.index << " (seed " << row.seed << "): " << row.status << ", "
            << (row.converged ? "converged" : "NOT converged") << ", final max|e| " << row.finalErrorMax << " m\n";
  writeSummaryJson((fs::path(o.out) / "summary.json").string(), s, l.servo);
  if (!o.noPlots && runPlotScript("plot_servo.py", o.out) != 0)
    return 3;
  return 0;
}

//! What identifies a campaign's rows: its config (by content), the program, the number of runs and the shard.
Provenance campaignProvenance(const Loaded &l, const std::string &shard)
{
  return {"campaign",
          l.files,
          {{"runs", l.campaign.runs}, {"shard", shard.empty() ? nlohmann::json(nullptr) : nlohmann::json(shard)}}};
}

int runCampaign(const CampaignOptions &o)
{
  // First: a signal from here on stops the work cleanly, however early it comes.
  const std::atomic<bool> &stop = installStopSignals();
  Loaded l = load(o.config);
  if (o.runs > 0)
    l.campaign.runs = o.runs;
  if (o.replay >= 0)
    return replay(l, o);
  int first = 0, last = l.campaign.runs;
  if (!o.shard.empty()) {
    const auto [k, n] = parseShard(o.shard);
    std::tie(first, last) = shardRange(l.campaign.runs, k, n);
  }
  const int threads = o.threads >= 0 ? o.threads : l.campaign.threads;
  RowJournal journal =
      openJournal(o.out, "runs.csv", runsCsvHeader(l.campaign), campaignProvenance(l, o.shard), o.resume);
  const std::vector<int> todo = missingIndices(journal, first, last);
  const int already = last - first - static_cast<int>(todo.size());
  if (o.resume)
    std::cout << "resuming: " << already << " of " << last - first << " runs on disk, " << todo.size() << " to run\n";
  Progress progress("campaign", last - first);
  BatchHooks<CampaignRow> hooks;
  hooks.progress = [&progress, already](int done, int) { progress.update(already + done); };
  hooks.onRow = [&journal](const CampaignRow &r) { journal.append(r.index, runsCsvRow(r)); };
  hooks.stop = &stop;
  runCampaignRuns(l.servo, l.campaign, todo, threads, hooks);
  progress.finish();
  journal.finish();
  // The summary is made from the rows as runs.csv holds them, so that a resumed campaign, whose first rows were
  // read back from it, gives the summary of one that ran in one go.
  const std::vector<CampaignRow> rows = readRunsCsv(journal.path());
  const bool interrupted = static_cast<int>(rows.size()) < last - first;
  nlohmann::json j = summarizeCampaign(rows, l.servo, l.campaign);
  j["config"] = o.config;
  j["campaign_runs"] = l.campaign.runs;
  j["shard"] = o.shard.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.shard);
  j["indices"] = {first, last};
  j["interrupted"] = interrupted;
  j["runs_missing"] = last - first - static_cast<int>(rows.size());
  writeSummary(o.out, j);
  if (interrupted)
    return reportInterrupted("runs", static_cast<int>(rows.size()), last - first, o.out);
  std::cout << "runs " << first << ".." << last - 1 << ": " << j["converged"] << "/" << j["runs"]
            << " converged (95% CI " << j["success_rate_ci95"][0] << " to " << j["success_rate_ci95"][1] << "), "
            << j["limit_violations"] << " limit violations; wrote " << o.out << "/runs.csv, summary.json\n";
  if (!o.noPlots && runPlotScript("plot_campaign.py", o.out) != 0)
    return 3;
  return 0;
}

struct MergeOptions {
  std::string config;
  std::vector<std::string> shards;
  std::string out;
  bool noPlots = false;
};

int runMerge(const MergeOptions &o)
{
  const Loaded l = load(o.config);
  // Shards of one campaign come from one config and one program; the rows' seeds alone would not tell.
  checkSameOrigin(o.shards, campaignProvenance(l, ""));
  std::map<int, CampaignRow> byIndex;
  for (const std::string &dir : o.shards) {
    const nlohmann::json s = nlohmann::json::parse(std::ifstream(fs::path(dir) / "summary.json"), nullptr, false);
    if (s.is_discarded() || s.value("interrupted", true))
      throw ConfigError((fs::path(dir) / "summary.json").string() +
                        ": not a finished shard (interrupted or missing; finish it with --resume first)");
    for (const CampaignRow &r : readRunsCsv((fs::path(dir) / "runs.csv").string())) {
      if (r.seed != l.campaign.seed + static_cast<unsigned int>(r.index))
        throw std::runtime_error(dir + "/runs.csv: run " + std::to_string(r.index) + " has seed " +
                                 std::to_string(r.seed) + ", not that of " + o.config + "'s campaign");
      if (!byIndex.emplace(r.index, r).second)
        throw std::runtime_error(dir + "/runs.csv: run " + std::to_string(r.index) + " is in two shards");
    }
  }
  std::vector<CampaignRow> rows;
  for (auto &kv : byIndex)
    rows.push_back(kv.second);
  fs::create_directories(o.out);
  writeRunsCsv((fs::path(o.out) / "runs.csv").string(), rows);
  nlohmann::json j = summarizeCampaign(rows, l.servo, l.campaign);
  j["config"] = o.config;
  j["merged_from"] = o.shards;
  j["interrupted"] = false; // every shard finished (checked above)
  j["runs_missing"] = 0;
  writeSummary(o.out, j);
  std::cout << "merged " << rows.size() << " runs from " << o.shards.size() << " shards into " << o.out << "\n";
  if (!o.noPlots && runPlotScript("plot_campaign.py", o.out) != 0)
    return 3;
  return 0;
}

} // namespace

void addCampaignCommands(CLI::App &app)
{
  auto o = std::make_shared<CampaignOptions>();
  CLI::App *sub = app.add_subcommand("campaign", "Seeded servo runs from random starts (the config's 'campaign' "
                                                 "section), on every core");
  addConfigArgument(sub, o->config, "Servo config (YAML) with an optional 'campaign' section");
  sub->add_option("--out", o->out, "Output folder for runs.csv, summary.json and the histograms")->required();
  sub->add_option("--runs", o->runs, "Number of runs (default: campaign.runs)")->check(CLI::PositiveNumber);
  sub->add_option("--threads", o->threads, "Worker threads (0: every core; default: campaign.threads)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--shard", o->shard, "Run only the K-th of N contiguous slices, e.g. 3/8 (same seeds)");
  sub->add_option("--replay", o->replay, "Run only run INDEX, with its full log.csv and plots")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--no-plots", o->noPlots, "Skip the PNG plots");
  sub->add_flag("--resume", o->resume,
                "Continue the interrupted campaign in --out: run only the runs runs.csv lacks (same config, "
                "program, --runs and --shard)");
  sub->callback([o]() { throw CLI::RuntimeError(runCampaign(*o)); });

  auto m = std::make_shared<MergeOptions>();
  CLI::App *merge = app.add_subcommand("merge", "Join the outputs of campaign shards (--shard K/N) into one");
  addConfigArgument(merge, m->config, "The campaign's config");
  merge->add_option("shards", m->shards, "Shard output folders")->required()->check(CLI::ExistingDirectory);
  merge->add_option("--out", m->out, "Output folder")->required();
  merge->add_flag("--no-plots", m->noPlots, "Skip the PNG plots");
  merge->callback([m]() { throw CLI::RuntimeError(runMerge(*m)); });
}

} // namespace p2pvs
