// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/RsiPose.h>

#include <visp3/core/vpExponentialMap.h>

namespace p2pvs
{

rsi::RigidTransform toRsi(const vpHomogeneousMatrix &M)
{
  rsi::RigidTransform T;
  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 3; ++j)
      T.r[i][j] = M[i][j];
    T.t[i] = 1000 * M[i][3];
  }
  return T;
}

vpHomogeneousMatrix fromRsi(const rsi::RigidTransform &T)
{
  vpHomogeneousMatrix M;
  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 3; ++j)
      M[i][j] = T.r[i][j];
    M[i][3] = T.t[i] / 1000;
  }
  return M;
}

vpHomogeneousMatrix fromRsi(const rsi::XyzAbc &p)
{
  return fromRsi(rsi::RigidTransform::fromXyzAbc(p));
}

vpColVector twistBetween(const vpHomogeneousMatrix &from, const vpHomogeneousMatrix &to, double dt)
{
  return vpExponentialMap::inverse(from.inverse() * to, dt);
}

} // namespace p2pvs
