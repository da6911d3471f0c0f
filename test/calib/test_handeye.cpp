// SPDX-License-Identifier: GPL-2.0-or-later
// The solver on corner lists of a simulated cell (support/SyntheticCell.h): accuracy against the known mount,
// the bootstrap's honesty over seeds, the degenerate pose sets and an outlier found by its index.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include <p2pvs/calib/CalibrationError.h>
#include <p2pvs/calib/HandEye.h>
#include <p2pvs/calib/ViewPose.h>

#include "support/SyntheticCell.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

struct PoseSet {
  std::vector<vpHomogeneousMatrix> cMo, rMe, cMoTrue;
  std::vector<int> indices;
  std::vector<PoseNoise> noise;
};

//! cMo estimated from noisy corners (as a real image gives them) and the exact rMe of each view.
PoseSet poseSet(const SyntheticCell &cell, const std::vector<vpHomogeneousMatrix> &oMc, double sigma, std::mt19937 &rng)
{
  PoseSet s;
  for (size_t i = 0; i < oMc.size(); ++i) {
    const vpHomogeneousMatrix cMo = oMc[i].inverse();
    const ViewPose p = estimateViewPose(observe(cell, cMo, sigma, rng), cell.cam);
    EXPECT_TRUE(p.ok) << "view " << i << ": " << p.message;
    s.cMo.push_back(p.cMo);
    s.noise.push_back({p.translationSdMm, p.rotationSdDeg});
    s.cMoTrue.push_back(cMo);
    s.rMe.push_back(cell.rMo * oMc[i] * cell.eMc.inverse());
    s.indices.push_back(static_cast<int>(i) + 1);
  }
  return s;
}

std::string errorName(const std::function<void()> &f)
{
  try {
    f();
  } catch (const CalibrationError &e) {
    return e.name();
  }
  return "";
}

} // namespace

TEST(HandEye, ExactCornersGiveTheMountExactly)
{
  SyntheticCell cell;
  std::mt19937 rng(3);
  const PoseSet s = poseSet(cell, spreadViews(cell, 15, rng), 0.0, rng);
  HandEyeSettings settings;
  settings.bootstrap = 0;
  const HandEyeResult r = solveHandEye(s.cMo, s.rMe, s.indices, settings);
  EXPECT_EQ(r.vispStatus, 0);
  EXPECT_LT(translationErrorMm(r.eMc, cell.eMc), 1e-4);
  EXPECT_LT(rotationErrorDeg(r.eMc, cell.eMc), 1e-5);
  EXPECT_LT(translationErrorMm(r.eMcPark, cell.eMc), 1e-3);
  EXPECT_LT(rotationErrorDeg(r.eMcPark, cell.eMc), 1e-4);
  EXPECT_LT(r.rmsTranslationMm, 1e-4);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front().name;
}

// 0.2 px of corner noise at 427 px focal length (the D435's depth stream), 54 corners, 15 poses. The research's
// Monte Carlo (0.15 px at 640 px, 48 corners) had p95 errors of 0.08° and 1 mm; twice the pixel angle here gives
// about 0.16° and 2 mm. Measured over 20 seeds (100..119): worst 0.23° and 2.3 mm; the bounds are 0.3° and 3 mm.
TEST(HandEye, NoisyCornersGiveTheMountWithinTheNoiseAndTheUncertaintyIsHonest)
{
  SyntheticCell cell;
  const int seeds = 12;
  int inside = 0;
  double worstR = 0, worstT = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937 rng(100 + seed);
    const PoseSet s = poseSet(cell, spreadViews(cell, 15, rng), 0.2, rng);
    HandEyeSettings settings;
    settings.seed = static_cast<unsigned>(seed) + 1;
    settings.bootstrap = 200;
    const HandEyeResult r = solveHandEye(s.cMo, s.rMe, s.indices, settings);
    const double eR = rotationErrorDeg(r.eMc, cell.eMc), eT = translationErrorMm(r.eMc, cell.eMc);
    worstR = std::max(worstR, eR);
    worstT = std::max(worstT, eT);
    EXPECT_LT(eR, 0.3) << "seed " << seed;
    EXPECT_LT(eT, 3.0) << "seed " << seed;
    // ViSP and Park see the same data: they agree to a fraction of the error itself.
    EXPECT_LT(r.parkTranslationDiffMm, 1.0) << "seed " << seed;
    EXPECT_LT(r.parkRotationDiffDeg, 0.05) << "seed " << seed;
    EXPECT_GT(r.uncertainty.samples, 180u);
    // The 95% semi-axes are of the size of the errors seen, not orders away from them.
    EXPECT_GT(r.uncertainty.rotation95Deg, 0.05);
    EXPECT_LT(r.uncertainty.rotation95Deg, 1.0);
    inside += r.uncertainty.contains(r.eMc, cell.eMc) ? 1 : 0;
    for (const PoseResidual &p : r.residuals)
      EXPECT_FALSE(p.outlier) << "seed " << seed << " flags view " << p.index << " of a clean set";
  }
  std::cout << "truth inside the bootstrap's 95% region in " << inside << " of " << seeds << " seeds; worst error "
            << worstR << " deg, " << worstT << " mm" << std::endl;
  EXPECT_GE(inside, 10); // of a 95% region: 11.4 expected; 9 or fewer of 12 has a chance of 2%
}

TEST(HandEye, OneCorruptedPoseOfFifteenIsFlaggedByItsIndex)
{
  SyntheticCell cell;
  for (int seed = 0; seed < 3; ++seed) {
    std::mt19937 rng(200 + seed);
    PoseSet s = poseSet(cell, spreadViews(cell, 15, rng), 0.2, rng);
    const size_t bad = 4 + 3 * static_cast<size_t>(seed);
    s.rMe[bad] = perturbed(s.rMe[bad], 5.0, 2.0, rng); // the robot reported a pose it had not reached
    HandEyeSettings settings;
    settings.bootstrap = 0;
    const HandEyeResult r = solveHandEye(s.cMo, s.rMe, s.indices, settings);
    std::vector<int> flagged;
    for (const CalibrationWarning &w : r.warnings)
      if (w.name == "outlier_pose")
        flagged.push_back(w.index);
    ASSERT_EQ(flagged.size(), 1u) << "seed " << seed;
    EXPECT_EQ(flagged[0], s.indices[bad]);
    EXPECT_TRUE(r.residuals[bad].outlier);
  }
}

// A flange error constant over the poses (the reported poses rMe D) moves the solution by D^-1 and nothing in the
// data shows it: the systematic term's Jacobian, checked column by column against the solver's own response.
TEST(HandEye, AConstantFlangeErrorMovesTheMountAsTheSystematicTermSays)
{
  SyntheticCell cell;
  std::mt19937 rng(5);
  const PoseSet s = poseSet(cell, spreadViews(cell, 15, rng), 0.0, rng);
  HandEyeSettings settings;
  settings.bootstrap = 0;
  const double hT = 1e-3, hR = vpMath::rad(0.05); // 1 mm, 0.05 deg: small against the pose set, exact data
  vpMatrix Jnum(6, 6);
  for (unsigned k = 0; k < 6; ++k) {
    vpColVector e(6, 0.0);
    e[k] = k < 3 ? hT : hR;
    const vpHomogeneousMatrix D(e[0], e[1], e[2], e[3], e[4], e[5]);
    std::vector<vpHomogeneousMatrix> rMe;
    for (const vpHomogeneousMatrix &M : s.rMe)
      rMe.push_back(M * D);
    const HandEyeResult r = solveHandEye(s.cMo, rMe, s.indices, settings);
    const vpColVector d = handEyeDeviation(cell.eMc, r.eMc);
    for (unsigned i = 0; i < 6; ++i)
      Jnum[i][k] = d[i] / e[k];
  }
  // The stated accuracy is an RMS length: per axis a / sqrt(3).
  const double aMm = 0.74, aDeg = 0.095;
  vpMatrix F(6, 6, 0.0);
  for (unsigned i = 0; i < 3; ++i) {
    F[i][i] = std::pow(1e-3 * aMm, 2) / 3;
    F[3 + i][3 + i] = std::pow(vpMath::rad(aDeg), 2) / 3;
  }
  const vpMatrix expected = Jnum * F * Jnum.t();
  const vpMatrix S = systematicFlangeCovariance(cell.eMc, aMm, aDeg);
  double scale = 0;
  for (unsigned i = 0; i < 6; ++i)
    scale = std::max(scale, std::sqrt(expected[i][i]));
  for (unsigned i = 0; i < 6; ++i)
    for (unsigned j = 0; j < 6; ++j)
      EXPECT_NEAR(S[i][j], expected[i][j], 0.02 * std::sqrt(expected[i][i] * expected[j][j]) + 1e-4 * scale * scale)
          << "(" << i << ", " << j << ")";

  // Given the accuracy, the covariance is the bootstrap's (the same resamples) plus this term.
  PoseSet noisy = poseSet(cell, spreadViews(cell, 15, rng), 0.2, rng);
  HandEyeSettings b;
  b.bootstrap = 40;
  const HandEyeResult plain = solveHandEye(noisy.cMo, noisy.rMe, noisy.indices, b);
  b.robotAccuracyMm = aMm;
  b.robotAccuracyDeg = aDeg;
  const HandEyeResult with = solveHandEye(noisy.cMo, noisy.rMe, noisy.indices, b);
  const vpMatrix Sys = systematicFlangeCovariance(with.eMc, aMm, aDeg);
  for (unsigned i = 0; i < 6; ++i)
    for (unsigned j = 0; j < 6; ++j) {
      EXPECT_DOUBLE_EQ(with.uncertainty.bootstrapCovariance[i][j], plain.uncertainty.covariance[i][j]);
      EXPECT_NEAR(with.uncertainty.covariance[i][j], plain.uncertainty.covariance[i][j] + Sys[i][j], 1e-18);
    }
  EXPECT_GT(with.uncertainty.translation95Mm, plain.uncertainty.translation95Mm);
  EXPECT_EQ(plain.uncertainty.systematicCovariance.getRows(), 0u);
}

// A blurred view (its corners 6 times noisier) has a larger residual without being wrong: judged against its own
// corner noise it is not an outlier; a flange pose off by 5 mm and 2 degrees still is.
TEST(HandEye, ANoisierViewIsJudgedByItsOwnNoiseACorruptedPoseIsStillFlagged)
{
  SyntheticCell cell;
  int rawFlagsNoisy = 0;
  for (int seed = 0; seed < 3; ++seed) {
    std::mt19937 rng(300 + seed);
    const std::vector<vpHomogeneousMatrix> oMc = spreadViews(cell, 15, rng);
    std::vector<vpHomogeneousMatrix> cMo, rMe;
    std::vector<PoseNoise> noise;
    std::vector<int> indices;
    const size_t blurred = 2 + static_cast<size_t>(seed), bad = 9;
    // The blurred view's corners are 10x noisier (2 px): at 1.2 px the clang build's draws (the ASan lane) gave no
    // set whose blurred view the raw rule flags, and the case this test is about did not exist there.
    for (size_t i = 0; i < oMc.size(); ++i) {
      const ViewPose p = estimateViewPose(observe(cell, oMc[i].inverse(), i == blurred ? 2.0 : 0.2, rng), cell.cam);
      ASSERT_TRUE(p.ok);
      EXPECT_GT(p.translationSdMm, 0);
      cMo.push_back(p.cMo);
      rMe.push_back(cell.rMo * oMc[i] * cell.eMc.inverse());
      noise.push_back({p.translationSdMm, p.rotationSdDeg});
      indices.push_back(static_cast<int>(i) + 1);
    }
    HandEyeSettings settings;
    settings.bootstrap = 0;
    const HandEyeResult raw = solveHandEye(cMo, rMe, indices, settings);
    rawFlagsNoisy += raw.residuals[blurred].outlier ? 1 : 0;
    const HandEyeResult judged = solveHandEye(cMo, rMe, indices, settings, noise);
    for (const PoseResidual &p : judged.residuals)
      EXPECT_FALSE(p.outlier) << "seed " << seed << " flags view " << p.index << " of a clean set";
    rMe[bad] = perturbed(rMe[bad], 5.0, 2.0, rng);
    const HandEyeResult corrupted = solveHandEye(cMo, rMe, indices, settings, noise);
    std::vector<int> flagged;
    for (const CalibrationWarning &w : corrupted.warnings)
      if (w.name == "outlier_pose")
        flagged.push_back(w.index);
    ASSERT_EQ(flagged.size(), 1u) << "seed " << seed;
    EXPECT_EQ(flagged[0], indices[bad]);
  }
  // The case exists: judged by its residual alone, the blurred view is flagged.
  EXPECT_GE(rawFlagsNoisy, 1);
}

TEST(HandEye, RotationsAboutParallelAxesAreRefusedAsRankDeficient)
{
  SyntheticCell cell;
  std::mt19937 rng(5);
  std::vector<vpHomogeneousMatrix> views;
  for (int i = 0; i < 10; ++i) // only rolls about the optical axis, from places over the board
    views.push_back(vpHomogeneousMatrix(boardCentre(cell.target), vpRotationMatrix()) *
                    viewOf(vpTranslationVector(0.01 * i - 0.05, 0.005 * i, 0), 0.5, 0, 0, vpMath::rad(-40 + 9 * i)));
  const PoseSet s = poseSet(cell, views, 0.2, rng);
  EXPECT_EQ(errorName([&] { solveHandEye(s.cMo, s.rMe, s.indices); }), "rank_deficient");
}

TEST(HandEye, PureTranslationsAreRefusedAsRankDeficient)
{
  SyntheticCell cell;
  std::mt19937 rng(6);
  std::vector<vpHomogeneousMatrix> views;
  for (int i = 0; i < 8; ++i)
    views.push_back(viewOf(boardCentre(cell.target) + vpTranslationVector(0.01 * i, -0.01 * i, 0), 0.45 + 0.02 * i,
                           vpMath::rad(20), 1.0, 0));
  const PoseSet s = poseSet(cell, views, 0.2, rng);
  EXPECT_EQ(errorName([&] { solveHandEye(s.cMo, s.rMe, s.indices); }), "rank_deficient");
}

TEST(HandEye, FewerThanThreeViewsIsAnError)
{
  SyntheticCell cell;
  std::mt19937 rng(7);
  const PoseSet s = poseSet(cell, spreadViews(cell, 2, rng), 0.2, rng);
  EXPECT_EQ(errorName([&] { solveHandEye(s.cMo, s.rMe, s.indices); }), "too_few_views");
}

TEST(HandEye, SmallTiltsWarnOfLowRotationSpread)
{
  SyntheticCell cell;
  std::mt19937 rng(8);
  std::vector<vpHomogeneousMatrix> views;
  for (int i = 0; i < 10; ++i)
    views.push_back(viewOf(boardCentre(cell.target), 0.5, vpMath::rad(4), 2 * M_PI * i / 10, vpMath::rad(i % 3)));
  const PoseSet s = poseSet(cell, views, 0.0, rng);
  HandEyeSettings settings;
  settings.bootstrap = 0;
  const HandEyeResult r = solveHandEye(s.cMo, s.rMe, s.indices, settings);
  bool warned = false;
  for (const CalibrationWarning &w : r.warnings)
    warned |= w.name == "low_rotation_spread";
  EXPECT_TRUE(warned);
  EXPECT_LT(r.spread.maxRelativeAngleDeg, kLowRotationDeg);
}

TEST(ViewPose, AFaceOnBoardIsRefusedAsAmbiguousAndATiltedOneIsNot)
{
  SyntheticCell cell;
  cell.target = chessboardTarget(4, 3, 0.02); // small and far: weak perspective
  std::mt19937 rng(9);
  const vpHomogeneousMatrix faceOn = viewOf(boardCentre(cell.target), 1.5, vpMath::rad(1), 0.3, 0).inverse();
  const ViewPose a = estimateViewPose(observe(cell, faceOn, 0.3, rng), cell.cam);
  EXPECT_FALSE(a.ok);
  EXPECT_EQ(a.refusal, "ambiguous");
  EXPECT_LT(a.ambiguityRatio, kAmbiguityRatio);
  cell.target = chessboardTarget(9, 6, 0.03);
  const vpHomogeneousMatrix tilted = viewOf(boardCentre(cell.target), 0.5, vpMath::rad(30), 0.3, 0).inverse();
  const ViewPose b = estimateViewPose(observe(cell, tilted, 0.3, rng), cell.cam);
  EXPECT_TRUE(b.ok) << b.message;
  EXPECT_GT(b.ambiguityRatio, 3.0);
  EXPECT_NEAR(b.rmsPx, 0.3, 0.1); // the noise, less the 6 parameters fitted
}

// The figures behind HandEyeSettings::outlierRatio (docs/calibration.md#warnings-and-errors), 20 sets of 15 views,
// each view's corner noise given: a view is flagged when both its leave-one-out residual and that residual over its
// own noise exceed the ratio times their medians, so the ratio that decides is the smaller of the two.
TEST(HandEye, OutlierRatioSeparatesCleanSetsFromACorruptedPose)
{
  SyntheticCell cell;
  double cleanMax = 0, corruptedMin = 1e9;
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(100 + seed);
    PoseSet s = poseSet(cell, spreadViews(cell, 15, rng), 0.2, rng);
    HandEyeSettings settings;
    settings.bootstrap = 0;
    for (int corrupt = 0; corrupt < 2; ++corrupt) {
      if (corrupt)
        s.rMe[7] = perturbed(s.rMe[7], 5.0, 2.0, rng);
      const HandEyeResult r = solveHandEye(s.cMo, s.rMe, s.indices, settings, s.noise);
      for (size_t i = 0; i < r.residuals.size(); ++i) {
        const PoseResidual &p = r.residuals[i];
        const double rot = std::min(p.looRotationRatio, p.noiseRotationRatio);
        const double tra = std::min(p.looTranslationRatio, p.noiseTranslationRatio);
        if (corrupt && i == 7)
          corruptedMin = std::min(corruptedMin, std::max(rot, tra));
        else if (!corrupt)
          cleanMax = std::max(cleanMax, std::max(rot, tra));
        if (!corrupt) {
          EXPECT_FALSE(p.outlier) << "seed " << seed << " view " << p.index;
        }
      }
      if (corrupt) {
        EXPECT_TRUE(r.residuals[7].outlier) << "seed " << seed;
      }
    }
  }
  std::cout << "leave-one-out residual / median, the smaller of the two ratios: clean views at most " << cleanMax
            << ", the corrupted pose at least " << corruptedMin << std::endl;
  EXPECT_LT(cleanMax, HandEyeSettings().outlierRatio);
  EXPECT_GT(corruptedMin, HandEyeSettings().outlierRatio);
}
