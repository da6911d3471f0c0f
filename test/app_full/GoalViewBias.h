// SPDX-License-Identifier: GPL-2.0-or-later
// The detector's bias at the servo's goal view, on the frames the loop's sensor makes there (the rendered D435, its
// search window, the known diameter): the mean error of the detected hole over seeded noise draws, against the
// simulator's truth (docs/breakmap.md#the-whole-chain-on-machined-metal). Shared by test_goal_view_bias and the
// goal_view_bias measurement aid.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/Rig.h>

namespace p2pvs::test
{

struct GoalBias {
  int frames = 0;
  double cx = 0, cy = 0; //!< mean error of the hole's origin, camera frame x and y (m)
  double lateral = 0;    //!< |mean| of the same, m
  double rmsLateral = 0; //!< rms of the per-frame lateral error, m
  double axisDeg = 0;    //!< mean axis error, deg
  double ax = 0, ay = 0; //!< mean of the detected axis's x and y components, camera frame (rad)
  double wx = 0, wy = 0; //!< the same mean weighted by the detections' information in x, y (m), as the filter weighs
};

/*!
  The mean error of the loop sensor's detections at config's goal view (desiredCMh) over seeds 1..seeds, framesPerSeed
  frames each (the whole image's first left out), against the simulator's truth. P2PVS_GOAL_NO_UNFATTEN,
  P2PVS_GOAL_NO_FLYGATE and P2PVS_GOAL_NO_CHAMFER take the fattening's undoing, the flying-pixel gate and the declared
  chamfer from the detector (for goal_view_bias, the measurement aid of docs/breakmap.md).
*/
inline GoalBias goalViewBias(const std::string &config, unsigned int seeds, int framesPerSeed)
{
  const p2pvs::RunSpec c = p2pvs::loadRunSpecFile(config);
  const p2pvs::D435CameraSpec &d = *p2pvs::d435Of(c);
  const vpHomogeneousMatrix wMc = c.wMh * c.desiredCMh.inverse();
  GoalBias b;
  double sx = 0, sy = 0, s2 = 0, sa = 0;
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  Eigen::Vector2d infoE = Eigen::Vector2d::Zero();
  for (unsigned int seed = 1; seed <= seeds; ++seed) {
    p2pvs::D435Config d435 = d.d435;
    d435.settings.seed = seed;
    p2pvs::HoleDetectorParams params = p2pvs::servoDetectorParams(c, d);
    if (std::getenv("P2PVS_GOAL_NO_UNFATTEN"))
      params.fattening.radiusPixels = 0;
    if (std::getenv("P2PVS_GOAL_NO_FLYGATE"))
      params.flyingPixels = false;
    if (std::getenv("P2PVS_GOAL_NO_CHAMFER"))
      params.chamferWidth = 0;
    p2pvs::D435HoleSensor sensor(c.scene, d435, d.fps, params, d.boreCheckEvery);
    sensor.setRefineWholeFrame(true); // as the rig does for the fused filter
    for (int k = 0; k < framesPerSeed; ++k) {
      const p2pvs::HoleMeasurement m = sensor.measure(wMc, k / d.fps);
      // The first frame is the whole image's, the loop's later frames the window's; of a longer run, its second half.
      if (!m.found || k == 0 || (framesPerSeed > 3 && k < framesPerSeed / 2))
        continue;
      const vpTranslationVector e = m.cMh.getTranslationVector() - c.desiredCMh.getTranslationVector();
      const Eigen::Matrix2d S{{m.covariance[0][0], m.covariance[0][1]}, {m.covariance[1][0], m.covariance[1][1]}};
      const Eigen::Matrix2d W = S.inverse();
      info += W;
      infoE += W * Eigen::Vector2d(e[0], e[1]);
      b.ax += m.cMh[0][2];
      b.ay += m.cMh[1][2];
      sx += e[0];
      sy += e[1];
      s2 += e[0] * e[0] + e[1] * e[1];
      double cosAxis = 0;
      for (unsigned int i = 0; i < 3; ++i)
        cosAxis += m.cMh[i][2] * c.desiredCMh[i][2];
      sa += std::acos(std::min(1.0, cosAxis));
      ++b.frames;
    }
  }
  if (b.frames > 0) {
    b.ax /= b.frames;
    b.ay /= b.frames;
    b.cx = sx / b.frames;
    b.cy = sy / b.frames;
    b.lateral = std::hypot(b.cx, b.cy);
    b.rmsLateral = std::sqrt(s2 / b.frames);
    b.axisDeg = sa / b.frames * 180 / M_PI;
    const Eigen::Vector2d w = info.ldlt().solve(infoE);
    b.wx = w.x();
    b.wy = w.y();
  }
  return b;
}

} // namespace p2pvs::test
