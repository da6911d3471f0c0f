// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <array>
#include <string>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>

#include <p2pvs/sim/Kr120Params.h>

namespace p2pvs
{

//! What one differential-IK step decided for one control cycle.
struct DiffIkStep {
  std::array<double, 6> qdot{}; //!< joint speed reference for the cycle (rad/s)
  double commandScale = 1;      //!< projection of the executed tool twist on the commanded one, over its norm^2
  double sigmaMin = 0;          //!< smallest singular value of the tool Jacobian
  bool ok = true;               //!< false when anything below changed the command
  std::string reason;           //!< why, e.g. "near singularity; speed limit A4"
};

/*!
  One damped-least-squares step from a tool twist (tool frame, ViSP order) to joint speeds for a cycle tau,
  within the joints' speed, acceleration and position limits.

  - Damping grows as the smallest singular value of J drops below the threshold (Maciejewski-Klein law),
    so speeds stay bounded through singularities.
  - Speed limits and the braking distances to the position limits scale the whole joint-speed vector, so the
    tool keeps its direction while it slows down.
  - The change from the previous speed is scaled as a whole to meet the acceleration limits (from rest this
    is again a uniform scaling of the correction).
  - Last, as a safety net only, a joint whose braking distance to its limit is used up is braked alone, as hard
    as its acceleration limit allows; the report says so.

  A non-finite twist or cycle time brings every joint to rest at its acceleration limit.
*/
DiffIkStep differentialIkStep(const vpMatrix &J, const vpColVector &toolTwist, const std::array<double, 6> &q,
                              const std::array<double, 6> &qdotPrev, double tau,
                              const std::array<Kr120Joint, 6> &joints, const Kr120DiffIkParams &params);

//! Largest speed (>= 0) a joint may have toward a limit at distance d (rad) so that it can still stop in time.
double brakingSpeed(double distance, double aMax, double tau);

} // namespace p2pvs
