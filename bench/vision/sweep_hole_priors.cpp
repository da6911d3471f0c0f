// SPDX-License-Identifier: GPL-2.0-or-later
// The right hole on rendered D435 frames (docs/detector.md#the-right-hole): every hole of a part in turn as the
// target, seen from views drawn at 0.35 to 0.6 m within +-20 deg, with the part believed off its true pose by a drawn
// fraction of the target's nearest-neighbour distance (in a drawn direction of the face) and the detector told that
// much as the fixture's tolerance. Each frame is judged against the renderer's truth: right (and within the targets
// of docs/targets.md, 1 mm and 0.5 deg), wrong (another hole returned), ambiguous, not in gate, not found.
//
//   sweep_hole_priors [--part flange|plate | --config PART.yaml] [--frames N] [--min-fraction f] [--max-fraction f]
//                     [--seed s] [--bound actual|max] [--window k] [--csv file] [--overlay DIR]
//                     [--bore-min-points n] [--mouth-axis on|off] [--offset l]
//
// --part: the analytic stand-ins on the renderer's wall (test/vision/support/PartLayouts.h); --config: a part from CAD
// with its declared holes (a render config with scene.part, e.g. config/parts/flange.yaml). --window: the detector's
// search window (HoleDetectorParams::searchWindowDiameters, centred on the target's prediction; 0, the default: the
// whole frame). --bore-min-points: HoleDetectorParams::boreMinPoints (the bore's cylinder is fitted on at least
// that many points, half of them on its side; default the detector's). --mouth-axis: HoleDetectorParams::
// mouthProfileAxis (default on, the detector's; off: a tilted bore without its cylinder keeps the wall's normal, as
// before). A part with one hole (the bosses) has no neighbour: its fraction is of 10 mm. --offset: the camera's
// distance from the hole's axis before it turns (m, 0 by default: the mouth seen along its axis); the chain's camera,
// 0.15 m off the tool's axis, sees the target's mouth at its goal from 0.15 m off the axis.
//
// Prints one line per target and the totals; --csv writes one row per frame; --overlay writes, for each target, its
// first frame and its first frame of each other verdict as depth panels with the openings and the priors drawn
// (DIR/PART_TARGET_VERDICT.png).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <string>

#include <p2pvs/config/SceneConfig.h>
#include <p2pvs/loop/PartPriors.h>
#include <p2pvs/sim/SimulatedD435.h>
#include <p2pvs/vision/HoleDetector.h>

#include <opencv2/imgcodecs.hpp>

#include "video/DepthPanel.h"
#include "video/HoleOverlay.h"

#include "support/RenderedPart.h"
#include "support/RenderedWall.h"
#include "support/SyntheticDepth.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

[[noreturn]] void usage(const char *why)
{
  std::fprintf(
      stderr,
      "sweep_hole_priors: %s\nusage: sweep_hole_priors [--part flange|plate | --config PART.yaml] [--frames N] "
      "[--min-fraction f] [--max-fraction f] [--seed s] [--bound actual|max] [--window k] [--csv file] "
      "[--overlay DIR] [--bore-min-points n] [--mouth-axis on|off] [--offset l]\n",
      why);
  std::exit(2);
}

struct Counts {
  int frames = 0, right = 0, withinTargets = 0, wrong = 0, ambiguous = 0, notInGate = 0, notFound = 0;
  int axisWithin2 = 0; //!< right, with the axis within 2 deg (the bore-fitted axis of the boss, docs/parts.md)
  double worstCentreMm = 0, worstAxisDeg = 0;
  void add(const Counts &o)
  {
    frames += o.frames;
    right += o.right;
    withinTargets += o.withinTargets;
    axisWithin2 += o.axisWithin2;
    wrong += o.wrong;
    ambiguous += o.ambiguous;
    notInGate += o.notInGate;
    notFound += o.notFound;
    worstCentreMm = std::max(worstCentreMm, o.worstCentreMm);
    worstAxisDeg = std::max(worstAxisDeg, o.worstAxisDeg);
  }
};

void print(const char *what, const Counts &c)
{
  std::printf("%-10s %5d frames: right %5d (within 1 mm and 0.5 deg %5d; axis within 2 deg %5d), wrong %d, ambiguous "
              "%4d, not in gate %4d, not found %4d; worst right %.2f mm %.3f deg\n",
              what, c.frames, c.right, c.withinTargets, c.axisWithin2, c.wrong, c.ambiguous, c.notInGate, c.notFound,
              c.worstCentreMm, c.worstAxisDeg);
}

} // namespace

int main(int argc, char **argv)
{
  std::string part = "flange", csvPath, bound = "actual", overlayDir, config;
  double window = 0, offset = 0;
  int boreMinPoints = HoleDetectorParams{}.boreMinPoints;
  int frames = 100;
  bool mouthAxis = HoleDetectorParams{}.mouthProfileAxis;
  double minFraction = 0, maxFraction = 0.4;
  unsigned seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      usage(("missing the value of " + a).c_str());
    const char *v = argv[++i];
    if (a == "--part")
      part = v;
    else if (a == "--frames")
      frames = std::atoi(v);
    else if (a == "--min-fraction")
      minFraction = std::atof(v);
    else if (a == "--max-fraction")
      maxFraction = std::atof(v);
    else if (a == "--seed")
      seed = static_cast<unsigned>(std::atoi(v));
    else if (a == "--bound")
      bound = v;
    else if (a == "--csv")
      csvPath = v;
    else if (a == "--overlay")
      overlayDir = v;
    else if (a == "--config")
      config = v;
    else if (a == "--window")
      window = std::atof(v);
    else if (a == "--bore-min-points")
      boreMinPoints = std::atoi(v);
    else if (a == "--mouth-axis") {
      const std::string on = v;
      if (on != "on" && on != "off")
        usage("--mouth-axis must be on or off");
      mouthAxis = on == "on";
    } else if (a == "--offset")
      offset = std::atof(v);
    else
      usage(("unknown option " + a).c_str());
  }
  if (part != "flange" && part != "plate")
    usage("--part must be flange or plate");
  if (bound != "actual" && bound != "max")
    usage("--bound must be actual or max");
  if (frames < 1 || !(minFraction >= 0) || !(maxFraction >= minFraction))
    usage("--frames >= 1 and 0 <= --min-fraction <= --max-fraction");
  // The part: its scene, its declared holes (true world poses) and the source the priors are built from.
  Scene scene;
  std::vector<LayoutHole> layout;
  std::optional<PartPriorSource> source; // a part from CAD: its declared hole frames (a tilted bore's too)
  vpHomogeneousMatrix wMp;
  if (config.empty()) {
    layout = part == "flange" ? flangeLayout() : plateLayout();
    scene = renderedLayout(layout);
    wMp = scene.wall.wMs;
  } else {
    try {
      scene = loadRenderConfigFile(config).scene;
    } catch (const std::exception &e) {
      usage(e.what());
    }
    if (!scene.part)
      usage("--config: the config has no scene.part");
    wMp = scene.part->wMp;
    for (const PartHole &h : scene.part->holes)
      layout.push_back({h.pMh[0][3], h.pMh[1][3], h.diameter, h.name});
    source = partPriorSource(scene, scene.part->wMh(scene.part->target), FixtureSpec{});
    part = std::filesystem::path(config).stem().string();
  }
  if (!(window >= 0))
    usage("--window >= 0");
  const std::vector<vpHomogeneousMatrix> holes = declaredHolePoses(scene);
  D435Settings settings;
  settings.seed = seed;
  SimulatedD435 camera(scene, d435Camera(), settings);
  const CameraIntrinsics K = detectorIntrinsics(d435Camera());
  std::FILE *csv = csvPath.empty() ? nullptr : std::fopen(csvPath.c_str(), "w");
  if (!csvPath.empty() && !csv)
    usage(("cannot write " + csvPath).c_str());
  if (csv)
    std::fprintf(csv, "part,target,frame,d,theta_deg,phi_deg,fraction,verdict,centre_mm,axis_deg,reason,bore_fitted,"
                      "axis_from_bore,bore_note,axis_from_mouth\n");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> distance(0.35, 0.6), angle(-20, 20), turn(-M_PI, M_PI),
      fraction(minFraction, maxFraction);
  HoleDetector detector;
  Counts total;
  double ms = 0;
  for (std::size_t target = 0; target < layout.size(); ++target) {
    // A part of one hole (the bosses) has no neighbour: its fraction is of kLoneHoleScale.
    constexpr double kLoneHoleScale = 0.01;
    const double D = layout.size() > 1 ? nearestNeighbour(layout, target) : kLoneHoleScale;
    Counts c;
    int k = 0;
    std::map<std::string, bool> drawn; // the verdicts of this target already written as overlays
    while (k < frames) {
      const double d = distance(rng), theta = angle(rng), phi = angle(rng), f = fraction(rng), a = turn(rng);
      const vpHomogeneousMatrix hMc = scanPose(d, offset, theta, phi);
      SyntheticHole probe; // the target's mouth in its own frame, for the in-view check
      probe.radius = 0.5 * layout[target].diameter;
      if (!holeInView(probe, hMc, K))
        continue;
      ++k;
      const vpHomogeneousMatrix wMc = holes[target] * hMc;
      const vpHomogeneousMatrix error(f * D * std::cos(a), f * D * std::sin(a), 0, 0, 0, 0);
      HoleDetectorParams params;
      params.searchWindowDiameters = window;
      params.boreMinPoints = boreMinPoints;
      params.mouthProfileAxis = mouthAxis;
      const double told = (bound == "max" ? maxFraction : f) * D;
      if (source) {
        // The loop's own priors (PartPriors.cpp): each declared hole's frame, its axis tilted or not.
        PartPriorSource s = *source;
        s.target = target;
        s.believedWMp = wMp * error;
        s.toleranceTranslation = told;
        params.priors = holePriorsAt(s, wMc);
      } else {
        params.priors = layoutPriors(layout, target, wMp, error, wMc, told, 0);
      }
      detector.setParams(params);
      const D435Capture shot = camera.capture(wMc, false);
      const HoleDetection det = detector.detect(shot.depth.mm, K);
      ms += det.ms;
      ++c.frames;
      std::string verdict;
      double centreMm = 0, axisDeg = 0;
      if (det.found) {
        const bool right = nearestDeclaredHole(scene, (wMc * det.cMh).getTranslationVector()) == target;
        poseErrors(det.cMh, wMc.inverse() * holes[target], centreMm, axisDeg);
        centreMm *= 1000;
        verdict = right ? "right" : "wrong";
        if (right) {
          ++c.right;
          c.withinTargets += centreMm <= 1.0 && axisDeg <= 0.5;
          c.axisWithin2 += axisDeg <= 2.0;
          c.worstCentreMm = std::max(c.worstCentreMm, centreMm);
          c.worstAxisDeg = std::max(c.worstAxisDeg, axisDeg);
        } else {
          ++c.wrong;
        }
      } else if (det.failure == HoleDetectionFailure::Ambiguous) {
        verdict = "ambiguous";
        ++c.ambiguous;
      } else if (det.failure == HoleDetectionFailure::NotInGate) {
        verdict = "not_in_gate";
        ++c.notInGate;
      } else {
        verdict = "not_found";
        ++c.notFound;
      }
      if (!overlayDir.empty() && !drawn[verdict]) {
        drawn[verdict] = true;
        cv::Mat panel(static_cast<int>(shot.depth.height), static_cast<int>(shot.depth.width), CV_8UC3);
        DepthPainter painter(0.6 * d, 1.6 * d);
        painter.paint(shot.depth, panel);
        drawHoleOverlay(panel, det, *params.priors, K, 1.0);
        std::string name = layout[target].name;
        for (char &ch : name)
          if (ch == ' ')
            ch = '_';
        const std::string file = overlayDir + "/" + part + "_" + name + "_" + verdict + ".png";
        if (!cv::imwrite(file, panel))
          usage(("cannot write " + file).c_str());
      }
      if (csv) {
        std::string reason = det.reason;
        std::string note = det.boreNote;
        for (std::string *text : {&reason, &note})
          for (char &ch : *text)
            if (ch == ',' || ch == '"')
              ch = ';';
        std::fprintf(csv, "%s,%zu,%d,%.4f,%.2f,%.2f,%.3f,%s,%.4f,%.4f,%s,%d,%d,%s,%d\n", part.c_str(), target, k, d,
                     theta, phi, f, verdict.c_str(), centreMm, axisDeg, reason.c_str(), int(det.boreFitted),
                     int(det.axisFromBore), note.c_str(), int(det.axisFromMouth));
      }
    }
    print(layout[target].name.c_str(), c);
    total.add(c);
  }
  print("total", total);
  std::printf("detection %.1f ms a frame on average\n", ms / std::max(1, total.frames));
  if (csv)
    std::fclose(csv);
  return 0;
}
