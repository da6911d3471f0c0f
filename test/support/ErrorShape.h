// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <visp3/core/vpColVector.h>

namespace p2pvs::test
{

/*!
  The shape of an error's convergence, component by component: after a component first crosses zero, how far it
  goes beyond (overshoot) and how many times it changes sign again (oscillation). Values within +-deadband count
  as zero, so that noise around the target is not taken for oscillation.
*/
class ErrorShape
{
public:
  explicit ErrorShape(double deadband) : m_deadband(deadband) {}

  void add(const vpColVector &e)
  {
    if (m_lastSign.empty()) {
      m_lastSign.assign(e.size(), 0);
      m_initialSign.assign(e.size(), 0);
      m_changes.assign(e.size(), 0);
      m_crossed.assign(e.size(), false);
    }
    for (unsigned int k = 0; k < e.size(); ++k) {
      const int sign = e[k] > m_deadband ? 1 : (e[k] < -m_deadband ? -1 : 0);
      if (!m_initialSign[k])
        m_initialSign[k] = sign;
      if (sign && m_initialSign[k] && sign != m_initialSign[k])
        m_crossed[k] = true;
      if (m_crossed[k]) {
        m_maxOvershoot = std::max(m_maxOvershoot, std::fabs(e[k]));
        if (sign && m_lastSign[k] && sign != m_lastSign[k])
          m_maxSignChanges = std::max(m_maxSignChanges, ++m_changes[k]);
      }
      if (sign)
        m_lastSign[k] = sign;
    }
  }

  double maxOvershoot() const { return m_maxOvershoot; }  //!< the largest |e_k| after e_k first crossed zero
  int maxSignChanges() const { return m_maxSignChanges; } //!< of any component after it first crossed zero

private:
  double m_deadband;
  std::vector<int> m_lastSign, m_initialSign, m_changes;
  std::vector<bool> m_crossed;
  double m_maxOvershoot = 0;
  int m_maxSignChanges = 0;
};

} // namespace p2pvs::test
