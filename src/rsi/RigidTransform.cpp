// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/rsi/RigidTransform.h>

#include <algorithm>
#include <cmath>

namespace p2pvs::rsi
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
} // namespace

RigidTransform RigidTransform::fromXyzAbc(const XyzAbc &p)
{
  const double ca = std::cos(p.a * kDeg), sa = std::sin(p.a * kDeg);
  const double cb = std::cos(p.b * kDeg), sb = std::sin(p.b * kDeg);
  const double cc = std::cos(p.c * kDeg), sc = std::sin(p.c * kDeg);
  RigidTransform T;
  // Rz(a) Ry(b) Rx(c), multiplied out.
  T.r = {{{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc},
          {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc},
          {-sb, cb * sc, cb * cc}}};
  T.t = {p.x, p.y, p.z};
  return T;
}

XyzAbc RigidTransform::toXyzAbc() const
{
  XyzAbc p;
  p.x = t[0];
  p.y = t[1];
  p.z = t[2];
  const double cb = std::hypot(r[0][0], r[1][0]);
  p.b = std::atan2(-r[2][0], cb) / kDeg;
  if (cb > 1e-9) {
    p.a = std::atan2(r[1][0], r[0][0]) / kDeg;
    p.c = std::atan2(r[2][1], r[2][2]) / kDeg;
  } else { // B = +-90: only A - C (or A + C) is defined; put it all in A
    p.a = std::atan2(-r[0][1], r[1][1]) / kDeg;
    p.c = 0;
  }
  return p;
}

RigidTransform RigidTransform::operator*(const RigidTransform &o) const
{
  RigidTransform T;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      T.r[i][j] = r[i][0] * o.r[0][j] + r[i][1] * o.r[1][j] + r[i][2] * o.r[2][j];
    T.t[i] = r[i][0] * o.t[0] + r[i][1] * o.t[1] + r[i][2] * o.t[2] + t[i];
  }
  return T;
}

RigidTransform RigidTransform::inverse() const
{
  RigidTransform T;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      T.r[i][j] = r[j][i];
  for (int i = 0; i < 3; ++i)
    T.t[i] = -(T.r[i][0] * t[0] + T.r[i][1] * t[1] + T.r[i][2] * t[2]);
  return T;
}

double RigidTransform::rotationAngle() const
{
  // atan2 of sine and cosine: acos of the trace alone loses half the digits near zero.
  const double x = r[2][1] - r[1][2], y = r[0][2] - r[2][0], z = r[1][0] - r[0][1];
  const double s = std::sqrt(x * x + y * y + z * z) / 2, c = (r[0][0] + r[1][1] + r[2][2] - 1) / 2;
  return std::atan2(s, c) / kDeg;
}

RigidTransform RigidTransform::withRotationAngleAtMost(double maxDegrees) const
{
  const double angle = rotationAngle();
  if (angle <= maxDegrees)
    return *this;
  // The axis from the skew part; near 180 degrees from the diagonal.
  double ax = r[2][1] - r[1][2], ay = r[0][2] - r[2][0], az = r[1][0] - r[0][1];
  double n = std::sqrt(ax * ax + ay * ay + az * az);
  if (n < 1e-9) {
    ax = std::sqrt(std::max(0.0, (r[0][0] + 1) / 2));
    ay = std::sqrt(std::max(0.0, (r[1][1] + 1) / 2));
    az = std::sqrt(std::max(0.0, (r[2][2] + 1) / 2));
    if (r[0][1] < 0)
      ay = -ay;
    if (r[0][2] < 0)
      az = -az;
    n = std::sqrt(ax * ax + ay * ay + az * az);
  }
  ax /= n;
  ay /= n;
  az /= n;
  const double th = std::max(0.0, maxDegrees) * kDeg, c = std::cos(th), s = std::sin(th), v = 1 - c;
  RigidTransform T = *this;
  T.r = {{{c + ax * ax * v, ax * ay * v - az * s, ax * az * v + ay * s},
          {ay * ax * v + az * s, c + ay * ay * v, ay * az * v - ax * s},
          {az * ax * v - ay * s, az * ay * v + ax * s, c + az * az * v}}};
  return T;
}

double RigidTransform::translationNorm() const
{
  return std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
}

RigidTransform exponentialMap(const double twist[6], double dt)
{
  const double u[3] = {twist[3] * dt, twist[4] * dt, twist[5] * dt};
  const double v[3] = {twist[0] * dt, twist[1] * dt, twist[2] * dt};
  const double th2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], th = std::sqrt(th2);
  // sin(th)/th, (1-cos th)/th^2, (th-sin th)/th^3, by their series below 1e-4 rad
  double s, c, m;
  if (th < 1e-4) {
    s = 1 - th2 / 6;
    c = 0.5 - th2 / 24;
    m = 1.0 / 6 - th2 / 120;
  } else {
    s = std::sin(th) / th;
    c = (1 - std::cos(th)) / th2;
    m = (th - std::sin(th)) / (th2 * th);
  }
  RigidTransform T;
  const double K[3][3] = {{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double uu = u[i] * u[j];
      // R = cos th I + sin th/th K + (1-cos th)/th^2 u u^T ; V = s I + c K + m u u^T
      const double id = i == j ? 1.0 : 0.0;
      T.r[i][j] = (1 - c * th2) * id + s * K[i][j] + c * uu;
      const double V = s * id + c * K[i][j] + m * uu;
      T.t[i] += V * v[j] * 1000; // mm
    }
  return T;
}

} // namespace p2pvs::rsi
