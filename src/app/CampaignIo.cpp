// SPDX-License-Identifier: GPL-2.0-or-later
#include "CampaignIo.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>

#include <p2pvs/loop/Statistics.h>

#include "ServoLog.h"

namespace p2pvs
{

const char *const kRunsCsvHeader = "index,seed,d,l,theta,phi,status,converged,t_converged,final_error_max,max_v_norm,"
                                   "max_w_norm,max_acc_norm,max_angacc_norm,limit_violations";

const char *const kMountErrorColumns = "mount_tx_mm,mount_ty_mm,mount_tz_mm,mount_rx_deg,mount_ry_deg,mount_rz_deg,"
                                       "expected_lateral_mm,expected_axis_deg,servo_lateral_mm,servo_axis_deg";

const char *const kFixtureErrorColumns = "fixture_tx_mm,fixture_ty_mm,fixture_tz_mm,fixture_rx_deg,fixture_ry_deg,"
                                         "fixture_rz_deg,final_lateral_mm,final_axis_deg,aligned_hole,"
                                         "aligned_hole_distance_mm,wrong_hole";

namespace
{

bool drawsFixtureError(const CampaignSpec &campaign)
{
  return campaign.fixtureErrorTranslation > 0 || campaign.fixtureErrorRotation > 0;
}

std::string headerWith(bool mount, bool fixture)
{
  return std::string(kRunsCsvHeader) + (mount ? std::string(",") + kMountErrorColumns : "") +
         (fixture ? std::string(",") + kFixtureErrorColumns : "");
}

} // namespace

std::string runsCsvHeader(const CampaignSpec &campaign)
{
  return headerWith(campaign.mountError.any(), drawsFixtureError(campaign));
}

std::string fixtureErrorValues(const CampaignRow &r)
{
  std::ostringstream out;
  out << std::setprecision(12);
  const vpHomogeneousMatrix &m = r.fixtureError ? *r.fixtureError : vpHomogeneousMatrix();
  const vpThetaUVector tu(m.getRotationMatrix());
  for (int i = 0; i < 3; ++i)
    out << ',' << 1e3 * m[i][3];
  for (int i = 0; i < 3; ++i)
    out << ',' << vpMath::deg(tu[i]);
  out << ',' << r.finalLateralMm << ',' << r.finalAxisDeg << ',' << r.alignedHoleName << ',' << r.alignedHoleDistanceMm
      << ',' << int(r.wrongHole);
  return out.str();
}

std::string mountErrorValues(const CampaignRow &r)
{
  std::ostringstream out;
  out << std::setprecision(12);
  const vpHomogeneousMatrix &m = r.mount ? r.mount->cbMc : vpHomogeneousMatrix();
  const vpThetaUVector tu(m.getRotationMatrix());
  for (int i = 0; i < 3; ++i)
    out << ',' << 1e3 * m[i][3];
  for (int i = 0; i < 3; ++i)
    out << ',' << vpMath::deg(tu[i]);
  out << ',' << (r.mount ? 1e3 * r.mount->expectedLateral : 0.0) << ','
      << (r.mount ? vpMath::deg(r.mount->expectedAxis) : 0.0) << ',' << r.finalLateralMm << ',' << r.finalAxisDeg;
  return out.str();
}

std::string runsCsvRow(const CampaignRow &r)
{
  std::ostringstream out;
  out << std::setprecision(12);
  std::string status = r.status;
  std::replace(status.begin(), status.end(), ',', ';');  // keep the CSV's columns
  std::replace(status.begin(), status.end(), '\n', ' '); // and its rows
  out << r.index << ',' << r.seed << ',' << r.start.d << ',' << r.start.l << ',' << vpMath::deg(r.start.theta) << ','
      << vpMath::deg(r.start.phi) << ',' << status << ',' << int(r.converged) << ',';
  if (r.tConverged)
    out << *r.tConverged;
  out << ',' << r.finalErrorMax << ',' << r.maxVNorm << ',' << r.maxWNorm << ',' << r.maxAccNorm << ','
      << r.maxAngAccNorm << ',' << r.limitViolations;
  if (r.mount)
    out << mountErrorValues(r);
  if (r.fixtureError)
    out << fixtureErrorValues(r);
  return out.str();
}

void writeRunsCsv(const std::string &path, const std::vector<CampaignRow> &rows)
{
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error(path + ": cannot write");
  out << headerWith(!rows.empty() && rows.front().mount, !rows.empty() && rows.front().fixtureError) << '\n';
  for (const CampaignRow &r : rows)
    out << runsCsvRow(r) << '\n';
}

std::vector<CampaignRow> readRunsCsv(const std::string &path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot read");
  std::string line;
  std::getline(in, line);
  bool withMount = false, withFixture = false;
  if (line == headerWith(true, true))
    withMount = withFixture = true;
  else if (line == headerWith(true, false))
    withMount = true;
  else if (line == headerWith(false, true))
    withFixture = true;
  else if (line != kRunsCsvHeader)
    throw std::runtime_error(path + ": not a p2pvs runs.csv (unexpected header)");
  const size_t fixtureAt = withMount ? 25 : 15, fields = fixtureAt + (withFixture ? 11 : 0);
  std::vector<CampaignRow> rows;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string item; std::getline(ss, item, ',');)
      f.push_back(item);
    if (line.back() == ',')
      f.push_back("");
    if (f.size() != fields)
      throw std::runtime_error(path + ": line " + std::to_string(lineNo) + " has " + std::to_string(f.size()) +
                               " fields, expected " + std::to_string(fields));
    try {
      CampaignRow r;
      r.index = std::stoi(f[0]);
      r.seed = static_cast<unsigned int>(std::stoul(f[1]));
      r.start = {std::stod(f[2]), std::stod(f[3]), vpMath::rad(std::stod(f[4])), vpMath::rad(std::stod(f[5]))};
      r.status = f[6];
      r.converged = f[7] == "1";
      if (!f[8].empty())
        r.tConverged = std::stod(f[8]);
      r.finalErrorMax = std::stod(f[9]);
      r.maxVNorm = std::stod(f[10]);
      r.maxWNorm = std::stod(f[11]);
      r.maxAccNorm = std::stod(f[12]);
      r.maxAngAccNorm = std::stod(f[13]);
      r.limitViolations = std::stoi(f[14]);
      if (withMount) {
        MountErrorDraw m;
        m.cbMc = vpHomogeneousMatrix(
            vpTranslationVector(1e-3 * std::stod(f[15]), 1e-3 * std::stod(f[16]), 1e-3 * std::stod(f[17])),
            vpThetaUVector(vpMath::rad(std::stod(f[18])), vpMath::rad(std::stod(f[19])),
                           vpMath::rad(std::stod(f[20]))));
        m.expectedLateral = 1e-3 * std::stod(f[21]);
        m.expectedAxis = vpMath::rad(std::stod(f[22]));
        r.mount = m;
        r.finalLateralMm = std::stod(f[23]);
        r.finalAxisDeg = std::stod(f[24]);
      }
      if (withFixture) {
        const size_t k = fixtureAt;
        r.fixtureError = vpHomogeneousMatrix(
            vpTranslationVector(1e-3 * std::stod(f[k]), 1e-3 * std::stod(f[k + 1]), 1e-3 * std::stod(f[k + 2])),
            vpThetaUVector(vpMath::rad(std::stod(f[k + 3])), vpMath::rad(std::stod(f[k + 4])),
                           vpMath::rad(std::stod(f[k + 5]))));
        r.finalLateralMm = std::stod(f[k + 6]);
        r.finalAxisDeg = std::stod(f[k + 7]);
        r.alignedHoleName = f[k + 8];
        r.alignedHoleDistanceMm = std::stod(f[k + 9]);
        r.wrongHole = f[k + 10] == "1";
      }
      rows.push_back(r);
    } catch (const std::exception &) {
      throw std::runtime_error(path + ": line " + std::to_string(lineNo) + " has a field that is not a number");
    }
  }
  return rows;
}

nlohmann::json summarizeCampaign(const std::vector<CampaignRow> &rows, const RunSpec &servo,
                                 const CampaignSpec &campaign)
{
  using nlohmann::json;
  const int n = static_cast<int>(rows.size());
  int ok = 0, violations = 0, errors = 0, under1mm = 0;
  std::vector<double> times, finals;
  json statuses = json::object();
  for (const CampaignRow &r : rows) {
    ok += r.converged;
    violations += r.limitViolations;
    const bool error = r.status.rfind("error", 0) == 0;
    errors += error;
    const std::string status = error ? "error" : r.status;
    statuses[status] = statuses.value(status, 0) + 1;
    if (r.tConverged)
      times.push_back(*r.tConverged);
    if (!error) {
      finals.push_back(r.finalErrorMax);
      under1mm += r.finalErrorMax < 1e-3;
    }
  }
  json j;
  j["runs"] = n;
  j["engine"] = campaignEngine(servo, false);
  j["converged"] = ok;
  j["success_rate"] = n ? double(ok) / n : 0.0;
  // Wilson score interval: honest at rates of 0 or 1, where the normal approximation collapses to a point.
  const double z = 1.959963984540054, p = n ? double(ok) / n : 0.0;
  const double denom = 1 + z * z / n, centre = (p + z * z / (2.0 * n)) / denom;
  const double half = n ? z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / denom : 0.5;
  j["success_rate_ci95"] = {std::max(0.0, centre - half), std::min(1.0, centre + half)};
  auto percentiles = [](const std::vector<double> &v) {
    auto at = [&v](double q) { return v.empty() ? json(nullptr) : json(percentile(v, q)); };
    return json{{"p50", at(0.5)}, {"p90", at(0.9)}, {"p95", at(0.95)}, {"max", at(1.0)}};
  };
  j["t_converged_percentiles"] = percentiles(times);
  // How far the runs that did not converge in time still were: the true max|e| at the end (m).
  j["final_error_max_percentiles"] = percentiles(finals);
  j["final_error_under_1mm"] = under1mm;
  j["statuses"] = statuses;
  j["limit_violations"] = violations;
  j["setup_errors"] = errors;
  // Worst first: not converged, then slowest; each with its seed so it can be replayed alone.
  std::vector<const CampaignRow *> order;
  for (const CampaignRow &r : rows)
    order.push_back(&r);
  std::sort(order.begin(), order.end(), [](const CampaignRow *a, const CampaignRow *b) {
    if (a->converged != b->converged)
      return !a->converged;
    if (!a->converged)
      return a->finalErrorMax > b->finalErrorMax;
    return *a->tConverged > *b->tConverged;
  });
  json worst = json::array();
  for (size_t k = 0; k < std::min<size_t>(5, order.size()); ++k)
    worst.push_back({{"index", order[k]->index},
                     {"seed", order[k]->seed},
                     {"converged", order[k]->converged},
                     {"t_converged", order[k]->tConverged ? json(*order[k]->tConverged) : json(nullptr)},
                     {"final_error_max", order[k]->finalErrorMax}});
  j["worst_runs"] = worst;
  j["replay"] = "p2pvs campaign CONFIG --replay INDEX --out DIR";
  j["tolerance"] = servo.tolerance;
  j["seed"] = campaign.seed;
  j["region"] = toString(campaign.region);
  addRunSettings(j, servo);
  j["duration"] = servo.duration;
  if (campaign.mountError.any()) {
    // What the drawn camera mount errors cost: the tool's final true alignment beside what the mount alone predicts.
    std::vector<double> lateral, axis, expectedLateral, expectedAxis;
    for (const CampaignRow &r : rows)
      if (r.mount && r.status.rfind("error", 0) != 0) {
        lateral.push_back(r.finalLateralMm);
        axis.push_back(r.finalAxisDeg);
        expectedLateral.push_back(1e3 * r.mount->expectedLateral);
        expectedAxis.push_back(vpMath::deg(r.mount->expectedAxis));
      }
    j["mount_error"] = {{"translation_sd_mm", 1e3 * campaign.mountError.translation},
                        {"rotation_sd_deg", vpMath::deg(campaign.mountError.rotation)},
                        {"final_lateral_mm", percentiles(lateral)},
                        {"final_axis_deg", percentiles(axis)},
                        {"expected_lateral_mm", percentiles(expectedLateral)},
                        {"expected_axis_deg", percentiles(expectedAxis)}};
  }
  if (drawsFixtureError(campaign)) {
    // The part believed off its true pose: how many runs ended aligned with another hole than the target, by the
    // truth (the declared mouth nearest the tool's final axis).
    int wrong = 0;
    json aligned = json::object();
    for (const CampaignRow &r : rows)
      if (r.status.rfind("error", 0) != 0) {
        wrong += r.wrongHole;
        aligned[r.alignedHoleName] = aligned.value(r.alignedHoleName, 0) + 1;
      }
    j["fixture_error"] = {{"translation_mm", 1e3 * campaign.fixtureErrorTranslation},
                          {"rotation_deg", vpMath::deg(campaign.fixtureErrorRotation)},
                          {"wrong_hole", wrong},
                          {"aligned_hole", aligned}};
  }
  return j;
}

} // namespace p2pvs
