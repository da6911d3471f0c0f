// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <p2pvs/loop/KukaRsiRobot.h>
#include <p2pvs/rsi/DurationHistogram.h>
#include <p2pvs/rsi/RsiEndpoint.h>

namespace p2pvs
{

//! Percentiles in microseconds: {count, p50_us, p99_us, max_us, mean_us}.
nlohmann::json durationJson(const rsi::DurationSummary &d);
//! The endpoint's link statistics (docs/rsi.md#link-statistics).
nlohmann::json linkStatisticsJson(const rsi::LinkStatistics &s);
//! What the kuka_rsi robot sent over a run, with its link statistics under "link".
nlohmann::json kukaRsiReportJson(const KukaRsiReport &r);
//! Adds `value` under `key` to the JSON object in the file at `path` (summary.json, written by another writer).
void addToJsonFile(const std::string &path, const std::string &key, const nlohmann::json &value);

} // namespace p2pvs
