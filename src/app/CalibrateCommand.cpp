// SPDX-License-Identifier: GPL-2.0-or-later
#include "CalibrateCommand.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>
#include <unistd.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpPoseVector.h>
#include <visp3/core/vpThetaUVector.h>

#include <p2pvs/calib/Calibration.h>
#include <p2pvs/calib/CalibrationError.h>
#include <p2pvs/loop/KukaPose.h>

#include "Plots.h"

namespace fs = std::filesystem;

namespace p2pvs
{

namespace
{

struct CalibrateOptions {
  std::string dir;
  std::string out;
  DatasetPatterns patterns;
  std::string target;
  std::string chessboard; //!< COLSxROWS
  double square = 0;
  std::string tagFamily;
  double tagSize = 0;
  std::string tool; //!< eMt, x,y,z,a,b,c (m, deg)
  unsigned int seed = 1;
  unsigned int bootstrap = 200;
  bool noPlots = false;
  std::string robotAccuracy; //!< MM,DEG
  double accuracyMm = 0, accuracyDeg = 0;
};

CalibrationTarget targetOf(const CalibrateOptions &o)
{
  const int given = (o.target.empty() ? 0 : 1) + (o.chessboard.empty() ? 0 : 1) + (o.tagFamily.empty() ? 0 : 1);
  if (given > 1)
    throw CalibrationError("bad_target", "give one of --target, --chessboard (with --square) or --tag-family (with "
                                         "--tag-size)");
  if (!o.chessboard.empty()) {
    int cols = 0, rows = 0;
    char x = 0, rest = 0;
    if (std::sscanf(o.chessboard.c_str(), "%d%c%d%c", &cols, &x, &rows, &rest) != 3 || (x != 'x' && x != 'X'))
      throw CalibrationError("bad_target",
                             "--chessboard: expected COLSxROWS (inner corners), got '" + o.chessboard + "'");
    return chessboardTarget(cols, rows, o.square);
  }
  if (!o.tagFamily.empty())
    return singleTagTarget(o.tagFamily, o.tagSize);
  const std::string file = o.target.empty() ? (fs::path(o.dir) / "target.yaml").string() : o.target;
  if (!fs::exists(file))
    throw CalibrationError("bad_target", file + ": no target description (give --target, --chessboard COLSxROWS "
                                                "--square M or --tag-family F --tag-size M)");
  return loadTargetFile(file);
}

nlohmann::json poseJson(const vpHomogeneousMatrix &M)
{
  const vpPoseVector p(M);
  const std::array<double, 6> k = kukaFromPose(M);
  return {{"t_m", {p[0], p[1], p[2]}},
          {"thetau_deg", {vpMath::deg(p[3]), vpMath::deg(p[4]), vpMath::deg(p[5])}},
          {"kuka", std::vector<double>(k.begin(), k.end())}};
}

nlohmann::json number(double v)
{
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string kukaLine(const vpHomogeneousMatrix &M)
{
  const std::array<double, 6> k = kukaFromPose(M);
  std::ostringstream s;
  s << std::fixed << "[" << std::setprecision(6) << k[0] << ", " << k[1] << ", " << k[2] << ", " << std::setprecision(4)
    << k[3] << ", " << k[4] << ", " << k[5] << "]";
  return s.str();
}

nlohmann::json matrixJson(const vpMatrix &M)
{
  nlohmann::json rows = nlohmann::json::array();
  for (unsigned a = 0; a < M.getRows(); ++a) {
    std::vector<double> row(M.getCols());
    for (unsigned b = 0; b < M.getCols(); ++b)
      row[b] = M[a][b];
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json targetJson(const CalibrationTarget &t)
{
  nlohmann::json j;
  j["source"] = t.source;
  if (t.kind == TargetKind::Chessboard) {
    j["kind"] = "chessboard";
    j["cols"] = t.cols;
    j["rows"] = t.rows;
    j["square_m"] = t.square;
  } else {
    j["kind"] = "apriltag_board";
    j["tag_size_m"] = t.tagSize;
    j["tags"] = t.tags.size();
  }
  return j;
}

nlohmann::json reportJson(const CalibrateOptions &o, const CalibrationDataset &d, const CalibrationTarget &t,
                          const CalibrationReport &r, const std::optional<vpHomogeneousMatrix> &eMt)
{
  const HandEyeResult &h = r.handEye;
  nlohmann::json j;
  j["dataset"] = d.folder;
  j["camera"] = {{"file", d.cameraFile},    {"px", d.camera.get_px()}, {"py", d.camera.get_py()},
                 {"u0", d.camera.get_u0()}, {"v0", d.camera.get_v0()}, {"width", d.width},
                 {"height", d.height}};
  j["target"] = targetJson(t);
  nlohmann::json views = nlohmann::json::array();
  for (const ViewResult &v : r.views) {
    nlohmann::json e = {{"index", v.index}, {"image", v.imageFile}, {"used", v.used}};
    if (!v.used)
      e["refusal"] = {{"name", v.refusal}, {"message", v.message}};
    if (v.pose.points > 0) {
      e["points"] = v.pose.points;
      e["reprojection_rms_px"] = v.pose.rmsPx;
      e["second_solution_rms_px"] = v.pose.secondRmsPx;
      e["ambiguity_ratio"] = number(v.pose.ambiguityRatio);
    }
    if (v.used)
      e["cMo"] = poseJson(v.pose.cMo);
    if (!v.tagIds.empty())
      e["tags"] = v.tagIds;
    views.push_back(e);
  }
  j["views"] = views;
  j["eMc"] = poseJson(h.eMc);
  j["eMc_park"] = poseJson(h.eMcPark);
  j["park_minus_visp"] = {{"translation_mm", h.parkTranslationDiffMm}, {"rotation_deg", h.parkRotationDiffDeg}};
  j["visp_status"] = h.vispStatus;
  nlohmann::json per = nlohmann::json::array();
  for (const PoseResidual &p : h.residuals)
    per.push_back({{"index", p.index},
                   {"rotation_deg", p.rotationDeg},
                   {"translation_mm", p.translationMm},
                   {"loo_rotation_deg", number(p.looRotationDeg)},
                   {"loo_translation_mm", number(p.looTranslationMm)},
                   {"loo_rotation_ratio", number(p.looRotationRatio)},
                   {"loo_translation_ratio", number(p.looTranslationRatio)},
                   {"noise_rotation_ratio", number(p.noiseRotationRatio)},
                   {"noise_translation_ratio", number(p.noiseTranslationRatio)},
                   {"outlier", p.outlier}});
  j["residuals"] = {
      {"rms_rotation_deg", h.rmsRotationDeg}, {"rms_translation_mm", h.rmsTranslationMm}, {"per_pose", per}};
  nlohmann::json u = {{"method", "bootstrap over the poses"},
                      {"resamples", o.bootstrap},
                      {"seed", o.seed},
                      {"samples", h.uncertainty.samples}};
  if (h.uncertainty.covariance.getRows() == 6) {
    nlohmann::json rows = nlohmann::json::array();
    for (unsigned a = 0; a < 6; ++a) {
      std::vector<double> row(6);
      for (unsigned b = 0; b < 6; ++b)
        row[b] = h.uncertainty.covariance[a][b];
      rows.push_back(row);
    }
    u["covariance"] = rows;
    u["covariance_units"] = "delta = (t_other - t [m], thetau(R^T R_other) [rad])";
    std::vector<double> sdT, sdR;
    for (unsigned a = 0; a < 3; ++a) {
      sdT.push_back(1000 * std::sqrt(h.uncertainty.covariance[a][a]));
      sdR.push_back(vpMath::deg(std::sqrt(h.uncertainty.covariance[3 + a][3 + a])));
    }
    u["translation_sd_mm"] = sdT;
    u["rotation_sd_deg"] = sdR;
    u["translation_95_mm"] = h.uncertainty.translation95Mm;
    u["rotation_95_deg"] = h.uncertainty.rotation95Deg;
  }
  if (h.uncertainty.systematicCovariance.getRows() == 6) {
    u["method"] = "bootstrap over the poses + the robot's stated accuracy as a flange error constant over the poses";
    u["robot_accuracy"] = {{"translation_mm", o.accuracyMm},
                           {"rotation_deg", o.accuracyDeg},
                           {"systematic_covariance", matrixJson(h.uncertainty.systematicCovariance)},
                           {"bootstrap_covariance", matrixJson(h.uncertainty.bootstrapCovariance)},
                           {"bootstrap_translation_95_mm", h.uncertainty.bootstrapTranslation95Mm},
                           {"bootstrap_rotation_95_deg", h.uncertainty.bootstrapRotation95Deg}};
  }
  j["uncertainty"] = u;
  j["rotation_spread"] = {{"max_relative_rotation_deg", h.spread.maxRelativeAngleDeg},
                          {"max_axis_angle_deg", h.spread.maxAxisAngleDeg}};
  nlohmann::json w = nlohmann::json::array();
  for (const CalibrationWarning &x : r.warnings) {
    nlohmann::json e = {{"name", x.name}, {"message", x.message}};
    if (x.index >= 0)
      e["index"] = x.index;
    w.push_back(e);
  }
  j["warnings"] = w;
  if (eMt) {
    j["tool_eMt"] = kukaFromPose(*eMt);
    j["cMt"] = kukaFromPose(h.eMc.inverse() * *eMt);
  } else {
    j["tool_eMt"] = nullptr;
    j["cMt"] = nullptr;
  }
  return j;
}

void writeOutputs(const fs::path &dir, const CalibrateOptions &o, const CalibrationDataset &d,
                  const CalibrationTarget &t, const CalibrationReport &r, const std::optional<vpHomogeneousMatrix> &eMt)
{
  const HandEyeResult &h = r.handEye;
  vpPoseVector p(h.eMc);
  vpArray2D<double>::saveYAML((dir / "eMc.yaml").string(), p,
                              "# eMc: the camera in the flange frame (vpPoseVector: t in m, thetau in rad)\n");
  {
    std::ofstream f(dir / "eMc.txt");
    h.eMc.save(f);
  }
  {
    std::ofstream f(dir / "residuals.csv");
    f << "index,image,rotation_deg,translation_mm,loo_rotation_deg,loo_translation_mm,outlier,reprojection_rms_px\n";
    f << std::setprecision(9);
    size_t k = 0;
    for (const ViewResult &v : r.views) {
      if (!v.used)
        continue;
      const PoseResidual &q = h.residuals.at(k++);
      f << q.index << "," << fs::path(v.imageFile).filename().string() << "," << q.rotationDeg << "," << q.translationMm
        << "," << q.looRotationDeg << "," << q.looTranslationMm << "," << (q.outlier ? 1 : 0) << "," << v.pose.rmsPx
        << "\n";
    }
  }
  {
    std::ofstream f(dir / "calibration.json");
    f << reportJson(o, d, t, r, eMt).dump(2) << "\n";
  }
  if (eMt) {
    std::ofstream f(dir / "cMt.yaml");
    f << "# p2pvs calibrate " << o.dir << ": the tool in the camera frame, cMt = eMc^-1 eMt with eMt = [" << o.tool
      << "]\n# (KUKA x, y, z, a, b, c; m, deg): put it into the servo config\nposes:\n  cMt: "
      << kukaLine(h.eMc.inverse() * *eMt) << "\n";
  }
}

//! Moves every file of `from` into `to` (created if missing) and removes `from`: each file replaced at once.
void publish(const fs::path &from, const fs::path &to)
{
  if (!fs::exists(to)) {
    fs::create_directories(to.parent_path().empty() ? fs::path(".") : to.parent_path());
    fs::rename(from, to);
    return;
  }
  // A file of an earlier calibration that this one does not write (cMt.yaml without --tool) would pass for this one's.
  for (const char *name : {"eMc.yaml", "eMc.txt", "residuals.csv", "calibration.json", "residuals.png", "cMt.yaml"})
    if (!fs::exists(from / name))
      fs::remove(to / name);
  for (const auto &e : fs::directory_iterator(from))
    fs::rename(e.path(), to / e.path().filename());
  fs::remove_all(from);
}

void printSummary(const CalibrationReport &r, const std::optional<vpHomogeneousMatrix> &eMt)
{
  const HandEyeResult &h = r.handEye;
  const vpPoseVector p(h.eMc);
  size_t used = 0;
  for (const ViewResult &v : r.views)
    used += v.used ? 1 : 0;
  std::cout << std::fixed << std::setprecision(4);
  std::cout << used << " of " << r.views.size() << " views used\n";
  std::cout << "eMc t = (" << p[0] << ", " << p[1] << ", " << p[2] << ") m, thetau = (" << vpMath::deg(p[3]) << ", "
            << vpMath::deg(p[4]) << ", " << vpMath::deg(p[5]) << ") deg\n";
  std::cout << "Park - ViSP: " << h.parkTranslationDiffMm << " mm, " << h.parkRotationDiffDeg << " deg\n";
  std::cout << "residual rMo RMS: " << h.rmsRotationDeg << " deg, " << h.rmsTranslationMm << " mm\n";
  if (h.uncertainty.covariance.getRows() == 6)
    std::cout << "95% region: translation " << h.uncertainty.translation95Mm << " mm, rotation "
              << h.uncertainty.rotation95Deg << " deg (bootstrap, " << h.uncertainty.samples << " resamples"
              << (h.uncertainty.systematicCovariance.getRows() == 6 ? ", and the robot's stated accuracy" : "")
              << ")\n";
  for (const CalibrationWarning &w : r.warnings)
    std::cerr << "warning: " << w.name << ": " << w.message << "\n";
  if (eMt)
    std::cout << "poses.cMt: " << kukaLine(h.eMc.inverse() * *eMt) << "\n";
}

int runCalibrate(const CalibrateOptions &o)
{
  std::optional<vpHomogeneousMatrix> eMt;
  if (!o.tool.empty()) {
    try {
      eMt = poseFromKukaString(o.tool);
    } catch (const std::exception &e) {
      std::cerr << "error: --tool: " << e.what() << std::endl;
      return 2;
    }
  }
  CalibrateOptions opts = o;
  if (!o.robotAccuracy.empty()) {
    char rest = 0;
    if (std::sscanf(o.robotAccuracy.c_str(), "%lf,%lf%c", &opts.accuracyMm, &opts.accuracyDeg, &rest) != 2 ||
        !std::isfinite(opts.accuracyMm) || !std::isfinite(opts.accuracyDeg) || opts.accuracyMm < 0 ||
        opts.accuracyDeg < 0 || (opts.accuracyMm == 0 && opts.accuracyDeg == 0)) {
      std::cerr << "error: --robot-accuracy: expected MM,DEG (the flange's RMS position and rotation error, >= 0, "
                   "not both 0), got '"
                << o.robotAccuracy << "'" << std::endl;
      return 2;
    }
  }
  CalibrationSettings settings;
  settings.handEye.robotAccuracyMm = opts.accuracyMm;
  settings.handEye.robotAccuracyDeg = opts.accuracyDeg;
  settings.handEye.seed = o.seed;
  settings.handEye.bootstrap = o.bootstrap;
  CalibrationReport report;
  CalibrationDataset dataset;
  CalibrationTarget target;
  try {
    dataset = loadDataset(o.dir, o.patterns);
    target = targetOf(o);
    report = calibrateDataset(dataset, target, settings);
  } catch (const CalibrationError &e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
  printSummary(report, eMt);
  const fs::path out(o.out);
  const fs::path tmp = (out.parent_path().empty() ? fs::path(".") : out.parent_path()) /
                       (out.filename().string() + ".tmp-" + std::to_string(getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  writeOutputs(tmp, opts, dataset, target, report, eMt);
  if (!o.noPlots && runPlotScript("plot_calibration.py", tmp.string()) != 0) {
    fs::remove_all(tmp);
    std::cerr << "error: the residual plot could not be made (scripts/plot_calibration.py with /usr/bin/python3 and "
                 "matplotlib); nothing written"
              << std::endl;
    return 3;
  }
  publish(tmp, out);
  std::cout << "wrote " << o.out << "/eMc.yaml, eMc.txt, residuals.csv, calibration.json"
            << (o.noPlots ? "" : ", residuals.png") << (eMt ? ", cMt.yaml" : "") << "\n";
  return 0;
}

} // namespace

void addCalibrateCommand(CLI::App &app)
{
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App *sub = app.add_subcommand("calibrate", "Eye-in-hand calibration (eMc) of a dataset in ViSP's layout");
  sub->add_option("dir", o->dir, "The dataset's folder (image-%d.png, pose_rPe_%d.yaml, camera.xml, target.yaml)")
      ->required();
  sub->add_option("--out", o->out, "Folder for eMc.yaml, eMc.txt, residuals.csv, calibration.json, residuals.png")
      ->required();
  sub->add_option("--image", o->patterns.image, "Image file pattern, %d the index")->capture_default_str();
  sub->add_option("--pose", o->patterns.pose,
                  "Flange pose file pattern (vpPoseVector YAML; default pose_rPe_%d.yaml, else pose_fPe_%d.yaml)");
  sub->add_option("--camera", o->patterns.camera, "Intrinsics file (vpXmlParserCamera), in the dataset's folder")
      ->capture_default_str();
  sub->add_option("--camera-name", o->patterns.cameraName, "The camera's name in the intrinsics file")
      ->capture_default_str();
  sub->add_option("--target", o->target, "Target description (YAML; default DIR/target.yaml)");
  sub->add_option("--chessboard", o->chessboard, "A chessboard of COLSxROWS inner corners (instead of --target)");
  sub->add_option("--square", o->square, "With --chessboard: the square's side (m)");
  sub->add_option("--tag-family", o->tagFamily,
                  "A single AprilTag of this family, e.g. tag36h11 (instead of --target)");
  sub->add_option("--tag-size", o->tagSize, "With --tag-family: the tag's black square side (m)");
  sub->add_option("--tool", o->tool,
                  "The tool in the flange frame, eMt = x,y,z,a,b,c (m, deg; KUKA R = Rz(a) Ry(b) Rx(c)): also write "
                  "cMt.yaml, the servo config's poses.cMt");
  sub->add_option("--seed", o->seed, "The bootstrap's seed")->capture_default_str();
  sub->add_option("--bootstrap", o->bootstrap, "Bootstrap resamples for the uncertainty (0: none)")
      ->capture_default_str();
  sub->add_option("--robot-accuracy", o->robotAccuracy,
                  "MM,DEG: the robot's absolute accuracy, the RMS over the workspace of its reported flange pose's "
                  "position and rotation error; added to the uncertainty as a flange error common to all poses");
  sub->add_flag("--no-plots", o->noPlots, "Do not draw residuals.png");
  sub->callback([o]() { throw CLI::RuntimeError(runCalibrate(*o)); });
}

} // namespace p2pvs
