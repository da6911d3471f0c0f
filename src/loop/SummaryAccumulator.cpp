// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/SummaryAccumulator.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <visp3/core/vpMath.h>

namespace p2pvs
{

namespace
{

// Not hypot: these are twists after a saturation policy (bounded, finite), and this runs every cycle of a campaign.
double norm3(const double *v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

} // namespace

SummaryAccumulator::SummaryAccumulator(const RunSpec &c)
    : m_config(c), m_conv({0.01, 0.001, 1e-4, c.tolerance}, c.startDelay)
{
  m_sum.tolerance = c.tolerance;
  // Rounding, not a tolerance: the policies scale to the caps exactly.
  const double slack = 1 + 1e-9;
  m_capV = c.vMax * slack;
  m_capW = c.wMax * slack;
  const AccelerationPolicySpec *capped = accelerationOf(c);
  const double none = std::numeric_limits<double>::infinity();
  m_capA = capped ? capped->aMax * slack : none;
  m_capAlpha = capped ? capped->alphaMax * slack : none;
}

void SummaryAccumulator::addCycle(double t, double maxAbsTrueError, const double *twist, const double *acc,
                                  const double *measuredTwist)
{
  m_conv.add(t, maxAbsTrueError);
  const double v = norm3(twist), w = norm3(twist + 3), a = norm3(acc), alpha = norm3(acc + 3);
  m_sum.maxVNorm = std::max(m_sum.maxVNorm, v);
  m_sum.maxWNorm = std::max(m_sum.maxWNorm, w);
  m_sum.maxAccNorm = std::max(m_sum.maxAccNorm, a);
  m_sum.maxAngAccNorm = std::max(m_sum.maxAngAccNorm, alpha);
  m_sum.maxMeasuredVNorm = std::max(m_sum.maxMeasuredVNorm, norm3(measuredTwist));
  m_sum.maxMeasuredWNorm = std::max(m_sum.maxMeasuredWNorm, norm3(measuredTwist + 3));
  m_sum.limitViolations += v > m_capV || w > m_capW || a > m_capA || alpha > m_capAlpha;
  m_sum.finalErrorMax = maxAbsTrueError;
  ++m_sum.cycles;
}

ServoSummary SummaryAccumulator::finish(const vpHomogeneousMatrix &wMt, const vpHomogeneousMatrix &wMh)
{
  m_sum.tConvergedAt.clear();
  for (size_t k = 0; k < 3; ++k)
    m_sum.tConvergedAt.push_back({m_conv.tolerances()[k], m_conv.timeToStayUnder(k)});
  m_sum.tConverged = m_conv.timeToStayUnder(3);
  m_sum.converged = m_sum.tConverged.has_value();
  const Alignment a = alignmentError(wMt, wMh, m_config);
  m_sum.finalLateralMm = 1000 * a.lateral;
  m_sum.finalDepthMm = 1000 * a.depth;
  m_sum.finalAxisDeg = vpMath::deg(a.axis);
  m_sum.finalWMt = wMt;
  return m_sum;
}

} // namespace p2pvs
