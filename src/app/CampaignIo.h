// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <p2pvs/loop/Campaign.h>

namespace p2pvs
{

//! runs.csv's header line and one row (no line ends).
extern const char *const kRunsCsvHeader;
std::string runsCsvRow(const CampaignRow &row);
//! The columns runs.csv and chain_runs.csv gain, last, with campaign.mount_error (docs/calibration.md).
extern const char *const kMountErrorColumns;
//! runs.csv's header line for `campaign`: kRunsCsvHeader, then kMountErrorColumns when it draws a mount error.
std::string runsCsvHeader(const CampaignSpec &campaign);
//! A row's kMountErrorColumns, each after a comma: the drawn error, the expected and the final true alignment.
std::string mountErrorValues(const CampaignRow &row);
//! The columns runs.csv gains, last, when the campaign draws a fixture error (campaign.fixture_error_mm/_deg).
extern const char *const kFixtureErrorColumns;
//! A row's kFixtureErrorColumns, each after a comma: the drawn error, the final true alignment, the hole aligned with.
std::string fixtureErrorValues(const CampaignRow &row);
//! runs.csv: one row per run, in the order of the rows.
void writeRunsCsv(const std::string &path, const std::vector<CampaignRow> &rows);
std::vector<CampaignRow> readRunsCsv(const std::string &path);

//! summary.json: success rate with its 95% Wilson interval, convergence-time percentiles, the worst runs' seeds.
nlohmann::json summarizeCampaign(const std::vector<CampaignRow> &rows, const RunSpec &servo,
                                 const CampaignSpec &campaign);

} // namespace p2pvs
