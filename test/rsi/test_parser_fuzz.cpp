// SPDX-License-Identifier: GPL-2.0-or-later
// A bounded, seeded fuzz of the telegram parsers (built with AddressSanitizer and UBSan where available):
// mutated real telegrams never crash them, and what they accept satisfies TelegramProperties.h.
#include <gtest/gtest.h>

#include "TelegramMutator.h"
#include "TelegramProperties.h"
#include "support/FuzzCorpus.h"

using namespace p2pvs::rsi;

namespace
{

std::vector<std::string> corpus()
{
  return p2pvs::test::readFuzzCorpus("test/rsi/fuzz_corpus");
}

} // namespace

TEST(RsiParserFuzz, SeedsAreValidTelegrams)
{
  const std::vector<std::string> seeds = corpus();
  ASSERT_GE(seeds.size(), 4u);
  std::size_t valid = 0;
  for (const std::string &s : seeds)
    valid += (parseRobotTelegram(s).ok() || parseSensorReply(s).ok()) ? 1 : 0;
  EXPECT_EQ(valid, seeds.size());
}

TEST(RsiParserFuzz, MutatedTelegramsNeverBreakTheProperties)
{
  test::TelegramMutator mutator(corpus(), 20261215);
  const int runs = 200000;
  int accepted = 0;
  for (int i = 0; i < runs; ++i) {
    const std::string s = mutator.next();
    std::string why;
    ASSERT_TRUE(test::telegramPropertiesHold(s, why)) << why << " in run " << i << ":\n" << s;
    accepted += parseRobotTelegram(s).ok() ? 1 : 0;
  }
  // Both sides are exercised: some mutants stay valid telegrams, most do not.
  EXPECT_GT(accepted, runs / 100);
  EXPECT_LT(accepted, runs / 2);
  std::cout << accepted << " of " << runs << " mutants accepted as <Rob> telegrams" << std::endl;
}

// Found by the libFuzzer run: the parser reads past a '>' inside a quoted attribute value, as XML allows; the
// properties' own scan once stopped there and called the parser's IPOC one it had not written.
TEST(RsiParserFuzz, AQuotedGreaterThanInAnIpocAttributeIsReadAsTheParserReadsIt)
{
  const std::string rob = "<Rob Type=\"KUKA\"><RIst X=\"1\" Y=\"2\" Z=\"3\" A=\"0\" B=\"0\" C=\"0\"/>"
                          "<IPOC a=\"1>23\">456</IPOC></Rob>";
  const auto r = parseRobotTelegram(rob);
  std::string why;
  EXPECT_TRUE(test::telegramPropertiesHold(rob, why)) << why;
  if (r.ok()) {
    EXPECT_EQ(r.telegram.ipoc, 456u);
  }
  EXPECT_TRUE(test::ipocWrittenIn(rob, 456));
  EXPECT_FALSE(test::ipocWrittenIn(rob, 23)) << "a number inside the attribute is not the element's";
}
