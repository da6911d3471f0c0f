// SPDX-License-Identifier: GPL-2.0-or-later
#include "PartHolesCommand.h"
#include "ConfigArgument.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <set>

#include <p2pvs/config/SceneConfig.h>
#include <p2pvs/sim/MeshHoles.h>

namespace p2pvs
{

namespace
{

struct PartHolesOptions {
  std::string config;
  std::string diameter;
};

//! The acceptance of docs/parts.md for a found hole to be the declared one.
constexpr double kCentre = 1e-4, kAxisDeg = 0.2, kDiameter = 5e-5;

void printHole(const PartHole &h)
{
  const vpHomogeneousMatrix &M = h.pMh;
  std::printf("  %-10s at (%9.4f, %9.4f, %9.4f) mm  axis (%8.5f, %8.5f, %8.5f)  D %7.3f mm  depth %7.3f mm  %s"
              "  chamfer %.3f x %.3f mm\n",
              h.name.c_str(), 1e3 * M[0][3], 1e3 * M[1][3], 1e3 * M[2][3], M[0][2], M[1][2], M[2][2], 1e3 * h.diameter,
              1e3 * h.depth, h.through ? "through" : "blind  ", 1e3 * h.chamferWidth, 1e3 * h.chamferDepth);
}

int runPartHoles(const PartHolesOptions &o)
{
  const ConfigNode root = ConfigNode::loadFile(o.config);
  const Scene scene = loadScene(root.childOrEmpty("scene"), vpHomogeneousMatrix());
  if (!scene.part) {
    std::cerr << "error: " << o.config << ": key 'scene.part': expected a part, but it is missing\n";
    return 2;
  }
  const Part &part = *scene.part;
  MeshHoleSearch search;
  if (!o.diameter.empty()) {
    double lo = 0, hi = 0;
    char end = 0;
    if (std::sscanf(o.diameter.c_str(), "%lf,%lf%c", &lo, &hi, &end) != 2 || !(lo >= 0 && hi > lo)) {
      std::cerr << "error: --diameter '" << o.diameter << "': expected MIN,MAX in mm with 0 <= MIN < MAX\n";
      return 2;
    }
    search.minDiameter = 1e-3 * lo;
    search.maxDiameter = 1e-3 * hi;
  } else {
    // Around the declared sizes: half the smallest to twice the largest.
    search.minDiameter = HUGE_VAL;
    search.maxDiameter = 0;
    for (const PartHole &h : part.holes) {
      search.minDiameter = std::min(search.minDiameter, 0.5 * h.diameter);
      search.maxDiameter = std::max(search.maxDiameter, 2.0 * h.diameter);
    }
  }
  const std::vector<MeshHole> found = findMeshHoles(*part.mesh, search);
  std::printf("%s: %zu triangles, %zu vertices\n", part.source.c_str(), part.mesh->triangles.size(),
              part.mesh->vertices.size());
  std::printf("declared (target %s):\n", part.targetHole().name.c_str());
  for (const PartHole &h : part.holes)
    printHole(h);
  std::printf("found in the mesh, diameter %.3f to %.3f mm:\n", 1e3 * search.minDiameter, 1e3 * search.maxDiameter);
  for (const MeshHole &m : found)
    printHole(m.hole);
  std::printf("declared vs found (agree: centre <= %.2f mm, axis <= %.2f deg, diameter <= %.3f mm):\n", 1e3 * kCentre,
              kAxisDeg, 1e3 * kDiameter);
  bool agree = true;
  std::set<long> used;
  for (const HoleMatch &m : matchHoles(part.holes, found)) {
    const PartHole &h = part.holes[m.declared];
    if (m.found < 0) {
      std::printf("  %-10s MISSING: nothing found\n", h.name.c_str());
      agree = false;
      continue;
    }
    const double axisDeg = m.axisError * 180.0 / M_PI;
    const bool ok = m.centreError <= kCentre && axisDeg <= kAxisDeg && std::fabs(m.diameterError) <= kDiameter &&
                    !used.count(m.found);
    used.insert(m.found);
    agree = agree && ok;
    std::printf("  %-10s %-4s centre %.4f mm, axis %.4f deg, diameter %+.4f mm  %s\n", h.name.c_str(),
                found[static_cast<std::size_t>(m.found)].hole.name.c_str(), 1e3 * m.centreError, axisDeg,
                1e3 * m.diameterError, ok ? "ok" : "DIFFERS");
  }
  for (std::size_t j = 0; j < found.size(); ++j)
    if (!used.count(static_cast<long>(j))) {
      std::printf("  %-10s EXTRA: found, not declared\n", found[j].hole.name.c_str());
      agree = false;
    }
  std::printf("%s\n", agree ? "the declared holes are the mesh's" : "the declared holes and the mesh's disagree");
  return agree ? 0 : 1;
}

} // namespace

void addPartHolesCommand(CLI::App &app)
{
  auto opts = std::make_shared<PartHolesOptions>();
  CLI::App *sub = app.add_subcommand("part-holes", "A part's declared holes against the round holes found in its mesh");
  addConfigArgument(sub, opts->config, "A config with scene.part (render, detect, scan or servo)");
  sub->add_option("--diameter", opts->diameter,
                  "MIN,MAX bore diameters to look for (mm; default half the smallest to twice the largest declared)");
  sub->callback([opts]() { throw CLI::RuntimeError(runPartHoles(*opts)); });
}

} // namespace p2pvs
