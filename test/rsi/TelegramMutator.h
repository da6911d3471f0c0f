// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// A deterministic mutator of telegrams: XML tokens and numbers at the edges on the shared TextMutator.
#include <iterator>
#include <string>
#include <vector>

#include "support/TextMutator.h"

namespace p2pvs::rsi::test
{

//! A seed with 1 to 8 mutations.
class TelegramMutator : public p2pvs::test::TextMutator
{
public:
  TelegramMutator(std::vector<std::string> seeds, std::uint64_t seed) : TextMutator(dialect(), std::move(seeds), seed)
  {
  }

private:
  static p2pvs::test::MutatorDialect dialect()
  {
    static const char *const kTokens[] = {"<",
                                          ">",
                                          "/>",
                                          "</",
                                          "\"",
                                          "'",
                                          "=",
                                          " ",
                                          "\n",
                                          "<IPOC>",
                                          "</IPOC>",
                                          "<RIst",
                                          "<Rob>",
                                          "</Rob>",
                                          "<!--",
                                          "-->",
                                          "<?",
                                          "?>",
                                          "<![CDATA[",
                                          "<!DOCTYPE x>",
                                          "&amp;",
                                          "nan",
                                          "inf",
                                          "-inf",
                                          "1e999",
                                          "-0",
                                          "18446744073709551615",
                                          "18446744073709551616",
                                          "+",
                                          "X=\"1\"",
                                          "TYPE=\"KUKA\"",
                                          "0x10",
                                          "\0",
                                          "\xff"};
    p2pvs::test::MutatorDialect d;
    d.tokens.assign(std::begin(kTokens), std::end(kTokens));
    d.firstNumber = 21;
    d.numbers = 7;
    d.numberChars = "0123456789.";
    d.maxPiece = 40;
    d.repeatPieces = false;
    d.maxSize = 4096;
    return d;
  }
};

} // namespace p2pvs::rsi::test
