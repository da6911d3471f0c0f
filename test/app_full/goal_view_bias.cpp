// SPDX-License-Identifier: GPL-2.0-or-later
// Measurement aid (docs/breakmap.md#the-whole-chain-on-machined-metal), not a test: prints the goal view's detection
// bias of each config given, over seeds 1 to 20. P2PVS_GOAL_FRAMES sets the frames per seed (3);
// P2PVS_GOAL_NO_UNFATTEN, P2PVS_GOAL_NO_FLYGATE and P2PVS_GOAL_NO_CHAMFER take those steps from the detector.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "GoalViewBias.h"

int main(int argc, char **argv)
{
  if (argc < 2) {
    std::fprintf(stderr, "usage: goal_view_bias CONFIG.yaml [CONFIG.yaml ...]\n");
    return 2;
  }
  const char *frames = std::getenv("P2PVS_GOAL_FRAMES");
  try {
    for (int i = 1; i < argc; ++i) {
      const p2pvs::test::GoalBias b = p2pvs::test::goalViewBias(argv[i], 20, frames ? std::atoi(frames) : 3);
      std::printf(
          "%s\t%d\tcx %.3f\tcy %.3f\tbias %.3f mm\trms %.3f mm\taxis %.4f deg\tweighted %.3f %.3f mm\taxis mean "
          "(%.4f, %.4f) deg\n",
          argv[i], b.frames, 1e3 * b.cx, 1e3 * b.cy, 1e3 * b.lateral, 1e3 * b.rmsLateral, b.axisDeg, 1e3 * b.wx,
          1e3 * b.wy, b.ax * 180 / M_PI, b.ay * 180 / M_PI);
      std::fflush(stdout);
    }
  } catch (const std::exception &e) {
    std::fprintf(stderr, "goal_view_bias: %s\n", e.what());
    return 2;
  }
  return 0;
}
