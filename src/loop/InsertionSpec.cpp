// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/InsertionSpec.h>

namespace p2pvs
{

namespace
{

struct StrategyName {
  const char *operator()(const FeedStrategy &) const { return "feed"; }
  const char *operator()(const ServoThenFeedStrategy &) const { return "servo_then_feed"; }
  const char *operator()(const CompliantStrategy &) const { return "compliant"; }
  const char *operator()(const SpiralStrategy &) const { return "spiral"; }
};

} // namespace

const char *strategyName(const InsertionStrategy &strategy)
{
  return std::visit(StrategyName{}, strategy);
}

const char *toString(InsertionApproach approach)
{
  return approach == InsertionApproach::servo ? "servo" : "feed_forward";
}

const char *toString(InsertionOutcome outcome)
{
  switch (outcome) {
  case InsertionOutcome::notStarted:
    return "not_started";
  case InsertionOutcome::inserted:
    return "inserted";
  case InsertionOutcome::wedged:
    return "wedged";
  case InsertionOutcome::jammed:
    return "jammed";
  case InsertionOutcome::missed:
    return "missed";
  case InsertionOutcome::timeout:
    return "timeout";
  }
  return "?";
}

} // namespace p2pvs
