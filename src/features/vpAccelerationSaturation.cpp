// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/features/vpAccelerationSaturation.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <visp3/core/vpException.h>

namespace
{

void requirePositive(double value, const char *name)
{
  if (!std::isfinite(value) || value <= 0) {
    std::ostringstream os;
    os << "vpAccelerationSaturation: " << name << " must be finite and positive, got " << value;
    throw vpException(vpException::badValue, os.str());
  }
}

} // namespace

vpAccelerationSaturation::vpAccelerationSaturation(double tau, double v_max, double w_max, double a_max,
                                                   double alpha_max, double gain_t, double gain_r)
    : m_tau(tau), m_t{v_max, a_max, gain_t}, m_r{w_max, alpha_max, gain_r}, m_twist(6, 0.0)
{
  requirePositive(tau, "tau");
  requirePositive(v_max, "v_max");
  requirePositive(w_max, "w_max");
  requirePositive(a_max, "a_max");
  requirePositive(alpha_max, "alpha_max");
  requirePositive(gain_t, "gain_t");
  requirePositive(gain_r, "gain_r");
  if (gain_t * tau > 1 || gain_r * tau > 1)
    throw vpException(vpException::badValue, "vpAccelerationSaturation: the gains K must satisfy K tau <= 1");
}

p2pvs::SaturationResult vpAccelerationSaturation::brake()
{
  p2pvs::SaturationResult r;
  const double none[6] = {0, 0, 0, 0, 0, 0};
  r.translationCapped = stepPart(none, 0, m_t, 0.0, true);
  r.rotationCapped = stepPart(none, 3, m_r, 0.0, true);
  r.correction = m_twist * m_tau;
  return r;
}

void vpAccelerationSaturation::reset()
{
  m_twist = vpColVector(6, 0.0);
}

double vpAccelerationSaturation::brakingSpeed(double d, double a, double K, double vCap)
{
  const double knee = a / (K * K);
  const double b = d <= knee ? K * d : std::sqrt(2 * a * (d - 0.5 * knee));
  return std::min(vCap, b);
}

double vpAccelerationSaturation::gain(const double *raw, unsigned int first, const Part &p)
{
  const double d = std::hypot(raw[first], raw[first + 1], raw[first + 2]);
  // Zero distance puts no constraint on the common gain: its braking speed over distance tends to K.
  return d > 0 ? brakingSpeed(d, p.aMax, p.gain, p.vMax) / d : p.gain;
}

bool vpAccelerationSaturation::stepPart(const double *raw, unsigned int first, const Part &p, double lambda,
                                        bool brakeToRest)
{
  double delta[3];
  for (unsigned int i = 0; i < 3; ++i)
    delta[i] = (brakeToRest ? 0.0 : lambda * raw[first + i]) - m_twist[first + i];
  const double change = std::hypot(delta[0], delta[1], delta[2]);
  const double maxChange = p.aMax * m_tau;
  const double k = change > maxChange ? maxChange / change : 1.0;
  for (unsigned int i = 0; i < 3; ++i)
    m_twist[first + i] += k * delta[i];
  return k < 1.0;
}

p2pvs::SaturationResult vpAccelerationSaturation::apply(const vpColVector &raw)
{
  return applyThroughArrays(raw, "vpAccelerationSaturation");
}

p2pvs::SaturationFlags vpAccelerationSaturation::applyTo(const double *raw, double *correction)
{
  p2pvs::SaturationFlags f;
  f.rejected = anyNonFinite(raw);
  // One gain for both parts, the smaller of the two: the twist stays along -L^+ e, so the error falls along the
  // Gauss-Newton direction as with the beta policy, and each part keeps under its own speed and braking law.
  const double lambda = f.rejected ? 0.0 : std::min(gain(raw, 0, m_t), gain(raw, 3, m_r));
  f.translationCapped = stepPart(raw, 0, m_t, lambda, f.rejected);
  f.rotationCapped = stepPart(raw, 3, m_r, lambda, f.rejected);
  for (unsigned int i = 0; i < 6; ++i)
    correction[i] = m_twist[i] * m_tau;
  return f;
}
