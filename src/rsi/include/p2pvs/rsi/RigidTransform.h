// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <array>

#include <p2pvs/rsi/Telegram.h>

namespace p2pvs::rsi
{

/*!
  A rigid transform in plain arithmetic (mm), for the controller side, which knows no ViSP:
  \f[ T = \begin{pmatrix} R & t \\ 0 & 1 \end{pmatrix} \f]
  with KUKA's angles \f$ R = R_z(A)\, R_y(B)\, R_x(C) \f$.
*/
struct RigidTransform {
  std::array<std::array<double, 3>, 3> r{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> t{0, 0, 0}; //!< mm

  static RigidTransform fromXyzAbc(const XyzAbc &p);
  //! (X, Y, Z, A, B, C) with B in [-90, 90] degrees, A and C in (-180, 180].
  XyzAbc toXyzAbc() const;
  RigidTransform operator*(const RigidTransform &o) const;
  RigidTransform inverse() const;
  //! The rotation's angle, degrees in [0, 180].
  double rotationAngle() const;
  //! The same rotation axis with its angle brought down to `maxDegrees` when it is larger.
  RigidTransform withRotationAngleAtMost(double maxDegrees) const;
  double translationNorm() const;
};

/*!
  The displacement of a constant twist (m/s, rad/s) over `dt` s, in mm: ViSP's vpExponentialMap::direct in plain
  arithmetic (no allocation), so the RSI thread can compute it every cycle.
  \f[ R = \exp([\omega dt]_\times), \qquad t = \left(I + \frac{1-\cos\theta}{\theta^2}[\theta u]_\times
      + \frac{\theta - \sin\theta}{\theta^3}[\theta u]_\times^2\right) v\, dt, \quad \theta u = \omega dt \f]
*/
RigidTransform exponentialMap(const double twist[6], double dt);

} // namespace p2pvs::rsi
