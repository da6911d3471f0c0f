// SPDX-License-Identifier: GPL-2.0-or-later
#include "Campaign.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>

#include <visp3/core/vpMath.h>

#include "IdealKinematicLoop.h"
#include "ParallelFor.h"
#include "RunSetup.h"
#include "ServoLog.h"
#include "ServoLoop.h"

namespace p2pvs
{

namespace
{

std::array<double, 2> readRange(const ConfigNode &n, const std::string &key, std::array<double, 2> def, bool degrees,
                                const std::string &unit)
{
  const double k = degrees ? vpMath::deg(1.0) : 1.0;
  const std::vector<double> v =
      n.getVector(key, 2, std::vector<double>{def[0] * k, def[1] * k}, "[min, max] (" + unit + ")");
  if (v[0] > v[1])
    n.fail(key, "[min, max] with min <= max");
  return {v[0] / k, v[1] / k};
}

double uniform(std::mt19937 &rng, const std::array<double, 2> &r)
{
  return r[0] == r[1] ? r[0] : std::uniform_real_distribution<double>(r[0], r[1])(rng);
}

const char *kHeader = "index,seed,d,l,theta,phi,status,converged,t_converged,final_error_max,max_v_norm,max_w_norm,"
                      "max_acc_norm,max_angacc_norm,limit_violations";

} // namespace

CampaignConfig loadCampaignConfig(const ConfigNode &root)
{
  const ConfigNode n = root.childOrEmpty("campaign");
  CampaignConfig c;
  c.runs = n.getInt("runs", c.runs, Bounds::positive());
  c.seed = static_cast<unsigned int>(n.getInt("seed", static_cast<int>(c.seed), Bounds::nonNegative()));
  c.d = readRange(n, "d", c.d, false, "m");
  if (c.d[0] <= 0)
    n.fail("d", "a distance range in front of the hole (min > 0)");
  c.l = readRange(n, "l", c.l, false, "m");
  c.theta = readRange(n, "theta", c.theta, true, "deg");
  c.phi = readRange(n, "phi", c.phi, true, "deg");
  c.threads = n.getInt("threads", 0, Bounds::nonNegative());
  n.finish();
  return c;
}

Viewpoint drawStart(const CampaignConfig &c, int index)
{
  std::mt19937 rng(c.seed + static_cast<unsigned int>(index));
  Viewpoint v;
  v.d = uniform(rng, c.d);
  v.l = uniform(rng, c.l);
  v.theta = uniform(rng, c.theta);
  v.phi = uniform(rng, c.phi);
  return v;
}

namespace
{

ServoSummary runServoLoop(const ServoConfig &c, const std::function<void(const CycleRecord &)> &onCycle)
{
  std::unique_ptr<Robot> robot = makeRobot(c);
  std::unique_ptr<HoleSensor> sensor = makeSensor(c);
  ServoLoop loop(c, *robot, *sensor);
  return loop.run(onCycle);
}

} // namespace

bool runsOnIdealKinematicLoop(const ServoConfig &servo, bool withLog)
{
  return !withLog && idealKinematicApplies(servo);
}

const char *campaignEngine(const ServoConfig &servo, bool withLog)
{
  return runsOnIdealKinematicLoop(servo, withLog) ? "ideal_kinematic" : "servo_loop";
}

CampaignRow runCampaignRun(const ServoConfig &servo, const CampaignConfig &campaign, int index,
                           const std::function<void(const CycleRecord &)> &onCycle, ServoSummary *summary)
{
  CampaignRow row;
  row.index = index;
  row.seed = campaign.seed + static_cast<unsigned int>(index);
  row.start = drawStart(campaign, index);
  ServoConfig c = servo;
  c.seed = row.seed;
  c.initialCMh = holePoseFromViewpoint(row.start);
  const ServoSummary s =
      runsOnIdealKinematicLoop(c, static_cast<bool>(onCycle)) ? runIdealKinematic(c) : runServoLoop(c, onCycle);
  if (summary)
    *summary = s;
  row.status = s.status;
  row.converged = s.converged;
  row.tConverged = s.tConverged;
  row.finalErrorMax = s.finalErrorMax;
  row.maxVNorm = s.maxVNorm;
  row.maxWNorm = vpMath::deg(s.maxWNorm);
  row.maxAccNorm = s.maxAccNorm;
  row.maxAngAccNorm = vpMath::deg(s.maxAngAccNorm);
  row.limitViolations = static_cast<int>(s.limitViolations);
  return row;
}

std::vector<CampaignRow> runCampaignRange(const ServoConfig &servo, const CampaignConfig &campaign, int first, int last,
                                          int threads, const std::function<void(int, int)> &progress)
{
  const int total = std::max(0, last - first);
  std::vector<CampaignRow> rows(total);
  auto makeWorker = [&]() {
    return [&](int k) {
      try {
        rows[k] = runCampaignRun(servo, campaign, first + k);
      } catch (const std::exception &e) {
        // One run that cannot be set up (e.g. a start with no IK solution) is a failed row, not a dead campaign.
        rows[k].index = first + k;
        rows[k].seed = campaign.seed + static_cast<unsigned int>(first + k);
        rows[k].start = drawStart(campaign, first + k);
        rows[k].status = std::string("error: ") + e.what();
      }
    };
  };
  parallelFor(total, threads, makeWorker, progress);
  return rows;
}

void writeRunsCsv(const std::string &path, const std::vector<CampaignRow> &rows)
{
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error(path + ": cannot write");
  out << kHeader << '\n' << std::setprecision(12);
  for (const CampaignRow &r : rows) {
    std::string status = r.status;
    std::replace(status.begin(), status.end(), ',', ';'); // keep the CSV's columns
    out << r.index << ',' << r.seed << ',' << r.start.d << ',' << r.start.l << ',' << vpMath::deg(r.start.theta) << ','
        << vpMath::deg(r.start.phi) << ',' << status << ',' << int(r.converged) << ',';
    if (r.tConverged)
      out << *r.tConverged;
    out << ',' << r.finalErrorMax << ',' << r.maxVNorm << ',' << r.maxWNorm << ',' << r.maxAccNorm << ','
        << r.maxAngAccNorm << ',' << r.limitViolations << '\n';
  }
}

std::vector<CampaignRow> readRunsCsv(const std::string &path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot read");
  std::string line;
  std::getline(in, line);
  if (line != kHeader)
    throw std::runtime_error(path + ": not a p2pvs runs.csv (unexpected header)");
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
    if (f.size() != 15)
      throw std::runtime_error(path + ": line " + std::to_string(lineNo) + " has " + std::to_string(f.size()) +
                               " fields, expected 15");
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
      rows.push_back(r);
    } catch (const std::exception &) {
      throw std::runtime_error(path + ": line " + std::to_string(lineNo) + " has a field that is not a number");
    }
  }
  return rows;
}

nlohmann::json summarizeCampaign(const std::vector<CampaignRow> &rows, const ServoConfig &servo,
                                 const CampaignConfig &campaign)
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
  auto percentiles = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    auto at = [&v](double q) {
      if (v.empty())
        return json(nullptr);
      const double pos = q * (v.size() - 1);
      const size_t lo = static_cast<size_t>(std::floor(pos)), hi = std::min(v.size() - 1, lo + 1);
      return json(v[lo] + (pos - lo) * (v[hi] - v[lo]));
    };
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
  addRunSettings(j, servo);
  j["duration"] = servo.duration;
  return j;
}

std::pair<int, int> shardRange(int runs, int k, int n)
{
  if (n < 1 || k < 1 || k > n)
    throw std::invalid_argument("--shard K/N needs 1 <= K <= N, got " + std::to_string(k) + "/" + std::to_string(n));
  const long long a = static_cast<long long>(runs) * (k - 1) / n, b = static_cast<long long>(runs) * k / n;
  return {static_cast<int>(a), static_cast<int>(b)};
}

} // namespace p2pvs
