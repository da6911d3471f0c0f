// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <random>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>

namespace p2pvs::test
{

//! A rotation about a uniformly random axis by an angle uniform in [0, maxAngle] (rad).
inline vpRotationMatrix randomRotation(std::mt19937 &rng, double maxAngle)
{
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> a(0.0, maxAngle);
  vpColVector axis(3);
  for (unsigned int i = 0; i < 3; ++i)
    axis[i] = g(rng);
  axis.normalize();
  const double angle = a(rng);
  return vpRotationMatrix(vpThetaUVector(angle * axis[0], angle * axis[1], angle * axis[2]));
}

//! A hole in front of the camera: depth in [zMin, zMax], lateral offsets within +-lateral, tilt up to maxTilt.
inline vpHomogeneousMatrix randomHolePose(std::mt19937 &rng, double zMin, double zMax, double lateral, double maxTilt)
{
  std::uniform_real_distribution<double> z(zMin, zMax), xy(-lateral, lateral);
  return vpHomogeneousMatrix(vpTranslationVector(xy(rng), xy(rng), z(rng)), randomRotation(rng, maxTilt));
}

} // namespace p2pvs::test
