// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/features/vpBetaSaturation.h>

#include <cmath>
#include <sstream>

#include <visp3/core/vpException.h>

namespace
{

void requirePositive(double value, const char *name)
{
  if (!std::isfinite(value) || value <= 0) {
    std::ostringstream os;
    os << "vpBetaSaturation: " << name << " must be finite and positive, got " << value;
    throw vpException(vpException::badValue, os.str());
  }
}

// Scales the 3-vector starting at `first` by `gain` and brings its norm down to `cap`; returns whether it capped.
bool scaleAndCap(double *v, unsigned int first, double gain, double cap)
{
  for (unsigned int i = first; i < first + 3; ++i)
    v[i] *= gain;
  // hypot, not sqrt of a sum of squares: a huge but finite input must not overflow to Inf and lose its direction.
  const double norm = std::hypot(v[first], v[first + 1], v[first + 2]);
  if (norm <= cap)
    return false;
  const double k = cap / norm;
  for (unsigned int i = first; i < first + 3; ++i)
    v[i] *= k;
  return true;
}

} // namespace

vpBetaSaturation::vpBetaSaturation(double tau, double v_max, double w_max, double beta_p, double beta_r)
    : m_tau(tau), m_vMax(v_max), m_wMax(w_max), m_betaP(beta_p), m_betaR(beta_r)
{
  requirePositive(tau, "tau");
  requirePositive(v_max, "v_max");
  requirePositive(w_max, "w_max");
  requirePositive(beta_p, "beta_p");
  requirePositive(beta_r, "beta_r");
}

p2pvs::SaturationResult vpBetaSaturation::apply(const vpColVector &raw)
{
  return applyThroughArrays(raw, "vpBetaSaturation");
}

p2pvs::SaturationFlags vpBetaSaturation::applyTo(const double *raw, double *correction)
{
  p2pvs::SaturationFlags f;
  f.rejected = anyNonFinite(raw);
  for (unsigned int i = 0; i < 6; ++i)
    correction[i] = f.rejected ? 0.0 : raw[i];
  if (f.rejected)
    return f;
  f.translationCapped = scaleAndCap(correction, 0, m_betaP, m_vMax * m_tau);
  f.rotationCapped = scaleAndCap(correction, 3, m_betaR, m_wMax * m_tau);
  return f;
}
