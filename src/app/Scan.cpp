// SPDX-License-Identifier: GPL-2.0-or-later
#include "Scan.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <stdexcept>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include <p2pvs/sim/Kr120Ik.h>
#include <p2pvs/sim/Kr120Model.h>

#include "D435HoleSensor.h"
#include "Kr120Setup.h"
#include "KukaPose.h"
#include "ParallelFor.h"

namespace p2pvs
{

namespace
{

GridAxis readAxis(const ConfigNode &n, const std::string &key, const GridAxis &def, bool degrees,
                  const std::string &unit)
{
  const double k = degrees ? vpMath::deg(1.0) : 1.0;
  const std::vector<double> v = n.getVector(key, 3, std::vector<double>{def.min * k, def.max * k, def.step * k},
                                            "[min, max, step] (" + unit + ")");
  if (v[0] > v[1] || v[2] <= 0)
    n.fail(key, "[min, max, step] with min <= max and step > 0");
  return {v[0] / k, v[1] / k, v[2] / k};
}

double percentile95(std::vector<double> v)
{
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  const double pos = 0.95 * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos)), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

double mean(const std::vector<double> &v)
{
  double s = 0;
  for (double x : v)
    s += x;
  return v.empty() ? NAN : s / v.size();
}

} // namespace

std::vector<double> GridAxis::values() const
{
  std::vector<double> out;
  const int n = static_cast<int>(std::floor((max - min) / step + 1e-9)) + 1;
  for (int i = 0; i < n; ++i)
    out.push_back(min + i * step);
  return out;
}

ScanConfig loadScanConfig(const ConfigNode &root)
{
  ScanConfig c;
  const ConfigNode s = root.child("scan");
  c.d = readAxis(s, "d", c.d, false, "m");
  if (c.d.min <= 0)
    s.fail("d", "distances in front of the hole (min > 0)");
  c.l = readAxis(s, "l", c.l, false, "m");
  c.theta = readAxis(s, "theta", c.theta, true, "deg");
  c.phi = readAxis(s, "phi", c.phi, true, "deg");
  c.trials = s.getInt("trials", c.trials, Bounds::positive());
  c.maxPositionError = s.getDouble("max_position_error", c.maxPositionError, Bounds::positive(), "m");
  c.maxAxisError = vpMath::rad(s.getDouble("max_axis_error", vpMath::deg(c.maxAxisError), Bounds::positive(), "deg"));
  c.threads = s.getInt("threads", 0, Bounds::nonNegative());
  s.finish();
  if (root.has("reach")) {
    const ConfigNode r = root.child("reach");
    const std::string robot = r.getString("robot", std::string("kr120r2500pro.yaml"));
    const vpHomogeneousMatrix cMt =
        poseFromKuka(r.getVector("cMt", 6, std::vector<double>{0, 0.15, 0, 0, 0, 0}, "[x, y, z, a, b, c] (m, deg)"));
    r.finish();
    c.reach = ScanConfig::Reach{loadKr120ParamsNamedIn(root.file(), robot), cMt};
  }
  c.render = loadRenderConfig(root);
  return c;
}

ScanConfig loadScanConfigFile(const std::string &path)
{
  return loadScanConfig(ConfigNode::loadFile(path));
}

std::vector<Viewpoint> scanGrid(const ScanConfig &c)
{
  std::vector<Viewpoint> grid;
  for (double d : c.d.values())
    for (double l : c.l.values())
      for (double theta : c.theta.values())
        for (double phi : c.phi.values())
          grid.push_back({d, l, theta, phi});
  return grid;
}

bool mouthInView(const vpHomogeneousMatrix &cMh, double diameter, const CameraModel &camera)
{
  for (int k = 0; k < 32; ++k) {
    const double a = 2 * M_PI * k / 32;
    const vpColVector hP = {0.5 * diameter * std::cos(a), 0.5 * diameter * std::sin(a), 0.0};
    const vpColVector cP = cMh.getRotationMatrix() * hP + vpColVector(cMh.getTranslationVector());
    if (cP[2] <= 0)
      return false;
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(camera.intrinsics, cP[0] / cP[2], cP[1] / cP[2], u, v);
    if (u < 0 || v < 0 || u > camera.width - 1 || v > camera.height - 1)
      return false;
  }
  return true;
}

std::vector<ScanRow> runScan(const ScanConfig &c, const std::function<void(int, int)> &progress)
{
  const std::vector<Viewpoint> grid = scanGrid(c);
  const int total = static_cast<int>(grid.size());
  std::vector<ScanRow> rows(total);
  const double diameter = c.render.scene.holes.at(0).diameter;
  const CameraIntrinsics intr = intrinsicsOf(c.render.d435.camera);
  auto makeWorker = [&]() {
    // One renderer and detector per thread: neither an OSMesa context nor the detector's buffers are shared.
    auto camera = std::make_shared<SimulatedD435>(c.render.scene, c.render.d435.camera, c.render.d435.settings);
    auto detector = std::make_shared<HoleDetector>(detectorParamsFor(c.render.scene, c.render.d435));
    auto cap = std::make_shared<D435Capture>();
    std::shared_ptr<Kr120Model> robot;
    if (c.reach)
      robot = std::make_shared<Kr120Model>(c.reach->robot, c.reach->cMt);
    return [&, camera, detector, cap, robot](int i) {
      ScanRow &row = rows[i];
      row.v = grid[i];
      const vpHomogeneousMatrix cMh = holePoseFromViewpoint(row.v);
      const vpHomogeneousMatrix wMc = c.render.wMh * cMh.inverse();
      row.inView = mouthInView(cMh, diameter, c.render.d435.camera);
      if (robot) {
        const Kr120IkResult ik = solveIk(*robot, wMc * c.reach->cMt, Kr120Frame::tool, c.reach->robot.home);
        row.reachable = ik.ok;
        row.reachNote = ik.reason;
      }
      row.trials = c.trials;
      std::vector<double> pos, axis, ms;
      for (int t = 0; t < c.trials; ++t) {
        // Each trial its own noise: seeded by the viewpoint and the trial, whatever the thread.
        camera->model().reseed(c.render.d435.settings.seed * 1000003ull + static_cast<unsigned long long>(i) * 1000 +
                               t);
        camera->capture(wMc, *cap, false);
        const HoleDetection det = detector->detect(cap->depth.mm, intr);
        ms.push_back(det.ms);
        if (!det.found)
          continue;
        ++row.returned;
        const double pe = (det.cMh.getTranslationVector() - cMh.getTranslationVector()).frobeniusNorm();
        const double ae = std::acos(std::clamp(
            vpColVector::dotProd(det.cMh.getRotationMatrix().getCol(2), cMh.getRotationMatrix().getCol(2)), -1.0, 1.0));
        pos.push_back(pe);
        axis.push_back(ae);
        row.found += pe <= c.maxPositionError && ae <= c.maxAxisError;
      }
      row.posErrMean = mean(pos);
      row.posErrP95 = percentile95(pos);
      row.axisErrMean = mean(axis);
      row.axisErrP95 = percentile95(axis);
      row.msMean = mean(ms);
    };
  };
  parallelFor(total, c.threads, makeWorker, progress);
  return rows;
}

void writeScanCsv(const std::string &path, const std::vector<ScanRow> &rows)
{
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error(path + ": cannot write");
  out << "d,l,theta,phi,in_view,trials,returned,found,success_rate,pos_err_mean_mm,pos_err_p95_mm,"
         "axis_err_mean_deg,axis_err_p95_deg,ms_mean,reachable\n"
      << std::setprecision(8);
  for (const ScanRow &r : rows)
    out << r.v.d << ',' << r.v.l << ',' << vpMath::deg(r.v.theta) << ',' << vpMath::deg(r.v.phi) << ',' << int(r.inView)
        << ',' << r.trials << ',' << r.returned << ',' << r.found << ',' << double(r.found) / r.trials << ','
        << 1000 * r.posErrMean << ',' << 1000 * r.posErrP95 << ',' << vpMath::deg(r.axisErrMean) << ','
        << vpMath::deg(r.axisErrP95) << ',' << r.msMean << ',' << (r.reachable ? (*r.reachable ? "1" : "0") : "")
        << '\n';
}

} // namespace p2pvs
