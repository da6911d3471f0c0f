// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/features/SaturationPolicy.h>

#include <cmath>
#include <sstream>

#include <visp3/core/vpException.h>

namespace p2pvs
{

bool SaturationPolicy::anyNonFinite(const double *raw)
{
  for (unsigned int i = 0; i < 6; ++i)
    if (!std::isfinite(raw[i]))
      return true;
  return false;
}

SaturationResult SaturationPolicy::applyThroughArrays(const vpColVector &raw, const char *policy)
{
  if (raw.size() != 6) {
    std::ostringstream os;
    os << policy << ": the raw correction must be a 6-vector (translation, rotation), got size " << raw.size();
    throw vpException(vpException::dimensionError, os.str());
  }
  SaturationResult r;
  r.correction.resize(6);
  const SaturationFlags f = applyTo(raw.data, r.correction.data);
  r.rejected = f.rejected;
  r.translationCapped = f.translationCapped;
  r.rotationCapped = f.rotationCapped;
  return r;
}

} // namespace p2pvs
