// SPDX-License-Identifier: GPL-2.0-or-later
// The insertion's close view: the cutaway wall is the wall's material and nothing else, the rendered picture shows
// the c = 0.01 peg's quarter-millimetre gap on both sides (and closes it where the peg touches), and the video
// switches to it only during an insertion phase.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/Rig.h>

#include "video/FrameComposer.h"
#include "video/InsertionView.h"
#include "video/RobotDrawing.h"
#include "video/VideoRecorder.h"

using namespace p2pvs;

namespace
{

InsertionSpec pegSpec()
{
  const RunSpec c = loadRunSpecFile("config/insertion_peg.yaml");
  EXPECT_TRUE(c.insertion.has_value());
  return *c.insertion;
}

// The hole's cavity (docs/insertion.md, frames and shapes): everything in front of the face, the chamfer's cone and
// the bore down to its bottom. `margin` > 0 shrinks the material (a point that far from it still counts as cavity).
bool inCavity(const BoreGeometry &b, const vpColVector &p, double margin = 0)
{
  const double R = 0.5 * b.diameter, rho = std::hypot(p[0], p[1]), z = p[2];
  if (z < margin)
    return true;
  if (z > b.depth + margin)
    return false;
  double open = R;
  if (b.chamferDepth > 0 && z < b.chamferDepth)
    open = R + b.chamferWidth * (1 - z / b.chamferDepth);
  return rho < open + margin;
}

bool insideBox(const Primitive &p, const vpColVector &x, double tol = 1e-12)
{
  const double size[3] = {p.sizeX, p.sizeY, p.sizeZ};
  for (unsigned int a = 0; a < 3; ++a) {
    double q = 0;
    for (unsigned int i = 0; i < 3; ++i)
      q += p.wMp[i][a] * (x[i] - p.wMp[i][3]);
    if (std::abs(q) > 0.5 * size[a] + tol)
      return false;
  }
  return true;
}

vpColVector pointIn(const Primitive &p, double fx, double fy, double fz)
{
  const vpTranslationVector t =
      p.wMp * vpTranslationVector((fx - 0.5) * p.sizeX, (fy - 0.5) * p.sizeY, (fz - 0.5) * p.sizeZ);
  return vpColVector({t[0], t[1], t[2]});
}

InsertionCycle cycleWithTipAt(double x, double depth)
{
  InsertionCycle ic;
  ic.stage = InsertionStage::insert;
  ic.depth = depth;
  ic.hMt = vpHomogeneousMatrix(x, 0, depth, 0, 0, 0);
  ic.lateral = std::abs(x);
  ic.simulated = true;
  return ic;
}

// The render's depth at the pixel where a point of H lands.
double depthAt(const InsertionCloseView &v, const vpTranslationVector &hP)
{
  cv::Point2d uv;
  EXPECT_TRUE(v.project(hP, uv));
  const IdealFrame &f = v.lastFrame();
  const int u = cvRound(uv.x), w = cvRound(uv.y);
  EXPECT_TRUE(u >= 0 && w >= 0 && u < int(f.width) && w < int(f.height)) << uv;
  return f.depth[size_t(w) * f.width + size_t(u)];
}

// The depth of the point itself, along the view's axis.
double depthOf(const InsertionCloseView &v, double tipDepth, const vpTranslationVector &hP)
{
  return (v.hMv(tipDepth).inverse() * hP)[2];
}

} // namespace

TEST(InsertionCloseView, TheCutawayIsTheWallsMaterialBehindTheSectionAndAllOfIt)
{
  const InsertionSpec spec = pegSpec();
  const BoreGeometry &b = spec.physics.bore;
  const double shown = 0.06, half = 0.065;
  const std::vector<Primitive> wall = boreCutaway(b, shown, half);
  ASSERT_GT(wall.size(), 100u);
  // No point of any box in the cavity or on the near side of the section (the section's skin is 0.05 mm thick).
  int sampled = 0;
  for (const Primitive &p : wall)
    for (int i = 0; i <= 6; ++i)
      for (int j = 0; j <= 6; ++j)
        for (int k = 0; k <= 6; ++k) {
          const vpColVector x = pointIn(p, i / 6.0, j / 6.0, k / 6.0);
          ASSERT_FALSE(inCavity(b, x, -1e-9)) << p.name << " at " << x.t();
          ASSERT_GE(x[1], -5e-5 - 1e-12) << p.name << " at " << x.t();
          ++sampled;
        }
  EXPECT_GT(sampled, 30000);
  // Every point of material behind the section, farther than 0.05 mm from the cavity (the plates' envelope is
  // 0.024 mm off the circle), is inside some box.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-half, half), uy(0, 0.06), uz(0, shown);
  int tested = 0;
  for (int n = 0; n < 20000; ++n) {
    const vpColVector x({ux(rng), uy(rng), uz(rng)});
    if (inCavity(b, x, 5e-5))
      continue;
    bool covered = false;
    for (const Primitive &p : wall)
      if ((covered = insideBox(p, x)))
        break;
    ASSERT_TRUE(covered) << x.t();
    ++tested;
  }
  EXPECT_GT(tested, 10000);
}

TEST(InsertionCloseView, TheQuarterMillimetreGapShowsOnBothSidesAndClosesWhereThePegTouches)
{
  const InsertionSpec spec = pegSpec();
  const double R = 0.5 * spec.physics.bore.diameter, a = 0.5 * spec.physics.tool.diameter;
  ASSERT_NEAR(R - a, 2.5e-4, 1e-9);
  InsertionCloseView view(spec, 704, 446);
  cv::Mat out(446, 704, CV_8UC3);
  const double tip = 0.01, z = 0.005; // a row of the picture halfway between the mouth and the tip
  // Through the gap the camera sees the bore's far wall, sqrt(R^2 - x^2) = 2.5 mm behind the section at the gap's
  // middle: along the view's axis, 12 degrees from the section's normal, 2.5 mm / cos(12 deg) deeper. The wall is
  // steep there (dy/dx = -x/y = -10), so half a pixel (0.046 mm) across moves it by 0.46 mm: the check is that the
  // pixel sees well behind the section, and not past the far wall at the gap's inner edge.
  const double cosE = std::cos(InsertionCloseView::kElevation);
  const double behind = std::sqrt(R * R - a * a) / cosE;
  view.render(cycleWithTipAt(0, tip), out);
  for (double s : {-1.0, 1.0}) {
    const vpTranslationVector gap(s * 0.5 * (R + a), 0, z), section(s * (R + 0.002), 0, z);
    EXPECT_NEAR(depthAt(view, section), depthOf(view, tip, section), 1e-4) << "the section is drawn";
    EXPECT_GT(depthAt(view, gap), depthOf(view, tip, gap) + 1e-3) << "the gap at x = " << gap[0];
    EXPECT_LT(depthAt(view, gap), depthOf(view, tip, gap) + behind) << "the gap at x = " << gap[0];
  }
  const vpTranslationVector axis(0, 0, z);
  EXPECT_NEAR(depthAt(view, axis), depthOf(view, tip, axis) - a / cosE, 2e-4) << "the tool's front";

  // The peg pressed against the +x side: no gap there, twice the gap on the other.
  view.render(cycleWithTipAt(R - a, tip), out);
  const IdealFrame &f = view.lastFrame();
  cv::Point2d inner, outer;
  ASSERT_TRUE(view.project(vpTranslationVector(R - 1e-3, 0, z), inner));
  ASSERT_TRUE(view.project(vpTranslationVector(R + 1e-3, 0, z), outer));
  const int row = cvRound(inner.y);
  for (int u = cvRound(std::min(inner.x, outer.x)); u <= cvRound(std::max(inner.x, outer.x)); ++u)
    EXPECT_LT(f.depth[size_t(row) * f.width + size_t(u)], depthOf(view, tip, vpTranslationVector(R, 0, z)) + 1e-4)
        << "column " << u << ": the bore's far wall shows where the peg touches";
  const vpTranslationVector wideGap(-(R - 2.5e-4), 0, z);
  EXPECT_GT(depthAt(view, wideGap), depthOf(view, tip, wideGap) + 1e-3);
}

TEST(InsertionCloseView, TheVideoShowsItDuringTheInsertionPhaseOnly)
{
  const auto compose = [](const RunSpec &c, const InsertionCycle *ic, bool &showed) {
    const Rig rig = makeRig(c);
    const Scene scene = videoScene(c, rig);
    FrameComposer composer({640, 360}, c, scene, vpHomogeneousMatrix(0, 0, -3, 0, 0, 0), d435Camera(), "test");
    CycleRecord r;
    r.t = 41.0;
    r.cMhTrue = c.desiredCMh;
    r.cMhMeasured = c.desiredCMh;
    r.e = r.eTrue = vpColVector(5, 0.0);
    r.toolTwist = r.measuredTwist = vpColVector(6, 0.0);
    VideoFrameInput in;
    in.record = &r;
    in.robot = robotPrimitives(rig, c.cMt);
    in.wMc = c.wMh * r.cMhTrue.inverse();
    in.insertion = ic;
    cv::Mat frame = composer.compose(in).clone();
    showed = composer.lastShowedInsertion();
    return std::make_pair(frame, composer.layout());
  };
  const InsertionCycle inserting = cycleWithTipAt(0, 0.01);
  InsertionCycle servoing;
  bool showed = false;

  const RunSpec peg = loadRunSpecFile("config/insertion_peg.yaml");
  const auto [closeFrame, layout] = compose(peg, &inserting, showed);
  EXPECT_TRUE(showed);
  const auto servoFrame = compose(peg, &servoing, showed).first;
  EXPECT_FALSE(showed) << "the servo's cycles of an insertion run keep the outside view";
  cv::Mat diff;
  cv::compare(closeFrame(layout.outside).clone().reshape(1), servoFrame(layout.outside).clone().reshape(1), diff,
              cv::CMP_NE);
  EXPECT_GT(cv::countNonZero(diff), layout.outside.area() / 2) << "the close view replaces the outside view";

  // Without an insertion section the frame is the same, whatever the input says.
  const RunSpec paper = loadRunSpecFile("config/paper_experiment.yaml");
  const cv::Mat plain = compose(paper, nullptr, showed).first;
  const cv::Mat given = compose(paper, &inserting, showed).first;
  EXPECT_FALSE(showed);
  cv::compare(plain.reshape(1), given.reshape(1), diff, cv::CMP_NE);
  EXPECT_EQ(cv::countNonZero(diff), 0);
}
