// SPDX-License-Identifier: GPL-2.0-or-later
// A bounded, seeded fuzz of the pose message parser (built with AddressSanitizer and UBSan): mutated real datagrams
// never break the contract of PoseMessageProperties.h (the libFuzzer harness fuzz_pose_message checks the same).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "PoseMessageMutator.h"
#include "PoseMessageProperties.h"
#include "support/FuzzCorpus.h"
#include <p2pvs/posestream/PoseMessage.h>

using namespace p2pvs::posestream;

namespace
{

std::vector<std::string> corpus()
{
  return p2pvs::test::readFuzzCorpus("test/posestream/fuzz_corpus");
}

} // namespace

TEST(PoseMessageFuzz, SeedsAreValidMessages)
{
  const std::vector<std::string> seeds = corpus();
  ASSERT_GE(seeds.size(), 4u);
  for (const std::string &s : seeds)
    EXPECT_TRUE(parsePoseMessage(s).ok()) << toString(parsePoseMessage(s).error) << ": " << s;
}

TEST(PoseMessageFuzz, MutatedMessagesNeverBreakTheProperties)
{
  test::PoseMessageMutator mutator(corpus(), 20261215);
  const int runs = 200000;
  int accepted = 0, oversized = 0;
  for (int i = 0; i < runs; ++i) {
    const std::string s = mutator.next();
    std::string why;
    ASSERT_TRUE(test::poseMessagePropertiesHold(s, why)) << why << " in run " << i << ":\n" << s;
    accepted += parsePoseMessage(s).ok() ? 1 : 0;
    oversized += s.size() > kMaxPoseMessageSize ? 1 : 0;
  }
  // Both sides are exercised: some mutants stay valid messages, most do not; some are too large.
  EXPECT_GT(accepted, runs / 100);
  EXPECT_LT(accepted, runs / 2);
  EXPECT_GT(oversized, 0);
  std::cout << accepted << " of " << runs << " mutants accepted, " << oversized << " oversized" << std::endl;
}

TEST(PoseMessageFuzz, TheSecondScannerFindsTheMembersAsWritten)
{
  // The properties' own scanner, on a message with escapes, blanks and an unknown key.
  test::RawMembers m;
  ASSERT_TRUE(test::splitMembers(" {\"t\" : 1.5e0,\"note\":\"a \\\"q\\\" }\" , \"found\":false,\"seq\":3}\n", m));
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].first, "t");
  EXPECT_EQ(m[0].second, "1.5e0");
  EXPECT_EQ(m[1].first, "note");
  EXPECT_EQ(m[1].second, "\"a \\\"q\\\" }\"");
  EXPECT_EQ(m[2].second, "false");
  EXPECT_EQ(m[3].second, "3");
  test::RawMembers none;
  EXPECT_FALSE(test::splitMembers("{\"t\":1", none));
  EXPECT_FALSE(test::splitMembers("{\"t\":1} x", none));
  // Every seed keeps the contract; an acceptance the contract forbids is caught.
  std::string why;
  for (const std::string &s : corpus())
    EXPECT_TRUE(test::poseMessagePropertiesHold(s, why)) << why << ": " << s;
  const std::string good = "{\"t\":2.5,\"seq\":4,\"found\":true,\"x\":1,\"y\":2,\"z\":3,\"a\":4,\"b\":5,\"c\":6}";
  const PoseMessage read = parsePoseMessage(good).message;
  ASSERT_TRUE(test::acceptedMessageHolds(good, read, why)) << why;
  PoseMessage wrong = read;
  wrong.z = 3.0000000000000004; // not the number written
  EXPECT_FALSE(test::acceptedMessageHolds(good, wrong, why));
  wrong = read;
  wrong.seq = 5;
  EXPECT_FALSE(test::acceptedMessageHolds(good, wrong, why));
  wrong = read;
  wrong.found = false;
  EXPECT_FALSE(test::acceptedMessageHolds(good, wrong, why));
  const auto without = [&](const std::string &key) {
    std::string s = good;
    const std::size_t at = s.find("\"" + key + "\":");
    s.erase(at, s.find_first_of(",}", at) + 1 - at);
    if (s[s.size() - 1] != '}') // the last member went with its brace
      s.back() = '}';
    return s;
  };
  for (const char *key : {"t", "seq", "found", "x", "c"}) {
    const std::string s = without(key);
    EXPECT_FALSE(parsePoseMessage(s).ok()) << s;
    EXPECT_FALSE(test::acceptedMessageHolds(s, read, why)) << s;
  }
  const std::string infinite = "{\"t\":1e999,\"seq\":4,\"found\":false}";
  PoseMessage inf;
  inf.t = HUGE_VAL;
  inf.seq = 4;
  EXPECT_FALSE(parsePoseMessage(infinite).ok());
  EXPECT_FALSE(test::acceptedMessageHolds(infinite, inf, why));
  EXPECT_FALSE(test::acceptedMessageHolds(good + good, read, why)); // two objects
}
