// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// A deterministic mutator of pose messages: JSON tokens and numbers at the edges on the shared TextMutator.
#include <iterator>
#include <string>
#include <vector>

#include "support/TextMutator.h"

namespace p2pvs::posestream::test
{

//! A seed with 1 to 8 mutations, at most 2048 bytes (so that oversized inputs are among them).
class PoseMessageMutator : public p2pvs::test::TextMutator
{
public:
  PoseMessageMutator(std::vector<std::string> seeds, std::uint64_t seed)
      : TextMutator(dialect(), std::move(seeds), seed)
  {
  }

private:
  static p2pvs::test::MutatorDialect dialect()
  {
    static const char *const kTokens[] = {"{",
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
    p2pvs::test::MutatorDialect d;
    d.tokens.assign(std::begin(kTokens), std::end(kTokens));
    d.firstNumber = 23;
    d.numbers = 12;
    d.numberChars = "0123456789.eE+-";
    d.maxPiece = 60;
    d.repeatPieces = true;
    d.maxSize = 2048;
    return d;
  }
};

} // namespace p2pvs::posestream::test
