// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpThetaUVector.h>

#include <p2pvs/loop/RunSpec.h>
#include <p2pvs/loop/ServoLoop.h>

namespace p2pvs::test
{

/*!
  No policy under the caps takes the tool from its start to its goal faster than this (docs/policies.md): the
  straight line at v_max after a ramp at a_max (and the ramp down), d / v_max + v_max / a_max, for the translation to
  within `tolerance`, and the same for the rotation with w_max and alpha_max; the longer of the two.
*/
inline double timeOptimalBound(const RunSpec &c, double tolerance)
{
  const AccelerationPolicySpec &a = std::get<AccelerationPolicySpec>(c.policy);
  const vpHomogeneousMatrix wMt0 = initialWMt(c), wMt1 = c.wMh * c.desiredCMh.inverse() * c.cMt;
  const double travel = (wMt1.getTranslationVector() - wMt0.getTranslationVector()).frobeniusNorm();
  const double turn = vpThetaUVector((wMt0.inverse() * wMt1).getRotationMatrix()).getTheta();
  const double translation = std::max(0.0, travel - tolerance) / c.vMax + c.vMax / a.aMax;
  const double rotation = turn / c.wMax + c.wMax / a.alphaMax;
  return std::max(translation, rotation);
}

//! When the run's max|e| first stayed under `tolerance` (one of the summary's tolerances), if it did.
inline std::optional<double> convergedAt(const ServoSummary &s, double tolerance)
{
  for (const auto &[tol, t] : s.tConvergedAt)
    if (std::abs(tol - tolerance) < 1e-12)
      return t;
  return std::nullopt;
}

} // namespace p2pvs::test
