// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/sim/DifferentialIk.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

namespace p2pvs
{

namespace
{

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

void addReason(std::string &reasons, const std::string &r)
{
  if (reasons.find(r) != std::string::npos)
    return;
  if (!reasons.empty())
    reasons += "; ";
  reasons += r;
}

bool finite(const vpColVector &v)
{
  for (unsigned int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      return false;
  return true;
}

} // namespace

double brakingSpeed(double distance, double aMax, double tau)
{
  // Moving at v for one more cycle and then braking at aMax covers v tau + v^2 / (2 aMax); solve for v.
  if (!(distance > 0))
    return 0;
  return aMax * (-tau + std::sqrt(tau * tau + 2 * distance / aMax));
}

DiffIkStep differentialIkStep(const vpMatrix &J, const vpColVector &toolTwist, const std::array<double, 6> &q,
                              const std::array<double, 6> &qdotPrev, double tau,
                              const std::array<Kr120Joint, 6> &joints, const Kr120DiffIkParams &params)
{
  DiffIkStep out;
  Vec6 prev, desired = Vec6::Zero();
  for (int i = 0; i < 6; ++i)
    prev[i] = qdotPrev[i];

  const bool valid = toolTwist.size() == 6 && finite(toolTwist) && std::isfinite(tau) && tau > 0 && J.getRows() == 6 &&
                     J.getCols() == 6;
  const double dt = std::isfinite(tau) && tau > 0 ? tau : 0.004; // for braking only
  Mat6 Je = Mat6::Zero();
  Vec6 V = Vec6::Zero();
  if (valid) {
    for (int i = 0; i < 6; ++i) {
      V[i] = toolTwist[i];
      for (int j = 0; j < 6; ++j)
        Je(i, j) = J[i][j];
    }
    if (!Je.allFinite()) {
      addReason(out.reason, "non-finite Jacobian: stopping");
      Je.setZero();
      V.setZero();
    }
  } else {
    addReason(out.reason, "non-finite tool twist or cycle time: stopping");
  }

  Eigen::JacobiSVD<Mat6> svd(Je, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec6 sigma = svd.singularValues();
  out.sigmaMin = sigma[5];
  double lambda2 = 0;
  if (out.sigmaMin < params.singularThreshold) {
    double r = out.sigmaMin / params.singularThreshold;
    lambda2 = params.dampingMax * params.dampingMax * (1 - r * r);
    if (V.squaredNorm() > 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "near singularity (sigma_min %.3g)", out.sigmaMin);
      addReason(out.reason, buf);
    }
  }
  Vec6 Utv = svd.matrixU().transpose() * V;
  for (int k = 0; k < 6; ++k) {
    double denom = sigma[k] * sigma[k] + lambda2;
    if (denom > 0)
      desired += svd.matrixV().col(k) * (sigma[k] / denom * Utv[k]);
  }

  // Speed limits and braking distances to the position limits: one factor for the whole vector.
  std::array<double, 6> vAllow; // braking speed toward the limit each joint is heading for
  double scale = 1;
  for (int i = 0; i < 6; ++i) {
    const Kr120Joint &jt = joints[i];
    double toward = desired[i] >= 0 ? (jt.qMax - params.limitMargin) - q[i] : q[i] - (jt.qMin + params.limitMargin);
    vAllow[i] = std::min(jt.vMax, brakingSpeed(toward, jt.aMax, dt));
    double speed = std::abs(desired[i]);
    if (speed * scale > jt.vMax) {
      scale = jt.vMax / speed;
      addReason(out.reason, "speed limit " + jt.name);
    }
    if (speed * scale > vAllow[i]) {
      scale = vAllow[i] / speed;
      addReason(out.reason, "position limit ahead " + jt.name);
    }
  }
  desired *= scale;

  // Acceleration limits: scale the change of speed as a whole.
  Vec6 delta = desired - prev;
  double alpha = 1;
  for (int i = 0; i < 6; ++i)
    if (std::abs(delta[i]) * alpha > joints[i].aMax * dt)
      alpha = joints[i].aMax * dt / std::abs(delta[i]);
  if (alpha < 1)
    addReason(out.reason, "acceleration limit");
  Vec6 cmd = prev + alpha * delta;

  // Safety net: a joint that would overrun its braking curve brakes alone.
  for (int i = 0; i < 6; ++i) {
    const Kr120Joint &jt = joints[i];
    double toward = cmd[i] >= 0 ? (jt.qMax - params.limitMargin) - q[i] : q[i] - (jt.qMin + params.limitMargin);
    double allowed = std::min(jt.vMax, brakingSpeed(toward, jt.aMax, dt));
    double speed = std::abs(cmd[i]);
    if (speed > allowed) {
      double braked = std::max(allowed, std::abs(prev[i]) - jt.aMax * dt);
      cmd[i] = std::copysign(std::min(speed, braked), cmd[i]);
      addReason(out.reason, "braking " + jt.name + " at its limit");
    }
  }

  for (int i = 0; i < 6; ++i)
    out.qdot[i] = std::isfinite(cmd[i]) ? cmd[i] : 0.0;
  Vec6 executed = Je * cmd;
  double vv = V.squaredNorm();
  out.commandScale = vv > 0 ? executed.dot(V) / vv : (cmd.squaredNorm() == 0 ? 1.0 : 0.0);
  if (!std::isfinite(out.commandScale))
    out.commandScale = 0;
  out.ok = out.reason.empty();
  return out;
}

} // namespace p2pvs
