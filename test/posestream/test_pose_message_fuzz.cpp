// SPDX-License-Identifier: GPL-2.0-or-later
// A bounded, seeded fuzz of the pose message parser (built with AddressSanitizer and UBSan): mutated real datagrams
// never crash it, and whatever it accepts is a message the writer writes back to the same values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "PoseMessageMutator.h"
#include <p2pvs/posestream/PoseMessage.h>

using namespace p2pvs::posestream;

namespace
{

std::vector<std::string> corpus()
{
  std::vector<std::string> seeds;
  for (const auto &entry : std::filesystem::directory_iterator("test/posestream/fuzz_corpus")) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    seeds.push_back(ss.str());
  }
  std::sort(seeds.begin(), seeds.end()); // directory order is not fixed: the run must be
  return seeds;
}

bool same(const PoseMessage &a, const PoseMessage &b)
{
  const bool pose = !a.found || (a.x == b.x && a.y == b.y && a.z == b.z && a.a == b.a && a.b == b.b && a.c == b.c);
  return a.t == b.t && a.seq == b.seq && a.found == b.found && pose;
}

//! What an accepted message must satisfy; `why` says which property failed.
bool propertiesHold(const std::string &input, std::string &why)
{
  const PoseMessageParse p = parsePoseMessage(input);
  if (!p.ok())
    return true;
  const PoseMessage &m = p.message;
  if (input.size() > kMaxPoseMessageSize) {
    why = "an oversized input was accepted";
    return false;
  }
  for (const double v : {m.x, m.y, m.z})
    if (!std::isfinite(v) || std::fabs(v) > kMaxTranslationMm) {
      why = "a translation not finite or out of bounds";
      return false;
    }
  for (const double v : {m.a, m.b, m.c})
    if (!std::isfinite(v) || std::fabs(v) > kMaxAngleDeg) {
      why = "an angle not finite or out of bounds";
      return false;
    }
  if (!std::isfinite(m.t) || m.seq > kMaxSeq) {
    why = "t not finite or seq out of bounds";
    return false;
  }
  PoseMessageBuffer buffer;
  const std::size_t n = writePoseMessage(m, buffer);
  if (n == 0) {
    why = "the writer refuses an accepted message";
    return false;
  }
  const PoseMessageParse again = parsePoseMessage(std::string_view(buffer.data(), n));
  if (!again.ok() || !same(again.message, m)) {
    why = "the written message does not read back the same";
    return false;
  }
  return true;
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
    ASSERT_TRUE(propertiesHold(s, why)) << why << " in run " << i << ":\n" << s;
    accepted += parsePoseMessage(s).ok() ? 1 : 0;
    oversized += s.size() > kMaxPoseMessageSize ? 1 : 0;
  }
  // Both sides are exercised: some mutants stay valid messages, most do not; some are too large.
  EXPECT_GT(accepted, runs / 100);
  EXPECT_LT(accepted, runs / 2);
  EXPECT_GT(oversized, 0);
  std::cout << accepted << " of " << runs << " mutants accepted, " << oversized << " oversized" << std::endl;
}
