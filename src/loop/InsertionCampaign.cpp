// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/InsertionCampaign.h>

#include <cmath>
#include <stdexcept>

#include <visp3/core/vpMath.h>

#include <p2pvs/loop/ParallelFor.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/Viewpoint.h>

namespace p2pvs
{

RunSpec insertionCaseSpec(const RunSpec &base, const InsertionCase &k, double standOff)
{
  if (!base.insertion)
    throw std::invalid_argument("insertion campaign: the config has no insertion section");
  if (!(k.clearance > 0 && k.clearance < 1))
    throw std::invalid_argument("insertion campaign: a clearance ratio in (0, 1)");
  RunSpec c = base;
  c.robot = KinematicSpec{};
  c.camera = IdealCameraSpec{};
  InsertionSpec &s = *c.insertion;
  s.strategy = k.strategy;
  s.approach = InsertionApproach::servo;
  s.physics.tool.diameter = s.physics.bore.diameter * (1 - k.clearance);
  s.physics.tool.tipRadius = std::min(s.physics.tool.tipRadius, 0.5 * s.physics.tool.diameter);
  if (k.chamfer >= 0) {
    s.physics.bore.chamferWidth = k.chamfer;
    s.physics.bore.chamferDepth = k.chamfer;
  }
  if (k.speed > 0)
    s.insertSpeed = std::min(k.speed, c.vMax);
  // The goal at the stand-off: the desired pose keeps its lateral layout, only its distance changes.
  const vpHomogeneousMatrix tMhGoal = c.cMt.inverse() * c.desiredCMh;
  vpHomogeneousMatrix tMh = tMhGoal;
  tMh[2][3] = standOff;
  c.desiredCMh = c.cMt * tMh;
  // Off the axis along the hole's x, tilted about the tool's y through its tip.
  vpHomogeneousMatrix shift, tilt;
  shift.buildFrom(k.lateral, 0, 0, 0, 0, 0);
  tilt.buildFrom(0, 0, 0, 0, k.tilt, 0);
  const vpHomogeneousMatrix wMt0 = c.wMh * shift * tMh.inverse() * tilt;
  c.initialCMh = (wMt0 * c.cMt.inverse()).inverse() * c.wMh;
  return c;
}

InsertionSummary runInsertionCase(const RunSpec &base, const InsertionCase &k, double standOff)
{
  const RunSpec c = insertionCaseSpec(base, k, standOff);
  Rig rig = makeRig(c);
  InsertionPhase phase(c, *rig.robot, *rig.sensor, rig.believedWMt);
  // The servo believes it has converged: its last measurement is the goal itself.
  return phase.run(0, c.desiredCMh, 0.0);
}

std::vector<InsertionSummary> runInsertionCases(const RunSpec &base, const std::vector<InsertionCase> &cases,
                                                int threads, const std::function<void(int, int)> &progress)
{
  std::vector<InsertionSummary> out(cases.size());
  auto makeWorker = [&]() {
    return [&](int i) {
      try {
        out[i] = runInsertionCase(base, cases[i]);
      } catch (const std::exception &e) {
        out[i].strategy = strategyName(cases[i].strategy);
        out[i].stopReason = std::string("error: ") + e.what();
      }
    };
  };
  parallelFor(static_cast<int>(cases.size()), threads, makeWorker, progress);
  return out;
}

std::vector<ChainRun> runChainCampaign(const RunSpec &spec, const CampaignSpec &campaign, int first, int last,
                                       int threads, const std::function<void(int, int)> &progress)
{
  const int total = std::max(0, last - first);
  std::vector<ChainRun> rows(total);
  auto makeWorker = [&]() {
    return [&](int k) {
      ChainRun &r = rows[k];
      r.servo.index = first + k;
      r.servo.seed = campaign.seed + static_cast<unsigned int>(first + k);
      r.servo.start = drawStart(campaign, first + k);
      try {
        RunSpec c = spec;
        c.seed = r.servo.seed;
        c.initialCMh = holePoseFromViewpoint(r.servo.start);
        Rig rig = makeRig(c);
        const RunWithInsertion run = runServoAndInsertion(c, *rig.robot, *rig.sensor, rig.believedWMt);
        r.servo.status = run.servo.status;
        r.servo.converged = run.servo.converged;
        r.servo.tConverged = run.servo.tConverged;
        r.servo.finalErrorMax = run.servo.finalErrorMax;
        r.servo.limitViolations = static_cast<int>(run.servo.limitViolations);
        if (run.insertion)
          r.insertion = *run.insertion;
      } catch (const std::exception &e) {
        r.servo.status = std::string("error: ") + e.what();
      }
    };
  };
  parallelFor(total, threads, makeWorker, progress);
  return rows;
}

} // namespace p2pvs
