// SPDX-License-Identifier: GPL-2.0-or-later
#include "InsertionReport.h"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <visp3/core/vpMath.h>

namespace p2pvs
{

nlohmann::json insertionJson(const InsertionSummary &s)
{
  using nlohmann::json;
  json j;
  j["outcome"] = toString(s.outcome);
  j["inserted"] = s.outcome == InsertionOutcome::inserted;
  j["strategy"] = s.strategy;
  j["approach"] = s.approach;
  j["stop_reason"] = s.stopReason;
  j["time"] = s.time;
  j["time_to_depth"] = s.timeToDepth ? json(*s.timeToDepth) : json(nullptr);
  j["target_depth_mm"] = 1e3 * s.targetDepth;
  j["final_depth_mm"] = 1e3 * s.finalDepth;
  j["final_lateral_mm"] = 1e3 * s.finalLateral;
  j["final_tilt_deg"] = vpMath::deg(s.finalTilt);
  j["start_lateral_mm"] = 1e3 * s.startLateral;
  j["start_tilt_deg"] = vpMath::deg(s.startTilt);
  j["peak_force"] = s.peakForce;
  j["peak_axial_force"] = s.peakAxialForce;
  j["peak_lateral_force"] = s.peakLateralForce;
  j["peak_torque"] = s.peakTorque;
  j["peak_contact_force"] = s.peakContactForce;
  j["max_penetration_um"] = 1e6 * s.maxPenetration;
  j["warn_cycles"] = s.warnCycles;
  j["simulated_cycles"] = s.simulatedCycles;
  j["search_cycles"] = s.searchCycles;
  j["retracted"] = s.retracted;
  return j;
}

void addInsertionToSummary(const std::string &path, const InsertionSummary &s)
{
  nlohmann::json j;
  {
    std::ifstream in(path);
    if (!in)
      throw std::runtime_error("cannot read " + path);
    in >> j;
  }
  j["insertion"] = insertionJson(s);
  std::ofstream out(path);
  out << std::setw(2) << j << "\n";
  if (!out)
    throw std::runtime_error("cannot write " + path);
}

std::string describe(const InsertionSummary &s)
{
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << "insertion (" << s.strategy << ", " << s.approach
    << "): " << toString(s.outcome) << " (" << s.stopReason << ") after " << s.time << " s; depth "
    << 1e3 * s.finalDepth << " mm of " << 1e3 * s.targetDepth << "; peak |F| " << s.peakForce << " N, lateral "
    << s.peakLateralForce << " N, |M| " << s.peakTorque << " N m; start offset " << 1e3 * s.startLateral << " mm, "
    << vpMath::deg(s.startTilt) << " deg";
  return o.str();
}

} // namespace p2pvs
