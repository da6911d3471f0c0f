// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cstdint>

#include <p2pvs/rsi/RigidTransform.h>
#include <p2pvs/rsi/Telegram.h>

namespace p2pvs::rsi
{

//! The sensor side's own limits on what it sends. SI units: m/s, rad/s, m, rad.
struct CorrectionLimits {
  double maxTranslationVelocity = 0.05;         //!< v_max: each cycle's RKorr translation is at most v_max tau
  double maxRotationVelocity = 0.6981317007977; //!< w_max: each cycle's RKorr rotation is at most w_max tau
  double maxCumulativeTranslation = 0.5;        //!< m, cap on |translation| of the corrections summed since RSI_ON
  double maxCumulativeRotation = 1.5707963268;  //!< rad, cap on the rotation angle of the summed corrections
};

//! What the limiter did with one cycle's twist.
enum class CorrectionOutcome {
  Sent,       //!< within the limits, sent as asked
  Scaled,     //!< over v_max or w_max: the whole twist scaled down (its direction kept)
  NonFinite,  //!< a NaN or an infinity in the twist: zero sent
  CapReached, //!< it would take the cumulative correction past its cap: zero sent
};
const char *toString(CorrectionOutcome outcome);

//! One cycle's RKorr and how it came about.
struct LimitedCorrection {
  XyzAbc rkorr; //!< mm, degrees: the increment to send with #RELATIVE
  CorrectionOutcome outcome = CorrectionOutcome::Sent;
};

/*!
  Turns a tool twist (m/s, rad/s, in the tool frame) into one cycle's `#RELATIVE` RKorr, the displacement
  \f[ \Delta T = \exp\left(\begin{bmatrix} v \\ \omega \end{bmatrix} \tau\right)
      = \mathrm{Trans}(X, Y, Z)\, R_z(A)\, R_y(B)\, R_x(C), \f]
  with the sensor side's safety: a non-finite twist is refused (zero is sent), a twist over v_max or w_max is scaled
  down as a whole (a small margin under the limits keeps the six-decimal RKorr within them), and a step that would
  take the cumulative correction \f$ C_{k+1} = C_k\, \Delta T_k \f$ past its cap is refused, zero sent, and the cap
  reported. The cumulative correction is what this side sent, not what POSCORR let through.
*/
class CorrectionLimiter
{
public:
  explicit CorrectionLimiter(const CorrectionLimits &limits) : m_limits(limits) {}
  //! Whether the limits are positive and finite.
  static bool valid(const CorrectionLimits &limits);

  //! The RKorr for the twist `twist` (vx, vy, vz, wx, wy, wz) held over `tau` seconds.
  LimitedCorrection next(const double twist[6], double tau);
  //! A zero correction (a stop): it leaves the cumulative correction as it is.
  static LimitedCorrection zero() { return {}; }

  const RigidTransform &cumulative() const { return m_cumulative; }
  bool capReached() const { return m_capReached; }
  std::uint64_t nonFinite() const { return m_nonFinite; }
  std::uint64_t scaled() const { return m_scaled; }
  const CorrectionLimits &limits() const { return m_limits; }

private:
  CorrectionLimits m_limits;
  RigidTransform m_cumulative; // mm
  bool m_capReached = false;
  std::uint64_t m_nonFinite = 0, m_scaled = 0;
};

} // namespace p2pvs::rsi
