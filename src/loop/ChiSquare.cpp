// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/ChiSquare.h>

#include <cmath>
#include <limits>
#include <math.h> // lgamma_r (POSIX, reentrant)
#include <stdexcept>

namespace p2pvs
{

namespace
{

//! ln Gamma(a). std::lgamma writes the sign into the global signgam, a data race when campaign threads build their
//! filters at once (TSan saw it); the reentrant form returns the sign instead, and a > 0 here makes it +1.
double logGamma(double a)
{
  int sign = 0;
  return ::lgamma_r(a, &sign);
}

//! P(a, x) by its series e^-x x^a / Gamma(a) sum_n x^n / (a (a+1) ... (a+n)); converges fast for x < a + 1.
double gammaSeries(double a, double x)
{
  double term = 1 / a, sum = term;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16)
      break;
  }
  return sum * std::exp(-x + a * std::log(x) - logGamma(a));
}

//! 1 - P(a, x) by the continued fraction e^-x x^a / Gamma(a) (1 / (x + 1 - a - 1 (1 - a) / (x + 3 - a - ...)))
//! in the modified Lentz form; converges fast for x > a + 1.
double gammaContinuedFraction(double a, double x)
{
  constexpr double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny)
      d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny)
      c = tiny;
    d = 1 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1) < 1e-16)
      break;
  }
  return h * std::exp(-x + a * std::log(x) - logGamma(a));
}

} // namespace

double chiSquareCdf(double x, double dof)
{
  if (!(dof > 0) || std::isnan(x))
    throw std::invalid_argument("chiSquareCdf: needs dof > 0 and a number");
  if (x <= 0)
    return 0;
  if (std::isinf(x))
    return 1;
  const double a = dof / 2, h = x / 2;
  return h < a + 1 ? gammaSeries(a, h) : 1 - gammaContinuedFraction(a, h);
}

double chiSquareQuantile(double probability, double dof)
{
  if (!(probability > 0 && probability < 1) || !(dof > 0))
    throw std::invalid_argument("chiSquareQuantile: needs 0 < probability < 1 and dof > 0");
  double lo = 0, hi = dof + 10 * std::sqrt(2 * dof) + 50;
  while (chiSquareCdf(hi, dof) < probability)
    hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-10 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chiSquareCdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace p2pvs
