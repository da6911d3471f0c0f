// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/sim/KinematicRobot.h>

#include <cmath>

#include <visp3/core/vpEigenConversion.h>

namespace p2pvs
{

void composeTwistExponential(Eigen::Matrix3d &R, Eigen::Vector3d &t, const double *twist, double tau)
{
  const Eigen::Vector3d v(twist[0] * tau, twist[1] * tau, twist[2] * tau);
  const Eigen::Vector3d u(twist[3] * tau, twist[4] * tau, twist[5] * tau);
  const double th2 = u.squaredNorm(), th = std::sqrt(th2);
  // sin(th)/th, (1 - cos th)/th^2 and (th - sin th)/th^3; their Taylor series where the quotients lose digits.
  double a, b, c;
  if (th < 1e-4) {
    a = 1 - th2 / 6;
    b = 0.5 - th2 / 24;
    c = 1.0 / 6 - th2 / 120;
  } else {
    a = std::sin(th) / th;
    b = (1 - std::cos(th)) / th2;
    c = (1 - a) / th2;
  }
  Eigen::Matrix3d U;
  U << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  const Eigen::Matrix3d U2 = U * U;
  const Eigen::Matrix3d dR = Eigen::Matrix3d::Identity() + a * U + b * U2;
  const Eigen::Vector3d dt = v + b * (U * v) + c * (U2 * v);
  t += R * dt;
  R = R * dR;
}

KinematicRobot::KinematicRobot(const vpHomogeneousMatrix &wMt0) : m_wMt(wMt0), m_lastTwist(6, 0.0) {}

RobotStepReport KinematicRobot::step(const vpColVector &toolTwist, double tau)
{
  RobotStepReport report;
  bool finite = toolTwist.size() == 6 && std::isfinite(tau) && tau > 0;
  for (unsigned int i = 0; finite && i < 6; ++i)
    finite = std::isfinite(toolTwist[i]);
  if (!finite) {
    // A robot never executes a NaN: it holds still and says why.
    m_lastTwist = vpColVector(6, 0.0);
    return {false, "non-finite tool twist or cycle time", 0.0};
  }
  Eigen::Matrix4d M;
  vp::visp2eigen(m_wMt, M);
  Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  Eigen::Vector3d t = M.topRightCorner<3, 1>();
  composeTwistExponential(R, t, toolTwist.data, tau);
  M.topLeftCorner<3, 3>() = R;
  M.topRightCorner<3, 1>() = t;
  vp::eigen2visp(Eigen::MatrixXd(M), m_wMt);
  m_lastTwist = toolTwist;
  return report;
}

} // namespace p2pvs
