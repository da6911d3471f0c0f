// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <fstream>
#include <string>

#include "ServoLoop.h"

namespace p2pvs
{

/*!
  log.csv: one row per cycle. t in s from the start of the run; e (servo's, from the measurement) and e*_true (from
  the true pose) in m; x..c the true cMh (m, deg, KUKA's a b c); mx..mc the measured cMh; v_norm (m/s) and w_norm
  (deg/s) the commanded tool twist's norms, vx..wz its components (m/s, deg/s); v_meas, w_meas what the robot made.
*/
class ServoLog
{
public:
  explicit ServoLog(const std::string &path);
  void write(const CycleRecord &r);

private:
  std::ofstream m_out;
  std::string m_path;
};

//! summary.json, with the config's key figures beside the results.
void writeSummaryJson(const std::string &path, const ServoSummary &s, const ServoConfig &c);

} // namespace p2pvs
