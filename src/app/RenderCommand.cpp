// SPDX-License-Identifier: GPL-2.0-or-later
#include "RenderCommand.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include <p2pvs/sim/DepthIo.h>
#include <p2pvs/sim/SimulatedD435.h>

#include <p2pvs/loop/KukaPose.h>

#include "CameraPoseArgument.h"
#include "ConfigArgument.h"
#include <p2pvs/config/SceneConfig.h>

namespace p2pvs
{

namespace
{

struct RenderOptions {
  std::string config;
  std::string cameraPose;
  std::string out;
};

int runRenderCommand(const RenderOptions &o)
{
  const RenderConfig config = loadRenderConfigFile(o.config);
  const std::optional<vpHomogeneousMatrix> pose = cameraPoseArgument(o.cameraPose);
  if (!pose)
    return 2;
  const vpHomogeneousMatrix cMh = *pose;
  const vpHomogeneousMatrix wMc = config.wMh * cMh.inverse();
  std::filesystem::create_directories(o.out);
  SimulatedD435 camera(config.scene, config.d435.camera, config.d435.settings);
  const D435Capture shot = camera.capture(wMc);
  const std::filesystem::path dir(o.out);
  writeDepthPng((dir / "depth.png").string(), shot.depth);
  writeColourPng((dir / "colour.png").string(), shot.ideal);
  writeDepthPreviewPng((dir / "depth_preview.png").string(), shot.depth);
  writeCloudPcd((dir / "cloud.pcd").string(), toPointCloud(shot.depth, config.d435.camera));

  size_t valid = 0;
  for (std::uint16_t d : shot.depth.mm)
    valid += d > 0;
  const CameraModel &cam = config.d435.camera;
  std::cout << "rendered " << cam.width << "x" << cam.height << " with " << camera.renderer().glRenderer() << "\n"
            << "  valid depth " << valid << " of " << shot.depth.mm.size() << " pixels\n";
  // Where the hole's mouth centre should appear, and what the sensor says there.
  const double x = cMh[0][3], y = cMh[1][3], z = cMh[2][3];
  if (z > 0) {
    const double u = cam.intrinsics.get_px() * x / z + cam.intrinsics.get_u0();
    const double v = cam.intrinsics.get_py() * y / z + cam.intrinsics.get_v0();
    std::cout << "  hole mouth centre at pixel (" << u << ", " << v << "), " << z << " m ahead";
    if (u >= -0.5 && v >= -0.5 && u < cam.width - 0.5 && v < cam.height - 0.5)
      std::cout << "; depth there " << shot.depth.at(std::lround(u), std::lround(v)) << " mm";
    std::cout << "\n";
  }
  std::cout << "wrote " << o.out << "/depth.png, colour.png, depth_preview.png, cloud.pcd\n";
  return 0;
}

} // namespace

void addRenderCommand(CLI::App &app)
{
  auto opts = std::make_shared<RenderOptions>();
  CLI::App *sub = app.add_subcommand("render", "Render one simulated D435 frame of a scene (see config/scene.yaml)");
  addConfigArgument(sub, opts->config, "Scene and camera config (YAML), e.g. config/scene.yaml");
  sub->add_option("--camera-pose", opts->cameraPose,
                  "The hole seen from the camera, cMh = x,y,z,a,b,c (m, deg; R = Rz(a) Ry(b) Rx(c))")
      ->required();
  sub->add_option("--out", opts->out, "Output folder for depth.png, colour.png, depth_preview.png, cloud.pcd")
      ->required();
  sub->callback([opts]() { throw CLI::RuntimeError(runRenderCommand(*opts)); });
}

} // namespace p2pvs
