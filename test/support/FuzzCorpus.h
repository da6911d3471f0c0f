// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// The seeds of a fuzz corpus folder for the bounded, seeded fuzz tests.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace p2pvs::test
{

//! Every regular file of the folder, whole, sorted by content: the directory's order is not fixed, the run must be.
inline std::vector<std::string> readFuzzCorpus(const std::filesystem::path &folder)
{
  std::vector<std::string> seeds;
  for (const auto &entry : std::filesystem::directory_iterator(folder)) {
    if (!entry.is_regular_file())
      continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    seeds.push_back(ss.str());
  }
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

} // namespace p2pvs::test
