// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// A deterministic mutator of pose messages: byte edits, JSON tokens, numbers at the edges, splices of two seeds.
#include <array>
#include <random>
#include <string>
#include <vector>

namespace p2pvs::posestream::test
{

class PoseMessageMutator
{
public:
  PoseMessageMutator(std::vector<std::string> seeds, std::uint64_t seed) : m_seeds(std::move(seeds)), m_rng(seed) {}

  //! A seed with 1 to 8 mutations, at most 2048 bytes (so that oversized inputs are among them).
  std::string next()
  {
    std::string s = m_seeds[pick(m_seeds.size())];
    const std::size_t n = 1 + pick(8);
    for (std::size_t i = 0; i < n; ++i)
      mutate(s);
    return s;
  }

private:
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(m_rng() % n); }

  void mutate(std::string &s)
  {
    static const std::array<const char *, 37> kTokens = {"{",
                                                         "}",
                                                         "[",
                                                         "]",
                                                         "\"",
                                                         ":",
                                                         ",",
                                                         " ",
                                                         "\n",
                                                         "\\",
                                                         "\\u",
                                                         "\\u00",
                                                         "\"t\":",
                                                         "\"seq\":",
                                                         "\"found\":",
                                                         "\"x\":",
                                                         "true",
                                                         "false",
                                                         "null",
                                                         "{\"a\":1}",
                                                         "[1,2]",
                                                         "\"found\":true,",
                                                         "\"x\":1,",
                                                         "nan",
                                                         "inf",
                                                         "1e999",
                                                         "-1e999",
                                                         "1e-999",
                                                         "-0",
                                                         "9007199254740992",
                                                         "18446744073709551616",
                                                         "+",
                                                         "0x10",
                                                         "1.",
                                                         ".5",
                                                         "\0",
                                                         "\xff"};
    const std::size_t where = pick(s.size() + 1);
    switch (pick(8)) {
    case 0: // flip a bit
      if (!s.empty())
        s[pick(s.size())] ^= static_cast<char>(1u << pick(8));
      break;
    case 1: // random byte
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(where), static_cast<char>(m_rng() & 0xff));
      break;
    case 2: // delete a range
      if (!s.empty())
        s.erase(where >= s.size() ? s.size() - 1 : where, 1 + pick(16));
      break;
    case 3: // insert a token
      s.insert(where, kTokens[pick(kTokens.size())]);
      break;
    case 4: { // duplicate a range (keys given twice, padding past the size limit)
      if (s.empty())
        break;
      const std::size_t from = pick(s.size());
      const std::string piece = s.substr(from, 1 + pick(60));
      for (std::size_t k = 1 + pick(pick(8) == 0 ? 40 : 2); k > 0; --k)
        s.insert(where, piece);
      break;
    }
    case 5: // truncate
      s.resize(where);
      break;
    case 6: { // splice with another seed
      const std::string &o = m_seeds[pick(m_seeds.size())];
      s = s.substr(0, where) + o.substr(pick(o.size() + 1));
      break;
    }
    default: { // replace a number by a number at the edges
      const std::size_t d = s.find_first_of("0123456789", where);
      if (d == std::string::npos)
        break;
      const std::size_t e = s.find_first_not_of("0123456789.eE+-", d);
      s.replace(d, (e == std::string::npos ? s.size() : e) - d, kTokens[23 + pick(12)]);
      break;
    }
    }
    if (s.size() > 2048)
      s.resize(2048);
  }

  std::vector<std::string> m_seeds;
  std::mt19937_64 m_rng;
};

} // namespace p2pvs::posestream::test
