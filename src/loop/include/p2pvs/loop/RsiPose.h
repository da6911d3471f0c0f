// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/rsi/RigidTransform.h>

namespace p2pvs
{

/*!
  \file RsiPose.h
  Poses between the loop (ViSP, metres) and the RSI link (plain arithmetic, millimetres, KUKA's degrees).
*/

//! A ViSP pose (m) as the RSI room's transform (mm).
rsi::RigidTransform toRsi(const vpHomogeneousMatrix &M);
//! The RSI room's transform (mm) as a ViSP pose (m).
vpHomogeneousMatrix fromRsi(const rsi::RigidTransform &T);
//! A KUKA pose (mm, degrees, R = Rz(A) Ry(B) Rx(C)) as a ViSP pose (m).
vpHomogeneousMatrix fromRsi(const rsi::XyzAbc &p);

/*!
  The constant tool twist (m/s, rad/s, in the moving frame) that goes from `from` to `to` in `dt` seconds:
  \f$ \exp(\xi\, dt) = \mathrm{from}^{-1}\, \mathrm{to} \f$ (ViSP's vpExponentialMap::inverse).
*/
vpColVector twistBetween(const vpHomogeneousMatrix &from, const vpHomogeneousMatrix &to, double dt);

} // namespace p2pvs
