// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/vision/HoleDetection.h>

namespace p2pvs::test
{

//! The normalised estimation error squared of one detection against the truth, whole and by block.
struct Nees {
  double all = 0;      //!< 5 degrees of freedom: the mouth (3) and the axis (2)
  double position = 0; //!< 3
  double axis = 0;     //!< 2
};

/*!
  The error e = (c - c_true, B^T (z - z_true)) with B an orthonormal basis orthogonal to the detected axis z (the
  axis's two degrees of freedom), against the detection's covariance restricted to the same coordinates:
  NEES = e^T Sigma^-1 e, chi-square with as many degrees of freedom as e has when the covariance is right.
*/
inline Nees detectionNees(const HoleDetection &d, const vpHomogeneousMatrix &cMhTrue)
{
  Eigen::Matrix<double, 6, 6> S;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      S(r, c) = d.covariance[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  const Eigen::Vector3d z(d.cMh[0][2], d.cMh[1][2], d.cMh[2][2]), zTrue(cMhTrue[0][2], cMhTrue[1][2], cMhTrue[2][2]);
  Eigen::Vector3d b1 = Eigen::Vector3d::UnitX() - z.x() * z;
  b1.normalize();
  const Eigen::Vector3d b2 = z.cross(b1);
  Eigen::Matrix<double, 6, 5> T = Eigen::Matrix<double, 6, 5>::Zero();
  T.topLeftCorner<3, 3>().setIdentity();
  T.block<3, 1>(3, 3) = b1;
  T.block<3, 1>(3, 4) = b2;
  const Eigen::Matrix<double, 5, 5> P = T.transpose() * S * T;
  Eigen::Matrix<double, 5, 1> e;
  for (int r = 0; r < 3; ++r)
    e(r) = d.cMh[static_cast<unsigned>(r)][3] - cMhTrue[static_cast<unsigned>(r)][3];
  e(3) = b1.dot(z - zTrue);
  e(4) = b2.dot(z - zTrue);
  Nees n;
  n.all = e.dot(P.ldlt().solve(e));
  n.position = e.head<3>().dot(P.topLeftCorner<3, 3>().ldlt().solve(e.head<3>()));
  n.axis = e.tail<2>().dot(P.bottomRightCorner<2, 2>().ldlt().solve(e.tail<2>()));
  return n;
}

//! Sums of Nees over frames, for their means.
struct NeesSums {
  int frames = 0;
  double all = 0, position = 0, axis = 0;
  void add(const Nees &n)
  {
    ++frames;
    all += n.all;
    position += n.position;
    axis += n.axis;
  }
};

} // namespace p2pvs::test
