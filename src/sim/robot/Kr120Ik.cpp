// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/sim/Kr120Ik.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Dense>
#include <visp3/core/vpThetaUVector.h>

namespace p2pvs
{

namespace
{

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Tool-frame error (translation, theta-u) that takes the current tool frame onto the target.
Vec6 poseError(const vpHomogeneousMatrix &wMt, const vpHomogeneousMatrix &wMtStar)
{
  vpHomogeneousMatrix tMtStar = wMt.inverse() * wMtStar;
  vpThetaUVector tu(tMtStar.getRotationMatrix());
  Vec6 e;
  for (int i = 0; i < 3; ++i) {
    e[i] = tMtStar[i][3];
    e[i + 3] = tu[i];
  }
  return e;
}

JointVector clampToLimits(const Kr120Params &p, JointVector q)
{
  for (int i = 0; i < 6; ++i)
    q[i] = std::clamp(q[i], p.joints[i].qMin + p.diffIk.limitMargin, p.joints[i].qMax - p.diffIk.limitMargin);
  return q;
}

struct Attempt {
  bool converged = false;
  JointVector q{};
  Vec6 error = Vec6::Zero();
  int iterations = 0;
};

Attempt levenbergMarquardt(const Kr120Model &model, const vpHomogeneousMatrix &wMtStar, JointVector q)
{
  const Kr120IkParams &ik = model.params().ik;
  Attempt a;
  q = clampToLimits(model.params(), q);
  Vec6 e = poseError(model.wMt(q), wMtStar);
  double mu = 1e-3;
  for (a.iterations = 0; a.iterations < ik.maxIterations; ++a.iterations) {
    if (e.head<3>().norm() < ik.positionTolerance && e.tail<3>().norm() < ik.angleTolerance) {
      a.converged = true;
      break;
    }
    vpMatrix Jv = model.toolJacobian(q);
    Mat6 J;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        J(i, j) = Jv[i][j];
    const Mat6 JtJ = J.transpose() * J;
    const Vec6 g = J.transpose() * e;
    bool improved = false;
    // Raise the damping until a step reduces the error; near convergence mu shrinks and the steps become Gauss-Newton.
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Vec6 dq = (JtJ + mu * Mat6::Identity()).ldlt().solve(g);
      JointVector qn = q;
      for (int i = 0; i < 6; ++i)
        qn[i] += dq[i];
      qn = clampToLimits(model.params(), qn);
      Vec6 en = poseError(model.wMt(qn), wMtStar);
      if (en.allFinite() && en.squaredNorm() < e.squaredNorm()) {
        q = qn;
        e = en;
        mu = std::max(mu / 3, 1e-12);
        improved = true;
      } else {
        mu *= 4;
      }
    }
    if (!improved)
      break; // a local minimum or a joint limit in the way
  }
  a.q = q;
  a.error = e;
  return a;
}

double jointDistance(const JointVector &a, const JointVector &b)
{
  double d = 0;
  for (int i = 0; i < 6; ++i)
    d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}

// Reach test on the KR120's structure: the wrist centre must lie within upper arm + forearm of the shoulder (A2),
// which circles the A1 axis at the A2 offset.
bool outsideWorkspace(const Kr120Model &model, const vpHomogeneousMatrix &wMtStar, std::string &why)
{
  const Kr120Params &p = model.params();
  vpHomogeneousMatrix l6Mt = p.l6Mflange * p.flangeMf * model.fMt();
  vpHomogeneousMatrix bM6 = p.wMb.inverse() * wMtStar * l6Mt.inverse();
  const double x = bM6[0][3], y = bM6[1][3], z = bM6[2][3];
  const double shoulderR = std::hypot(p.joints[1].origin[0], p.joints[1].origin[1]);
  const double shoulderZ = p.joints[0].origin[2] + p.joints[1].origin[2];
  const auto norm3 = [](const std::array<double, 3> &v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  const double reach = norm3(p.joints[2].origin) + norm3(p.joints[3].origin);
  const double d = std::hypot(std::hypot(x, y) - shoulderR, z - shoulderZ);
  if (d <= reach)
    return false;
  char buf[160];
  std::snprintf(buf, sizeof buf, "target outside the workspace: wrist centre %.3f m from the shoulder, reach %.3f m", d,
                reach);
  why = buf;
  return true;
}

} // namespace

Kr120IkResult solveIk(const Kr120Model &model, const vpHomogeneousMatrix &wMx, Kr120Frame frame,
                      const JointVector &seed)
{
  const Kr120Params &p = model.params();
  vpHomogeneousMatrix wMtStar = wMx;
  if (frame == Kr120Frame::flange)
    wMtStar = wMx * model.fMt();
  else if (frame == Kr120Frame::camera)
    wMtStar = wMx * p.fMc.inverse() * model.fMt();

  Kr120IkResult result;
  result.q = clampToLimits(p, seed);
  if (outsideWorkspace(model, wMtStar, result.reason))
    return result;

  std::mt19937 rng(20240601u); // fixed: the same target always gives the same answer
  Attempt best;
  bool haveBest = false;
  double bestResidual = INFINITY;
  for (int start = 0; start <= p.ik.restarts; ++start) {
    JointVector q0 = seed;
    if (start > 0)
      for (int i = 0; i < 6; ++i)
        q0[i] = std::uniform_real_distribution<double>(p.joints[i].qMin, p.joints[i].qMax)(rng);
    Attempt a = levenbergMarquardt(model, wMtStar, q0);
    result.iterations += a.iterations;
    if (a.converged && (!best.converged || jointDistance(a.q, seed) < jointDistance(best.q, seed))) {
      best = a;
      haveBest = true;
    } else if (!best.converged && a.error.norm() < bestResidual) {
      bestResidual = a.error.norm();
      best = a;
      haveBest = true;
    }
    if (best.converged && start == 0)
      break; // the seed's own branch is the one wanted
  }
  if (haveBest) {
    result.q = best.q;
    result.positionError = best.error.head<3>().norm();
    result.angleError = best.error.tail<3>().norm();
  }
  result.ok = best.converged;
  if (!result.ok) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "no IK solution within the joint limits (best: %.3g m, %.3g deg off)",
                  result.positionError, result.angleError * 180 / M_PI);
    result.reason = buf;
  }
  return result;
}

} // namespace p2pvs
