// SPDX-License-Identifier: GPL-2.0-or-later
#include "ServoCommand.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include <visp3/core/vpMath.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/InsertionPhase.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/ServoLoop.h>

#include "ConfigArgument.h"
#include "InsertionReport.h"
#include "Plots.h"
#include "RsiJson.h"
#include "ServoLog.h"
#include "StopSignal.h"
#include "video/ServoVideo.h"

namespace p2pvs
{

namespace
{

struct ServoOptions {
  std::string config;
  std::string out;
  bool noPlots = false;
  VideoCliOptions video;
};

void printSummary(const ServoSummary &s, const RunSpec &c)
{
  std::cout << "status " << s.status << ", " << (s.converged ? "converged" : "NOT converged") << " to " << c.tolerance
            << " m";
  if (s.tConverged)
    std::cout << " at t = " << *s.tConverged << " s after the start";
  std::cout << "\n";
  for (const auto &tc : s.tConvergedAt) {
    std::cout << "  max|e| stays under " << tc.first << " m from ";
    if (tc.second)
      std::cout << *tc.second << " s\n";
    else
      std::cout << "(never)\n";
  }
  std::cout << "  final max|e| " << s.finalErrorMax << " m; max speeds " << s.maxVNorm << " m/s (cap " << c.vMax
            << "), " << vpMath::deg(s.maxWNorm) << " deg/s (cap " << vpMath::deg(c.wMax) << ")\n";
}

int runServoCommand(const ServoOptions &o)
{
  // The whole file is read and checked, its campaign section too: the same file serves `p2pvs campaign`.
  const RunSpec config = loadServoConfigFile(o.config).run;
  std::filesystem::create_directories(o.out);
  Rig rig = makeRig(config);
  std::unique_ptr<VideoRecorder> video = makeServoVideo(o.video, o.out, config, rig);
  if (rig.setStopRequest) // Ctrl-C: zero corrections until the controller stops
    rig.setStopRequest(&installStopSignals());
  if (rig.connect) {
    std::cout << "kuka_rsi: listening, waiting for the controller's first telegram" << std::endl;
    const std::string why = rig.connect();
    if (rig.rsiReport && !rig.rsiReport().realtime.ok)
      std::cout << "kuka_rsi: " << rig.rsiReport().realtime.message << std::endl;
    if (!why.empty()) {
      std::cerr << "error: " << why << "\n";
      return 4;
    }
  }
  ServoSummary summary;
  std::optional<KukaRsiReport> rsiReport;
  std::optional<InsertionSummary> insertion;
  {
    // With an insertion phase, log.csv carries its columns too (zero during the servo).
    std::vector<std::string> columns = rig.logColumns;
    if (config.insertion)
      for (const std::string &col : insertionLogColumns())
        columns.push_back(col);
    if (config.safety.enabled) // last, so that every other column keeps its place
      for (const std::string &col : safetyLogColumns())
        columns.push_back(col);
    ServoLog log((std::filesystem::path(o.out) / "log.csv").string(), columns);
    std::vector<double> extra;
    auto observe = [&](const CycleRecord &r, const InsertionCycle *ic) {
      if (rig.joints)
        rig.joints->observe();
      extra.clear();
      if (rig.logValues)
        rig.logValues(extra);
      if (config.insertion)
        appendInsertionLogValues(ic ? *ic : InsertionCycle{}, extra);
      if (config.safety.enabled)
        appendSafetyLogValues(ic ? SafetyMargins{} : r.safety, extra);
      log.write(r, extra);
      if (video && rig.depth) {
        const DepthView d = rig.depth();
        video->observe(r, d.depth, d.camera, ic, d.detection, d.priors);
      } else if (video) {
        video->observe(r, nullptr, nullptr, ic);
      }
    };
    const RunWithInsertion run = runServoAndInsertion(
        config, *rig.robot, *rig.sensor, rig.believedWMt, [&](const CycleRecord &r) { observe(r, nullptr); },
        [&](const CycleRecord &r, const InsertionCycle &ic) { observe(r, &ic); });
    summary = run.servo;
    insertion = run.insertion;
    if (rig.rsiReport) {
      rsiReport = rig.rsiReport();
      // Done with the link: the robot answers the telegram still pending with zero, so that a controller holding
      // the last correction (HOLDON) holds nothing while this process writes its files.
      rig.robot.reset();
    }
  } // the log is complete on disk before the plots read it
  const std::optional<JointsReport> joints =
      rig.joints ? std::optional<JointsReport>(rig.joints->report()) : std::nullopt;
  const std::vector<std::pair<std::string, double>> cameraCounters =
      rig.cameraCounters ? rig.cameraCounters() : std::vector<std::pair<std::string, double>>{};
  const std::string summaryPath = (std::filesystem::path(o.out) / "summary.json").string();
  writeSummaryJson(summaryPath, summary, config, joints, cameraCounters);
  if (rsiReport)
    addToJsonFile(summaryPath, "rsi", kukaRsiReportJson(*rsiReport));
  if (insertion)
    addInsertionToSummary(summaryPath, *insertion);
  printSummary(summary, config);
  if (!summary.safety.message.empty())
    std::cout << "  safety: stopped (" << summary.status << "): " << summary.safety.message << "\n";
  if (insertion)
    std::cout << describe(*insertion) << "\n";
  if (!cameraCounters.empty()) {
    std::cout << "  " << cameraName(config.camera) << ":";
    for (const auto &[name, value] : cameraCounters)
      std::cout << " " << name << " " << value;
    std::cout << "\n";
  }
  if (rsiReport) {
    const rsi::LinkStatistics &l = rsiReport->link;
    std::cout << "  kuka_rsi: " << l.telegrams << " telegrams, " << l.replies << " replies, latency p50 "
              << 1e6 * l.latency.p50 << " us, p99 " << 1e6 * l.latency.p99 << " us, max " << 1e6 * l.latency.max
              << " us; " << l.lateReplies << " late, " << l.rejected << " rejected, " << l.wrongSender
              << " from a wrong sender; controller's Delay +" << l.controllerDelayIncrease() << "\n";
  }
  if (joints) {
    std::cout << "  " << robotName(config.robot) << ": measured max speeds " << summary.maxMeasuredVNorm << " m/s, "
              << vpMath::deg(summary.maxMeasuredWNorm) << " deg/s; joint limit "
              << (joints->limitCrossed ? "CROSSED" : "never crossed") << "; largest tool tracking error "
              << 1000 * joints->maxToolTrackingError << " mm\n";
  }
  std::cout << "wrote " << o.out << "/log.csv, " << o.out << "/summary.json\n";
  if (video)
    std::cout << describe(video->finish()) << "\n";
  if (!o.noPlots && runPlotScript("plot_servo.py", o.out) != 0) {
    std::cerr << "error: the plots could not be made (scripts/plot_servo.py with /usr/bin/python3 and matplotlib)\n";
    return 3;
  }
  if (!o.noPlots && insertion && runPlotScript("plot_insertion.py", o.out) != 0) {
    std::cerr << "error: the insertion plot could not be made (scripts/plot_insertion.py)\n";
    return 3;
  }
  // On a real robot a run that ended early (link lost, cap, Ctrl-C) is an error a script must see; so is a run the
  // safety envelope stopped, on any robot.
  if ((rsiReport && summary.status != "ok") || !summary.safety.message.empty())
    return 4;
  return 0;
}

} // namespace

void addServoCommand(CLI::App &app)
{
  auto opts = std::make_shared<ServoOptions>();
  CLI::App *sub = app.add_subcommand("servo", "Run the point-to-plane visual servo from a config (see config/)");
  addConfigArgument(sub, opts->config, "Servo config (YAML), e.g. config/paper_experiment.yaml");
  sub->add_option("--out", opts->out, "Output folder for log.csv, summary.json and the PNG plots")->required();
  sub->add_flag("--no-plots", opts->noPlots, "Write the log and the summary only");
  addVideoOptions(*sub, opts->video);
  sub->callback([opts]() { throw CLI::RuntimeError(runServoCommand(*opts)); });
}

} // namespace p2pvs
