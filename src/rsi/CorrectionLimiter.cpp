// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/rsi/CorrectionLimiter.h>

#include <algorithm>
#include <cmath>

#include <p2pvs/rsi/RigidTransform.h>

namespace p2pvs::rsi
{
namespace
{

constexpr double kPi = 3.14159265358979323846;
//! Relative margin under the per-cycle limits: far above the writer's rounding (5e-7 mm or degree per value), so
//! the RKorr the controller reads, rounded to six decimals, is still within v_max tau and w_max tau.
constexpr double kLimitMargin = 1e-4;

} // namespace

const char *toString(CorrectionOutcome outcome)
{
  switch (outcome) {
  case CorrectionOutcome::Sent:
    return "sent";
  case CorrectionOutcome::Scaled:
    return "scaled";
  case CorrectionOutcome::NonFinite:
    return "non_finite";
  case CorrectionOutcome::CapReached:
    return "correction_cap";
  }
  return "unknown";
}

bool CorrectionLimiter::valid(const CorrectionLimits &l)
{
  return l.maxTranslationVelocity > 0 && l.maxRotationVelocity > 0 && l.maxCumulativeTranslation > 0 &&
         l.maxCumulativeRotation > 0 &&
         std::isfinite(l.maxTranslationVelocity + l.maxRotationVelocity + l.maxCumulativeTranslation +
                       l.maxCumulativeRotation);
}

LimitedCorrection CorrectionLimiter::next(const double twist[6], double tau)
{
  LimitedCorrection out;
  double v[6];
  bool finite = std::isfinite(tau) && tau > 0;
  for (int i = 0; i < 6; ++i) {
    v[i] = twist[i];
    finite = finite && std::isfinite(v[i]);
  }
  if (!finite) {
    ++m_nonFinite;
    out.outcome = CorrectionOutcome::NonFinite;
    return out;
  }
  // One scale for the whole twist, so its direction is kept.
  const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double nw = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
  const double vLimit = m_limits.maxTranslationVelocity * (1 - kLimitMargin);
  const double wLimit = m_limits.maxRotationVelocity * (1 - kLimitMargin);
  double scale = 1;
  if (nv > vLimit)
    scale = std::min(scale, vLimit / nv);
  if (nw > wLimit)
    scale = std::min(scale, wLimit / nw);
  if (scale < 1) {
    ++m_scaled;
    out.outcome = CorrectionOutcome::Scaled;
    for (double &x : v)
      x *= scale;
  }
  const RigidTransform step = exponentialMap(v, tau);
  const XyzAbc k = step.toXyzAbc();
  const RigidTransform next = m_cumulative * step;
  if (!std::isfinite(k.x + k.y + k.z + k.a + k.b + k.c)) {
    ++m_nonFinite;
    out.outcome = CorrectionOutcome::NonFinite;
    return out;
  }
  if (next.translationNorm() > m_limits.maxCumulativeTranslation * 1000 ||
      next.rotationAngle() > m_limits.maxCumulativeRotation * 180 / kPi) {
    m_capReached = true;
    out.outcome = CorrectionOutcome::CapReached;
    return out;
  }
  m_cumulative = next;
  out.rkorr = k;
  return out;
}

} // namespace p2pvs::rsi
