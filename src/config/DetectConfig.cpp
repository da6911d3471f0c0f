// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/config/DetectConfig.h>
#include <p2pvs/config/FixtureConfig.h>

#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/KukaPose.h>

namespace p2pvs
{

HoleDetectorParams loadDetectorParams(const ConfigNode &d, double defaultDiameter)
{
  HoleDetectorParams p;
  p.expectedDiameter = d.getDouble("expected_diameter", defaultDiameter, Bounds::positive(), "m");
  p.diameterTolerance = d.getDouble("diameter_tolerance", p.diameterTolerance, Bounds::range(0.01, 0.9));
  if (d.has("expected_position")) {
    const std::vector<double> e = d.getVector("expected_position", 3, std::nullopt, "[x, y, z] in the camera frame, m");
    p.expectedPosition = vpColVector{e[0], e[1], e[2]};
  }
  p.fitBoreAxis = d.getBool("fit_bore_axis", p.fitBoreAxis);
  p.chamferWidth = d.getDouble("chamfer_width", p.chamferWidth, Bounds::nonNegative(), "m, radial (0: none)");
  // A recorded frame's matcher step (the D4's 1/32 px), for the covariance (docs/detector.md#the-depths-two-roundings).
  p.noise.disparityStep = d.getDouble("disparity_step", p.noise.disparityStep, Bounds::range(0, 0.5), "px (0: none)");
  d.finish();
  return p;
}

DetectConfig loadDetectConfigFile(const std::string &path, std::optional<unsigned int> seedOverride)
{
  const ConfigNode root = ConfigNode::loadFile(path);
  DetectConfig c;
  c.render.file = root.file();
  const unsigned int seed =
      seedOverride ? *seedOverride : static_cast<unsigned int>(root.getInt("seed", 1, Bounds::nonNegative()));
  const ConfigNode poses = root.childOrEmpty("poses");
  c.render.wMh = poseFromKuka(poses.getVector("wMh", 6, std::vector<double>{0, 0, 0, 0, 0, 0}, "[x, y, z, a, b, c]"));
  c.render.scene = loadScene(root.childOrEmpty("scene"), c.render.wMh);
  c.render.wMh = runHolePose(c.render.scene, poses, c.render.wMh);
  const ConfigNode::Mode camera = root.mode("camera", "d435", {"d435", "ideal"});
  if (camera.type == "d435" && camera.options) {
    const D435CameraSpec servo; // the servo's keys, read for their type only: one frame here
    camera.options->getInt("fps", servo.fps, Bounds::positive());
    // The servo's search window: one frame here, with no earlier one to predict the hole from.
    camera.options->getDouble("search_window", servo.searchWindow, Bounds::nonNegative());
    camera.options->getInt("bore_check_every", servo.boreCheckEvery, Bounds::positive()); // every fit here
    c.render.d435 = loadD435(*camera.options, seed);
  } else
    c.render.d435 = loadD435(ConfigNode::loadString("{}", root.file()), seed);
  c.detector = loadDetectorParams(root.childOrEmpty("detector"),
                                  servoHole(c.render.scene) ? servoHole(c.render.scene)->diameter : 0.05);
  // What the rendered camera declares, as the servo's detector is told (detectorParamsFor); a `detector:
  // disparity_step` of the config's own stays.
  const double disparityStep = c.detector.noise.disparityStep;
  c.detector = declaredBy(c.render.d435, c.detector);
  if (root.childOrEmpty("detector").has("disparity_step"))
    c.detector.noise.disparityStep = disparityStep;
  c.fixture = readFixture(root);
  // No root.finish(): the servo's keys belong to the servo.
  return c;
}

} // namespace p2pvs
