// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cmath>

namespace p2pvs
{

/*!
  Which video frames a control cycle at simulated time t samples and which may be written, so that the video runs
  at `fps` of simulated time whatever tau. Frame k shows the state at k/fps and lasts [k/fps, (k+1)/fps); it is
  written once the run has reached the middle of that interval, so a run of T seconds gives round(T fps) frames:
  the video lasts T within half a frame, and a run that ends early gives a shorter video, not a longer one.
*/
class FrameSchedule
{
public:
  explicit FrameSchedule(double fps) : m_fps(fps) {}

  //! Index of the last frame whose time is at or before t (-1 before the first).
  long lastDue(double t) const { return static_cast<long>(std::floor(t * m_fps + kEps)); }
  //! Index of the last frame that a run reaching t may write.
  long lastWritable(double t) const { return static_cast<long>(std::floor(t * m_fps - 0.5 + kEps)); }
  double fps() const { return m_fps; }

private:
  static constexpr double kEps = 1e-6; // frame times that fall on a cycle are due at that cycle, despite rounding
  double m_fps;
};

} // namespace p2pvs
