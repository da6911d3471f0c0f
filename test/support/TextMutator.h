// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// A deterministic mutator of short text messages (telegrams, datagrams): byte edits, the format's tokens, numbers at
// the edges, splices of two seeds. What differs between formats is a MutatorDialect; the mutations are one.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace p2pvs::test
{

//! What a format adds to the mutations: its tokens, its numbers at the edges, its size limits.
struct MutatorDialect {
  std::vector<std::string> tokens; //!< inserted anywhere; tokens[firstNumber, firstNumber + numbers) are numbers
  std::size_t firstNumber = 0;
  std::size_t numbers = 0;
  std::string numberChars = "0123456789."; //!< what a number run is made of, once it starts with a digit
  std::size_t maxPiece = 40;               //!< longest range a duplication copies
  bool repeatPieces = false;               //!< a duplication may insert its range many times (oversized inputs)
  std::size_t maxSize = 4096;              //!< a mutated message is cut to this many bytes
};

class TextMutator
{
public:
  TextMutator(MutatorDialect dialect, std::vector<std::string> seeds, std::uint64_t seed)
      : m_dialect(std::move(dialect)), m_seeds(std::move(seeds)), m_rng(seed)
  {
  }

  //! A seed with 1 to 8 mutations, at most maxSize bytes.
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
    const MutatorDialect &d = m_dialect;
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
      s.insert(where, d.tokens[pick(d.tokens.size())]);
      break;
    case 4: { // duplicate a range (keys given twice; with repeatPieces, padding past the size limit)
      if (s.empty())
        break;
      const std::size_t from = pick(s.size());
      const std::string piece = s.substr(from, 1 + pick(d.maxPiece));
      if (!d.repeatPieces) {
        s.insert(where, piece);
        break;
      }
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
      const std::size_t at = s.find_first_of("0123456789", where);
      if (at == std::string::npos)
        break;
      const std::size_t e = s.find_first_not_of(d.numberChars, at);
      s.replace(at, (e == std::string::npos ? s.size() : e) - at, d.tokens[d.firstNumber + pick(d.numbers)]);
      break;
    }
    }
    if (s.size() > d.maxSize)
      s.resize(d.maxSize);
  }

  MutatorDialect m_dialect;
  std::vector<std::string> m_seeds;
  std::mt19937_64 m_rng;
};

} // namespace p2pvs::test
