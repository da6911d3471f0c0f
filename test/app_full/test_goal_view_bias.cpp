// SPDX-License-Identifier: GPL-2.0-or-later
// The detector's bias at the servo's goal view, on the frames the loop's sensor makes there (the rendered D435, its
// search window, the known diameter): the mean error of the detected hole over seeded noise draws, against the
// simulator's truth. The servo drives the measured pose to its goal, so a constant error of the detection there is
// the chain's final lateral error (docs/breakmap.md#the-whole-chain-on-machined-metal).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/Rig.h>

namespace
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

GoalBias goalViewBias(const std::string &config, unsigned int seeds, int framesPerSeed)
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

} // namespace

// With no artefact (the matte wall, no chamfer, the camera's default noise) the goal view's frames are unbiased: the
// mean over 40 frames is within the bound for an untilted bore, 0.05 mm, where the frames' own spread
// (about 0.07 mm rms) leaves a standard error of about 0.01 mm.
TEST(GoalViewBias, WithoutArtefactsWithinTheUntiltedBound)
{
  const GoalBias b = goalViewBias("config/insertion_chain.yaml", 20, 3);
  std::printf(
      "  config/insertion_chain.yaml, %d frames: mean (%.3f, %.3f) mm, |mean| %.3f mm, rms %.3f mm, axis %.4f deg\n",
      b.frames, 1e3 * b.cx, 1e3 * b.cy, 1e3 * b.lateral, 1e3 * b.rmsLateral, b.axisDeg);
  ASSERT_GE(b.frames, 38);
  EXPECT_LT(b.lateral, 0.05e-3);
  EXPECT_LT(b.axisDeg, 0.05);
}

// The shipped machined chain's goal view (docs/breakmap.md#the-whole-chain-on-machined-metal): the detector finds
// the hole in the loop's frames there; the bias it prints is what the servo ends with (0.1 mm is the issue's
// acceptance, not met on this preset).
TEST(GoalViewBias, MachinedChamferedMouthIsFoundAtTheGoalView)
{
  const GoalBias b = goalViewBias("config/insertion_chain_machined.yaml", 20, 3);
  std::printf("  config/insertion_chain_machined.yaml, %d frames: mean (%.3f, %.3f) mm, |mean| %.3f mm, rms %.3f mm, "
              "axis %.4f deg\n",
              b.frames, 1e3 * b.cx, 1e3 * b.cy, 1e3 * b.lateral, 1e3 * b.rmsLateral, b.axisDeg);
  ASSERT_GE(b.frames, 38);
  EXPECT_LT(b.axisDeg, 0.05);
}

// Measurement aid (docs/breakmap.md): P2PVS_GOAL_BIAS_CONFIGS="a.yaml b.yaml" prints each config's goal-view bias;
// P2PVS_GOAL_NO_UNFATTEN, P2PVS_GOAL_NO_FLYGATE and P2PVS_GOAL_NO_CHAMFER take the fattening's undoing, the
// flying-pixel gate and the declared chamfer from the detector.
TEST(GoalViewBias, OfTheConfigsGiven)
{
  const char *list = std::getenv("P2PVS_GOAL_BIAS_CONFIGS");
  if (!list)
    GTEST_SKIP() << "no P2PVS_GOAL_BIAS_CONFIGS";
  std::istringstream in(list);
  for (std::string f; in >> f;) {
    const char *frames = std::getenv("P2PVS_GOAL_FRAMES"); // per seed, the first (the whole image's) left out
    const GoalBias b = goalViewBias(f, 20, frames ? std::atoi(frames) : 3);
    std::printf("%s\t%d\tcx %.3f\tcy %.3f\tbias %.3f mm\trms %.3f mm\taxis %.4f deg\tweighted %.3f %.3f mm\taxis mean "
                "(%.4f, %.4f) deg\n",
                f.c_str(), b.frames, 1e3 * b.cx, 1e3 * b.cy, 1e3 * b.lateral, 1e3 * b.rmsLateral, b.axisDeg, 1e3 * b.wx,
                1e3 * b.wy, b.ax * 180 / M_PI, b.ay * 180 / M_PI);
    std::fflush(stdout);
    EXPECT_GE(b.frames, 30) << f;
  }
}
