// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/Campaign.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <visp3/core/vpMath.h>

#include <p2pvs/loop/IdealKinematicLoop.h>
#include <p2pvs/loop/ParallelFor.h>
#include <p2pvs/loop/PartPriors.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/ServoLoop.h>

namespace p2pvs
{

namespace
{

double uniform(std::mt19937 &rng, const std::array<double, 2> &r)
{
  return r[0] == r[1] ? r[0] : std::uniform_real_distribution<double>(r[0], r[1])(rng);
}

} // namespace

const char *toString(CampaignRegion region)
{
  return region == CampaignRegion::Visible ? "visible" : "grid";
}

Viewpoint drawStart(const CampaignSpec &c, int index)
{
  std::mt19937 rng(c.seed + static_cast<unsigned int>(index));
  constexpr int kMaxDraws = 10000;
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    Viewpoint v;
    v.d = uniform(rng, c.d);
    v.l = uniform(rng, c.l);
    v.theta = uniform(rng, c.theta);
    v.phi = uniform(rng, c.phi);
    if (c.region == CampaignRegion::Grid || startVisible(holePoseFromViewpoint(v), c.visibility).visible)
      return v;
  }
  throw std::runtime_error("the campaign's region holds no start the camera sees (" + std::to_string(kMaxDraws) +
                           " draws)");
}

vpHomogeneousMatrix drawFixtureError(const CampaignSpec &c, int index)
{
  if (!(c.fixtureErrorTranslation > 0) && !(c.fixtureErrorRotation > 0))
    return vpHomogeneousMatrix();
  // Its own stream: the start drawn from the same seed stays the one a campaign without this draws.
  std::seed_seq seq{c.seed + static_cast<unsigned int>(index), 0x6669u};
  std::mt19937 rng(seq);
  const std::array<double, 2> t = {-c.fixtureErrorTranslation, c.fixtureErrorTranslation};
  const std::array<double, 2> r = {-c.fixtureErrorRotation, c.fixtureErrorRotation};
  const double tx = uniform(rng, t), ty = uniform(rng, t), tz = uniform(rng, t);
  const double rx = uniform(rng, r), ry = uniform(rng, r), rz = uniform(rng, r);
  return vpHomogeneousMatrix(tx, ty, tz, rx, ry, rz);
}

FixtureSpec campaignFixture(const FixtureSpec &fixture, const CampaignSpec &c, int index)
{
  if (!(c.fixtureErrorTranslation > 0) && !(c.fixtureErrorRotation > 0))
    return fixture;
  FixtureSpec f = fixture;
  f.priors = true;
  f.error = drawFixtureError(c, index);
  f.toleranceTranslation = std::max(f.toleranceTranslation, std::sqrt(3.0) * c.fixtureErrorTranslation);
  f.toleranceRotation = std::max(f.toleranceRotation, std::sqrt(3.0) * c.fixtureErrorRotation);
  return f;
}

namespace
{

ServoSummary runServoLoop(const RunSpec &c, const std::function<void(const CycleRecord &)> &onCycle,
                          const std::atomic<bool> *stop)
{
  Rig rig = makeRig(c);
  ServoLoop loop(c, *rig.robot, *rig.sensor);
  if (!stop)
    return loop.run(onCycle);
  return loop.run([&](const CycleRecord &r) {
    throwIfStopped(stop);
    if (onCycle)
      onCycle(r);
  });
}

} // namespace

std::optional<MountErrorDraw> campaignMountError(const RunSpec &servo, const CampaignSpec &campaign, int index)
{
  if (!campaign.mountError.any())
    return std::nullopt;
  RunSpec c = servo;
  return applyMountError(c, drawMountError(campaign.mountError, campaign.seed + static_cast<unsigned int>(index)));
}

bool runsOnIdealKinematicLoop(const RunSpec &servo, bool withLog)
{
  return !withLog && idealKinematicApplies(servo);
}

const char *campaignEngine(const RunSpec &servo, bool withLog)
{
  return runsOnIdealKinematicLoop(servo, withLog) ? "ideal_kinematic" : "servo_loop";
}

CampaignRow runCampaignRun(const RunSpec &servo, const CampaignSpec &campaign, int index,
                           const std::function<void(const CycleRecord &)> &onCycle, ServoSummary *summary,
                           const std::atomic<bool> *stop)
{
  CampaignRow row;
  row.index = index;
  row.seed = campaign.seed + static_cast<unsigned int>(index);
  row.start = drawStart(campaign, index);
  RunSpec c = servo;
  c.seed = row.seed;
  c.initialCMh = holePoseFromViewpoint(row.start);
  row.mount = campaignMountError(servo, campaign, index);
  if (row.mount)
    applyMountError(c, row.mount->cbMc);
  c.fixture = campaignFixture(c.fixture, campaign, index);
  if (campaign.fixtureErrorTranslation > 0 || campaign.fixtureErrorRotation > 0)
    row.fixtureError = c.fixture.error;
  const ServoSummary s =
      runsOnIdealKinematicLoop(c, static_cast<bool>(onCycle)) ? runIdealKinematic(c) : runServoLoop(c, onCycle, stop);
  if (summary)
    *summary = s;
  row.status = s.status;
  row.converged = s.converged;
  row.tConverged = s.tConverged;
  row.finalErrorMax = s.finalErrorMax;
  row.maxVNorm = s.maxVNorm;
  row.maxWNorm = vpMath::deg(s.maxWNorm);
  row.maxAccNorm = s.maxAccNorm;
  row.maxAngAccNorm = vpMath::deg(s.maxAngAccNorm);
  row.limitViolations = static_cast<int>(s.limitViolations);
  row.finalLateralMm = s.finalLateralMm;
  row.finalAxisDeg = s.finalAxisDeg;
  // Which hole the tool ended on, by the truth: a wrong one is the failure the priors must never cause.
  const std::size_t aligned = declaredHoleNearestAxis(c.scene, s.finalWMt, &row.alignedHoleDistanceMm);
  row.alignedHoleDistanceMm *= 1e3;
  if (!declaredHolePoses(c.scene).empty()) {
    row.alignedHole = static_cast<int>(aligned);
    row.alignedHoleName = declaredHoleName(c.scene, aligned);
    row.wrongHole = aligned != declaredTarget(c.scene, c.wMh);
  }
  return row;
}

std::vector<CampaignRow> runCampaignRuns(const RunSpec &servo, const CampaignSpec &campaign,
                                         const std::vector<int> &indices, int threads,
                                         const BatchHooks<CampaignRow> &hooks)
{
  auto makeRun = [&]() {
    return [&](int index) {
      try {
        return runCampaignRun(servo, campaign, index, {}, nullptr, hooks.stop);
      } catch (const std::exception &e) {
        // One run that cannot be set up (e.g. a start with no IK solution) is a failed row, not a dead campaign.
        CampaignRow failed;
        failed.index = index;
        failed.seed = campaign.seed + static_cast<unsigned int>(index);
        try {
          failed.start = drawStart(campaign, index);
        } catch (const std::exception &) {
          failed.start = Viewpoint{}; // no start could be drawn: the status says why
        }
        failed.status = std::string("error: ") + e.what();
        failed.mount = campaignMountError(servo, campaign, index);
        if (campaign.fixtureErrorTranslation > 0 || campaign.fixtureErrorRotation > 0)
          failed.fixtureError = drawFixtureError(campaign, index);
        return failed;
      }
    };
  };
  return runBatch(indices, threads, makeRun, hooks);
}

std::vector<CampaignRow> runCampaignRange(const RunSpec &servo, const CampaignSpec &campaign, int first, int last,
                                          int threads, const std::function<void(int, int)> &progress)
{
  BatchHooks<CampaignRow> hooks;
  hooks.progress = progress;
  return runCampaignRuns(servo, campaign, indexRange(first, last), threads, hooks);
}

std::pair<int, int> shardRange(int runs, int k, int n)
{
  if (n < 1 || k < 1 || k > n)
    throw std::invalid_argument("--shard K/N needs 1 <= K <= N, got " + std::to_string(k) + "/" + std::to_string(n));
  const long long a = static_cast<long long>(runs) * (k - 1) / n, b = static_cast<long long>(runs) * k / n;
  return {static_cast<int>(a), static_cast<int>(b)};
}

} // namespace p2pvs
