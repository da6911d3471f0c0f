// SPDX-License-Identifier: GPL-2.0-or-later
// The detector's covariance on the simulator's rendered D435 frames, against the simulator's truth: round the view
// the servo holds at the end, over small moves of it and noise draws, its normalised estimation error squared must
// average near its number of degrees of freedom, as on the analytic scene (test/vision/test_covariance.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>

#include <p2pvs/sim/Material.h>
#include <p2pvs/sim/SimulatedD435.h>
#include <p2pvs/vision/HoleDetector.h>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/Rig.h>

#include "support/Nees.h"

TEST(RenderedNees, NearItsDimensionRoundTheGoalView)
{
  const p2pvs::RunSpec c = p2pvs::loadRunSpecFile("config/paper_experiment_full.yaml");
  const p2pvs::D435CameraSpec &d = *p2pvs::d435Of(c);
  // The servo's last seconds: the camera within a few millimetres and half a degree of its goal.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> shift(-2e-3, 2e-3), turn(-vpMath::rad(0.5), vpMath::rad(0.5));
  p2pvs::test::NeesSums sums;
  for (unsigned int seed = 1; seed <= 60; ++seed) {
    const vpHomogeneousMatrix cMh =
        vpHomogeneousMatrix(shift(rng), shift(rng), shift(rng), turn(rng), turn(rng), turn(rng)) * c.desiredCMh;
    p2pvs::D435Config d435 = d.d435;
    d435.settings.seed = seed;
    p2pvs::D435HoleSensor sensor(c.scene, d435, d.fps, p2pvs::servoDetectorParams(c, d), d.boreCheckEvery);
    if (!sensor.measure(c.wMh * cMh.inverse(), 0.0).found)
      continue;
    sums.add(p2pvs::test::detectionNees(sensor.lastDetection(), cMh));
  }
  ASSERT_GE(sums.frames, 55);
  std::printf("  goal view, %d frames: mean NEES %.2f (dof 5), position %.2f (3), axis %.2f (2)\n", sums.frames,
              sums.all / sums.frames, sums.position / sums.frames, sums.axis / sums.frames);
  // The analytic scene's band: a factor of two either way.
  EXPECT_GT(sums.all / sums.frames, 2.5);
  EXPECT_LT(sums.all / sums.frames, 10.0);
}

namespace
{

//! The camera's pose at fraction s of the straight approach from the start's view to the goal's (position and
//! rotation interpolated), as the hole seen from it.
vpHomogeneousMatrix alongTheApproach(const vpHomogeneousMatrix &start, const vpHomogeneousMatrix &goal, double s)
{
  const vpHomogeneousMatrix hMs = start.inverse(), hMg = goal.inverse();
  const vpHomogeneousMatrix sMg = hMs.inverse() * hMg;
  const vpTranslationVector t = sMg.getTranslationVector();
  const vpThetaUVector tu(sMg.getRotationMatrix());
  const vpHomogeneousMatrix sMc(s * t[0], s * t[1], s * t[2], s * tu[0], s * tu[1], s * tu[2]);
  return (hMs * sMc).inverse();
}

/*!
  The most frames of n whose NEES may lie beyond its 0.95 quantile when the covariance is right: the k with
  P(Binomial(n, 0.05) > k) < 1e-3, the counting rule of the gate's test (test_full_loop_starts.cpp).
*/
int beyondTheQuantileAllowed(int n)
{
  const double p = 0.05;
  double term = std::pow(1 - p, n), below = term; // P(X = 0)
  int k = 0;
  while (1 - below >= 1e-3 && k < n) {
    term *= (n - k) / (k + 1.0) * p / (1 - p);
    below += term;
    ++k;
  }
  return k;
}

struct ApproachNees {
  p2pvs::test::NeesSums sums;
  int beyond = 0; //!< frames beyond the 0.95 quantile of chi-square(5)
  double worst = 0;
  //! The mouth's error along the wall's normal against its variance there (1 dof): where the plane puts it.
  double alongNormal = 0;
  int alongNormalBeyond = 0; //!< frames beyond the 0.95 quantile of chi-square(1)
  int positionBeyond = 0;    //!< frames whose position NEES is beyond the 0.95 quantile of chi-square(3)
};

//! The 0.95 quantiles of chi-square with 1 and 3 degrees of freedom.
constexpr double kNees95Of1 = 3.8415, kNees95Of3 = 7.8147;

//! The mouth's NEES along the detected wall's normal (the hole's axis): (e^T n)^2 / (n^T C n).
double alongTheNormal(const p2pvs::HoleDetection &det, const vpHomogeneousMatrix &cMhTrue)
{
  const vpTranslationVector e = det.cMh.getTranslationVector() - cMhTrue.getTranslationVector();
  double en = 0, var = 0;
  for (unsigned i = 0; i < 3; ++i) {
    en += e[i] * det.cMh[i][2];
    for (unsigned j = 0; j < 3; ++j)
      var += det.cMh[i][2] * det.covariance[i][j] * det.cMh[j][2];
  }
  return en * en / var;
}

//! Which views the approach is made of, and how each is detected.
struct Approach {
  //! Frontal: the camera on the hole's axis, from 1.0 m to 0.4 m, instead of the straight line from the start to
  //! the goal of the config.
  bool frontal = false;
  //! The servo's search window round the true mouth, instead of the whole frame.
  bool window = false;
  //! The bore looked at (the cylinder fitted), as on the servo's first frame and every bore_check_every frames; false:
  //! the wall's normal is the axis and the mouth the circle of the known diameter, as on the servo's other frames.
  bool bore = true;
};

//! Detections at 60 views along the approach of config/paper_experiment_full.yaml (settings the D435's, c its scene
//! and poses), one noise draw each.
ApproachNees approachNees(const p2pvs::RunSpec &c, const p2pvs::D435Settings &settings, bool print, Approach how = {})
{
  const p2pvs::D435CameraSpec &d = *p2pvs::d435Of(c);
  p2pvs::D435CameraSpec spec = d;
  spec.d435.settings = settings; // the detector is told the camera's settings, as the servo's is
  p2pvs::HoleDetectorParams params = p2pvs::servoDetectorParams(c, spec);
  if (std::getenv("P2PVS_NEES_UNTOLD_STEP")) // as before the detector was told the camera's disparity step
    params.noise.disparityStep = 0;
  // The whole frame, as the first frame of a run and `p2pvs detect`; or the servo's window.
  params.searchWindowDiameters = how.window ? d.searchWindow : 0;
  params.fitBoreAxis = how.bore;
  p2pvs::HoleDetector detector(params);
  p2pvs::SimulatedD435 camera(c.scene, d.d435.camera, settings);
  const p2pvs::CameraIntrinsics intr = p2pvs::intrinsicsOf(d.d435.camera);
  p2pvs::D435Capture cap;
  ApproachNees r;
  const int views = 60;
  for (int k = 0; k < views; ++k) {
    const double s = k / (views - 1.0);
    const vpHomogeneousMatrix cMh = how.frontal ? vpHomogeneousMatrix(0, 0, 1.0 - 0.6 * s, 0, 0, 0)
                                                : alongTheApproach(c.initialCMh, c.desiredCMh, s);
    camera.model().reseed(1000u + static_cast<unsigned>(k));
    camera.capture(c.wMh * cMh.inverse(), cap, false);
    if (how.window) {
      p2pvs::HoleDetectorParams p = params;
      p.expectedPosition = vpColVector(cMh.getTranslationVector());
      detector.setParams(p);
    }
    const p2pvs::HoleDetection det = detector.detect(cap.depth.mm, intr);
    if (!det.found)
      continue;
    const p2pvs::test::Nees n = p2pvs::test::detectionNees(det, cMh);
    if (print && std::getenv("P2PVS_PRINT_TILT")) {
      // The error along the view's tilt in the wall (the line of sight's in-plane part) and across it.
      const vpTranslationVector found = det.cMh.getTranslationVector(), e = found - cMh.getTranslationVector();
      const vpColVector wallN{det.cMh[0][2], det.cMh[1][2], det.cMh[2][2]};
      vpColVector sight{found[0], found[1], found[2]};
      sight.normalize();
      vpColVector t = sight - vpColVector::dotProd(sight, wallN) * wallN;
      const double sinTilt = t.frobeniusNorm();
      t.normalize();
      const vpColVector ev{e[0], e[1], e[2]};
      const vpColVector across = vpColVector::crossProd(wallN, t);
      vpMatrix C(3, 3);
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j)
          C[i][j] = det.covariance[i][j];
      const auto sigmaAlong = [&](const vpColVector &a) { return std::sqrt(vpColVector::dotProd(a, C * a)); };
      std::printf(
          "  view %2d: tilt %.1f deg, error along it %+.3f mm (sigma %.3f), across %+.3f mm (sigma %.3f), along "
          "n %+.3f mm\n",
          k, std::asin(std::min(1.0, sinTilt)) * 180 / M_PI, 1e3 * vpColVector::dotProd(ev, t), 1e3 * sigmaAlong(t),
          1e3 * vpColVector::dotProd(ev, across), 1e3 * sigmaAlong(across), 1e3 * vpColVector::dotProd(ev, wallN));
    }
    if (print && std::getenv("P2PVS_PRINT_SIGMA")) {
      // The mouth's error along the wall's normal and in the wall, each beside its standard deviation.
      const vpTranslationVector e = det.cMh.getTranslationVector() - cMh.getTranslationVector();
      const vpColVector wallN{det.cMh[0][2], det.cMh[1][2], det.cMh[2][2]}, ev{e[0], e[1], e[2]};
      vpMatrix C(3, 3);
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j)
          C[i][j] = det.covariance[i][j];
      const double alongN = vpColVector::dotProd(ev, wallN);
      const double sigmaN = std::sqrt(vpColVector::dotProd(wallN, C * wallN));
      const vpColVector inWall = ev - alongN * wallN;
      double trace = C[0][0] + C[1][1] + C[2][2] - sigmaN * sigmaN;
      std::printf("  view %2d: along n %+.3f mm (sigma %.3f), in the wall %.3f mm (sigma %.3f a direction)%s\n", k,
                  1e3 * alongN, 1e3 * sigmaN, 1e3 * inWall.frobeniusNorm(), 1e3 * std::sqrt(std::max(0.0, trace / 2)),
                  det.fromWindow ? ", window" : "");
    }
    if (print)
      std::printf("  view %2d at %.3f m: NEES %7.2f (position %6.2f, axis %6.2f), error %.3f mm; rim %d points, %d on "
                  "the circle (rms %.2f mm), radius %.2f mm, axis from bore %d%s%s\n",
                  k, cMh.getTranslationVector().frobeniusNorm(), n.all, n.position, n.axis,
                  1e3 * (det.cMh.getTranslationVector() - cMh.getTranslationVector()).frobeniusNorm(), det.rimPoints,
                  det.circleInliers, 1e3 * det.circleRms, 1e3 * det.radius, det.axisFromBore,
                  det.boreNote.empty() ? "" : ": ", det.boreNote.c_str());
    r.sums.add(n);
    r.beyond += n.all > p2pvs::kNees95Of5;
    const double alongN = alongTheNormal(det, cMh);
    r.alongNormal += alongN;
    r.alongNormalBeyond += alongN > kNees95Of1;
    r.positionBeyond += n.position > kNees95Of3;
    r.worst = std::max(r.worst, n.all);
  }
  return r;
}

/*!
  The views beyond a 0.95 quantile a row is held to: allowed, or when negative the counting rule
  (beyondTheQuantileAllowed, 9 of 60). Where the covariance now holds, a row is held to issue 24's acceptance, at
  most 5% of its views beyond (3 of 60: the mean count when the covariance is right). The frames are seeded, so this
  is a fixed set's bound, not a probability: a change that moves one more view beyond fails it.
*/
int allowedOf(const ApproachNees &r, int allowed)
{
  return allowed >= 0 ? allowed : beyondTheQuantileAllowed(r.sums.frames);
}

//! The bound, 5% of the views, rounded down.
int fivePercentOf(int frames)
{
  return frames / 20;
}

void expectConsistent(const ApproachNees &r, const char *what, int allowed = -1)
{
  allowed = allowedOf(r, allowed);
  std::printf("  %s, %d whole frames: mean NEES %.2f (dof 5), position %.2f (3), axis %.2f (2); %d beyond the 0.95 "
              "quantile (%d allowed), worst %.1f\n",
              what, r.sums.frames, r.sums.all / r.sums.frames, r.sums.position / r.sums.frames,
              r.sums.axis / r.sums.frames, r.beyond, allowed, r.worst);
  EXPECT_GT(r.sums.all / r.sums.frames, 2.5) << what;
  EXPECT_LT(r.sums.all / r.sums.frames, 7.5) << what;
  EXPECT_LE(r.beyond, allowed) << what;
}

/*!
  Where the axis is the unknown one (the bore looked at and no cylinder found, as in every frontal view here: the
  bore's side is seen at grazing incidence), the axis's covariance is the search cone's and its NEES next to 0; and
  the free circle's grid term (rimSystematicPixels) covers a rim seen all round several times over. What the
  artefacts' terms are about is the mouth along the wall's normal, where the plane puts it: its NEES of 1 dof is
  held to its mean (0.5 to 2) and the views' bound (allowedOf), and the position's of 3 dof to the same bound.
*/
void expectConsistentAlongTheNormal(const ApproachNees &r, const char *what, int allowed = -1)
{
  allowed = allowedOf(r, allowed);
  std::printf("  %s, %d frames: along the normal mean NEES %.2f (dof 1), %d beyond its 0.95 quantile; position %.2f "
              "(3), %d beyond; %d allowed\n",
              what, r.sums.frames, r.alongNormal / r.sums.frames, r.alongNormalBeyond, r.sums.position / r.sums.frames,
              r.positionBeyond, allowed);
  EXPECT_GT(r.alongNormal / r.sums.frames, 0.5) << what;
  EXPECT_LT(r.alongNormal / r.sums.frames, 2.0) << what;
  EXPECT_LE(r.alongNormalBeyond, allowed) << what;
  EXPECT_LE(r.positionBeyond, allowed) << what;
}

//! Which NEES a row is held to.
enum class Held {
  FiveDof,        //!< the 5-dof NEES (expectConsistent)
  AlongTheNormal, //!< the mouth along the wall's normal and the position (expectConsistentAlongTheNormal)
};

//! What one row of the approach tests checks.
struct Row {
  Approach how;
  int minFrames = 57; //!< views that must be detected of 60
  Held held = Held::FiveDof;
  bool fivePercent = true; //!< held to 5% of its views beyond; false: to the counting rule
};

//! One row: the 60 views of c's approach with the camera settings s, detected as row.how says, checked as it says.
void checkRow(const p2pvs::RunSpec &c, const p2pvs::D435Settings &s, const Row &row, const char *what)
{
  const ApproachNees r = approachNees(c, s, std::getenv("P2PVS_PRINT_VIEWS") != nullptr, row.how);
  ASSERT_GE(r.sums.frames, row.minFrames) << what;
  const int allowed = row.fivePercent ? fivePercentOf(r.sums.frames) : -1;
  if (row.held == Held::FiveDof)
    expectConsistent(r, what, allowed);
  else
    expectConsistentAlongTheNormal(r, what, allowed);
}

//! The paper's scene and camera (config/paper_experiment_full.yaml).
p2pvs::RunSpec paperScene()
{
  return p2pvs::loadRunSpecFile("config/paper_experiment_full.yaml");
}

//! The camera's settings of c.
p2pvs::D435Settings cameraOf(const p2pvs::RunSpec &c)
{
  return p2pvs::d435Of(c)->d435.settings;
}

//! The paper's camera with flying pixels (10%) and a 1 px fattening.
p2pvs::D435Settings flyingAndFattening(const p2pvs::RunSpec &c)
{
  p2pvs::D435Settings s = cameraOf(c);
  s.flyingFraction = 0.1;
  s.edgeSmearing = true;
  s.smearRadius = 1;
  return s;
}

//! The break map's camera (config/break_map.yaml): fattening 1 px, flying pixels 10%, the 1/32 px disparity step and
//! Nguyen's incidence term.
p2pvs::D435Settings breakMapCamera(const p2pvs::RunSpec &c)
{
  p2pvs::D435Settings s = flyingAndFattening(c);
  s.disparityStep = 1.0 / 32;
  s.angleNoise = p2pvs::AngleNoise::Nguyen;
  return s;
}

//! The paper's scene with the wall (its face, bore and chamfer) of a finish.
p2pvs::RunSpec withFinish(p2pvs::MaterialPreset finish)
{
  p2pvs::RunSpec c = paperScene();
  c.scene.wall.material = p2pvs::materialPreset(finish);
  return c;
}

//! The paper's scene with a 1 mm chamfer on the hole's mouth.
p2pvs::RunSpec withAChamfer(p2pvs::RunSpec c)
{
  c.scene.holes.at(0).chamfer.width = 0.001;
  return c;
}

constexpr Approach kAlong{}, kFrontal{true, false}, kWindow{false, true}, kWindowKnownDiameter{false, true, false};

} // namespace

// Before the plane's residual tiles and the free circle's radius term: mean 11.3, worst 64, 14 of 60 beyond the
// quantile (docs/detector.md#checked-against-the-truth). No artefact: the counting rule (6 of 60 beyond).
TEST(RenderedNees, AWholeFrameDetectionAlongTheApproachIsConsistent)
{
  const p2pvs::RunSpec c = paperScene();
  checkRow(c, cameraOf(c), Row{kAlong, 57, Held::FiveDof, false}, "approach");
}

TEST(RenderedNees, AlongTheApproachWithFlyingPixelsAndFatteningTheCovarianceGrowsWithTheError)
{
  const p2pvs::RunSpec c = paperScene();
  checkRow(c, flyingAndFattening(c), Row{kAlong}, "approach, flying 10%, fattening 1 px");
}

// The break map's camera (docs/breakmap.md) along the approach.
TEST(RenderedNees, AlongTheApproachWithTheBreakMapsArtefacts)
{
  const p2pvs::RunSpec c = paperScene();
  checkRow(c, breakMapCamera(c), Row{kAlong}, "approach, the break map's artefacts");
}

// The D4's disparity step alone, on a frontal wall: the wall at one depth keeps the two roundings' mean offset
// (docs/detector.md#the-depths-two-roundings). Before the detector was told the step: mean NEES 20 to 100.
TEST(RenderedNees, FrontallyWithTheDisparityStepTheWallsOffsetIsInTheCovariance)
{
  const p2pvs::RunSpec c = paperScene();
  p2pvs::D435Settings s = cameraOf(c);
  s.disparityStep = 1.0 / 32;
  checkRow(c, s, Row{kFrontal, 57, Held::AlongTheNormal}, "frontal, 1.0 to 0.4 m, disparity step 1/32 px");
}

TEST(RenderedNees, FrontallyWithTheBreakMapsArtefacts)
{
  const p2pvs::RunSpec c = paperScene();
  checkRow(c, breakMapCamera(c), Row{kFrontal, 57, Held::AlongTheNormal}, "frontal, the break map's artefacts");
}

TEST(RenderedNees, InTheWindowAlongTheApproachWithTheBreakMapsArtefacts)
{
  const p2pvs::RunSpec c = paperScene();
  checkRow(c, breakMapCamera(c), Row{kWindow}, "window, the break map's artefacts");
}

TEST(RenderedNees, WithAChamferAlongTheApproachWithTheBreakMapsArtefacts)
{
  const p2pvs::RunSpec c = withAChamfer(paperScene());
  checkRow(c, breakMapCamera(c), Row{kAlong}, "1 mm chamfer, the break map's artefacts");
}

// Closed frames: the machined and bead-blasted walls' dropouts closed before the rim is taken (docs/detector.md).
TEST(RenderedNees, OnMachinedMetalAlongTheApproach)
{
  const p2pvs::RunSpec c = withFinish(p2pvs::MaterialPreset::Machined);
  checkRow(c, cameraOf(c), Row{kAlong, 50}, "machined, approach");
}

TEST(RenderedNees, OnMachinedMetalFrontally)
{
  const p2pvs::RunSpec c = withFinish(p2pvs::MaterialPreset::Machined);
  checkRow(c, cameraOf(c), Row{kFrontal, 50, Held::AlongTheNormal}, "machined, frontal");
}

// The wall's wrong depths lie 2 to 10 mm behind it, 0.5 to 2.6 sigma at 1 m: before the pull's unseen part
// (kWallPullUnseen, docs/detector.md#a-mirroring-walls-inliers) 5 of 60 views were beyond along the normal, all on
// the far side, and the row was held to the counting rule (9).
TEST(RenderedNees, OnBeadBlastedMetalFrontally)
{
  const p2pvs::RunSpec c = withFinish(p2pvs::MaterialPreset::BeadBlasted);
  checkRow(c, cameraOf(c), Row{kFrontal, 50, Held::AlongTheNormal}, "bead-blasted, frontal");
}

// The whole chain's camera and wall (config/insertion_chain_machined.yaml): machined, a 1 mm chamfer, the break map's
// artefacts.
TEST(RenderedNees, OnMachinedMetalWithAChamferAndTheBreakMapsArtefacts)
{
  const p2pvs::RunSpec c = withAChamfer(withFinish(p2pvs::MaterialPreset::Machined));
  checkRow(c, breakMapCamera(c), Row{kAlong, 50}, "machined, 1 mm chamfer, the break map's artefacts");
}

// The servo's frames between two looks at the bore: the wall's normal and the circle of the known diameter, in the
// window, with the break map's artefacts.
TEST(RenderedNees, WithTheKnownDiameterInTheWindowAlongTheApproachWithTheBreakMapsArtefacts)
{
  const p2pvs::RunSpec c = paperScene();
  checkRow(c, breakMapCamera(c), Row{kWindowKnownDiameter}, "window, known diameter, the break map's artefacts");
}
