// SPDX-License-Identifier: GPL-2.0-or-later
#include "RsiJson.h"

#include <fstream>
#include <stdexcept>

namespace p2pvs
{

nlohmann::json durationJson(const rsi::DurationSummary &d)
{
  return {{"count", d.count},
          {"p50_us", 1e6 * d.p50},
          {"p99_us", 1e6 * d.p99},
          {"max_us", 1e6 * d.max},
          {"mean_us", 1e6 * d.mean}};
}

nlohmann::json linkStatisticsJson(const rsi::LinkStatistics &s)
{
  nlohmann::json rejected = nlohmann::json::object();
  for (std::size_t i = 1; i < rsi::kTelegramErrorCount; ++i)
    if (s.rejectedBy[i] > 0)
      rejected[rsi::toString(static_cast<rsi::TelegramError>(i))] = s.rejectedBy[i];
  return {{"telegrams", s.telegrams},
          {"replies", s.replies},
          {"rejected", s.rejected},
          {"rejected_by", rejected},
          {"wrong_sender", s.wrongSender},
          {"duplicates", s.duplicates},
          {"stale", s.stale},
          {"ipoc_resyncs", s.ipocResyncs},
          {"superseded", s.superseded},
          {"refused_corrections", s.refusedCorrections},
          {"send_errors", s.sendErrors},
          {"late_replies", s.lateReplies},
          {"missed_cycles", s.missedCycles},
          {"link_lost", s.linkLost},
          {"controller_delay", s.hasDelay ? nlohmann::json(s.controllerDelayIncrease()) : nlohmann::json()},
          {"last_ipoc", s.lastIpoc},
          {"last_ipoc_step", s.lastIpocStep},
          {"latency", durationJson(s.latency)},
          {"period", durationJson(s.period)},
          {"jitter", durationJson(s.jitter)}};
}

nlohmann::json kukaRsiReportJson(const KukaRsiReport &r)
{
  return {{"corrections_sent", r.cycles},
          {"scaled", r.scaled},
          {"non_finite", r.nonFinite},
          {"zeroed", r.zeroed},
          {"cap_reached", r.capReached},
          {"max_step_translation_mm", r.maxStepTranslation},
          {"max_step_rotation_deg", r.maxStepRotation},
          {"cumulative_translation_mm", r.cumulativeTranslation},
          {"cumulative_rotation_deg", r.cumulativeRotation},
          {"end_status", r.endStatus},
          {"link", linkStatisticsJson(r.link)}};
}

void addToJsonFile(const std::string &path, const std::string &key, const nlohmann::json &value)
{
  nlohmann::json j;
  {
    std::ifstream in(path);
    if (!in)
      throw std::runtime_error("cannot read " + path);
    in >> j;
  }
  j[key] = value;
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out)
    throw std::runtime_error("cannot write " + path);
}

} // namespace p2pvs
