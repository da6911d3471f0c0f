// SPDX-License-Identifier: GPL-2.0-or-later
#include "CalibrateCaptureCommand.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <unistd.h>

#include <p2pvs/config/CalibrationCaptureConfig.h>

#include "CalibrationDatasetWriter.h"
#include "ConfigArgument.h"
#include "StopSignal.h"

namespace p2pvs
{

namespace
{

struct CalibrateCaptureOptions {
  std::string config;
  std::string out;
};

//! Thrown from the progress callback when a signal asked the work to stop.
struct Stopped {
};

int runCalibrateCapture(const CalibrateCaptureOptions &o)
{
  namespace fs = std::filesystem;
  const fs::path out(o.out);
  if (fs::exists(out) && !(fs::is_directory(out) && fs::is_empty(out))) {
    std::cerr << "error: " << o.out << " exists and is not an empty folder: choose another --out\n";
    return 2;
  }
  const CalibrationCaptureSpec spec = loadCalibrationCaptureConfigFile(o.config);
  const std::atomic<bool> &stop = installStopSignals();
  std::cerr << "calibrate-capture: " << spec.plan.poses << " poses of a " << spec.target.kindName() << ", "
            << spec.camera.width << "x" << spec.camera.height << " infrared, "
            << (spec.modelError.any() ? "robot with its model error" : "exact robot") << "\n";
  CalibrationCaptureResult result;
  try {
    result = runCalibrationCapture(spec, [&](size_t done, size_t total) {
      std::cerr << "  pose " << done << " of " << total << " captured\n";
      if (stop.load())
        throw Stopped{};
    });
  } catch (const CalibrationPlanError &e) {
    std::cerr << "error: " << o.config << ": " << e.what() << "\n";
    return 2;
  } catch (const Stopped &) {
    std::cerr << "stopped: nothing written\n";
    return stoppedExitCode();
  }
  // Everything into a hidden sibling first, renamed at the end: an interrupted run leaves no folder that looks
  // like a dataset.
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  fs::create_directories(parent);
  const fs::path temp = parent / ("." + out.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(temp);
  fs::create_directories(temp);
  try {
    writeCalibrationDataset(temp.string(), spec, result);
    if (fs::exists(out))
      fs::remove(out); // empty, checked above
    fs::rename(temp, out);
  } catch (...) {
    fs::remove_all(temp);
    throw;
  }
  double worstMm = 0;
  for (const CapturedPose &p : result.poses)
    worstMm = std::max(worstMm, 1e3 * (p.rMeReported.inverse() * p.rMeTrue).getTranslationVector().frobeniusNorm());
  std::cout << "wrote " << result.poses.size() << " views to " << o.out
            << " (image-%d.png, pose_rPe_%d.yaml, camera.xml, target.yaml, calib_poses.src; truth.yaml and "
               "eMc_true.yaml hold the simulator's truth)\n";
  if (spec.modelError.any())
    std::cout << "  the reported flange poses are the controller's: up to " << worstMm << " mm off the true ones\n";
  return 0;
}

} // namespace

void addCalibrateCaptureCommand(CLI::App &app)
{
  auto opts = std::make_shared<CalibrateCaptureOptions>();
  CLI::App *sub = app.add_subcommand(
      "calibrate-capture", "Simulate an eye-in-hand calibration dataset in ViSP's layout (docs/calibration.md)");
  addConfigArgument(sub, opts->config, "Capture config (YAML), e.g. config/calibrate_capture.yaml");
  sub->add_option("--out", opts->out, "The dataset's folder (new, or empty)")->required();
  sub->callback([opts]() { throw CLI::RuntimeError(runCalibrateCapture(*opts)); });
}

} // namespace p2pvs
