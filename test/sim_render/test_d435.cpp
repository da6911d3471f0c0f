// SPDX-License-Identifier: GPL-2.0-or-later
#include <cmath>
#include <cstdio>
#include <iostream>

#include <gtest/gtest.h>

#include <p2pvs/sim/D435.h>
#include <p2pvs/sim/OsmesaRenderer.h>

#include "ReferenceD435.h"
#include "RenderTestGeometry.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

IdealFrame flat(const CameraModel &cam, float z)
{
  IdealFrame f;
  f.width = cam.width;
  f.height = cam.height;
  f.depth.assign(static_cast<size_t>(cam.width) * cam.height, z);
  return f;
}

D435Settings only(bool noise, bool band, bool shadow)
{
  D435Settings s;
  s.noise = noise;
  s.leftBand = band;
  s.stereoShadow = shadow;
  return s;
}

} // namespace

TEST(D435, Modes)
{
  EXPECT_EQ(d435Camera().width, 848u);
  EXPECT_DOUBLE_EQ(d435Camera().intrinsics.get_px(), 424.2);
  EXPECT_EQ(d435Camera(D435Mode::Depth640x480).width, 640u);
  EXPECT_DOUBLE_EQ(d435Camera(D435Mode::Depth640x480).intrinsics.get_px(), 384.2);
  EXPECT_EQ(d435Camera(D435Mode::Depth1280x720).height, 720u);
}

TEST(D435, NoiseSigmaMatchesIntelsModel)
{
  const CameraModel cam = d435Camera();
  D435Model model(cam, only(true, false, false));
  for (double z : {0.6, 0.9, 1.2}) {
    const double expected = z * z * 0.08 / (424.2 * 0.05);
    EXPECT_NEAR(model.sigma(z), expected, 1e-12);
    const DepthImage d = model.apply(flat(cam, static_cast<float>(z)));
    double sum = 0, sum2 = 0, n = 0;
    for (std::uint16_t mm : d.mm) {
      ASSERT_GT(mm, 0);
      const double e = 1e-3 * mm - z;
      sum += e;
      sum2 += e * e;
      n += 1;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    std::cout << "  sigma_z at " << z << " m: measured " << 1e3 * sd << " mm, model " << 1e3 * expected << " mm\n";
    EXPECT_NEAR(sd, expected, 0.1 * expected) << "at " << z << " m";
    EXPECT_NEAR(mean, 0.0, 0.05 * expected) << "at " << z << " m";
  }
}

TEST(D435, SameSeedSameFramesOtherSeedOtherFrames)
{
  const CameraModel cam = d435Camera();
  const IdealFrame f = flat(cam, 0.9f);
  D435Model a(cam), b(cam);
  D435Settings other;
  other.seed = 2;
  D435Model c(cam, other);
  const DepthImage a1 = a.apply(f), a2 = a.apply(f), b1 = b.apply(f), b2 = b.apply(f), c1 = c.apply(f);
  EXPECT_EQ(a1.mm, b1.mm);
  EXPECT_EQ(a2.mm, b2.mm);
  EXPECT_NE(a1.mm, a2.mm);
  EXPECT_NE(a1.mm, c1.mm);
  a.reseed(1);
  EXPECT_EQ(a.apply(f).mm, a1.mm);
}

TEST(D435, QuantisedToTheNearestMillimetre)
{
  const CameraModel cam = d435Camera();
  D435Model model(cam, only(false, false, false));
  EXPECT_EQ(model.apply(flat(cam, 0.9004f)).at(10, 10), 900);
  EXPECT_EQ(model.apply(flat(cam, 0.9006f)).at(10, 10), 901);
  // On a ramp of depths, every pixel reads round(z in mm).
  IdealFrame ramp = flat(cam, 0);
  for (size_t i = 0; i < ramp.depth.size(); ++i)
    ramp.depth[i] = static_cast<float>(0.5 + 1e-6 * i);
  const DepthImage d = model.apply(ramp);
  for (size_t i = 0; i < d.mm.size(); i += 97)
    ASSERT_EQ(d.mm[i], std::lround(1000.0 * ramp.depth[i])) << i;
}

TEST(D435, OutOfRangeReadsZero)
{
  const CameraModel cam = d435Camera();
  D435Model model(cam, only(false, false, false));
  for (float z : {0.29f, 3.01f, 5.0f, 0.1f})
    for (std::uint16_t mm : model.apply(flat(cam, z)).mm)
      ASSERT_EQ(mm, 0) << z;
  for (float z : {0.31f, 2.99f})
    for (std::uint16_t mm : model.apply(flat(cam, z)).mm)
      ASSERT_GT(mm, 0) << z;
}

TEST(D435, LeftBandIsWhereTheRightImagerCannotSee)
{
  const CameraModel cam = d435Camera();
  D435Model model(cam, only(false, true, false));
  for (double z : {0.4, 0.9, 2.0}) {
    const DepthImage d = model.apply(flat(cam, static_cast<float>(z)));
    // A point seen at column u is at u - fx B / z in the right image, which must be on the sensor (>= -0.5).
    const double band = 424.2 * 0.05 / z - 0.5;
    for (unsigned int v = 0; v < cam.height; v += 37)
      for (unsigned int u = 0; u < cam.width; ++u)
        ASSERT_EQ(d.at(u, v) == 0, u < band) << "z " << z << " u " << u;
  }
}

TEST(D435, StereoShadowIsWhereTheRightImagerIsBlocked)
{
  const CameraModel cam = d435Camera();
  const Scene scene = wallScene(true);
  const Hole &hole = scene.holes[0];
  const double r = 0.5 * hole.diameter, L = hole.depth, B = 0.05;
  OsmesaRenderer renderer(scene, cam);
  D435Model model(cam, only(false, false, true));
  for (double D : {0.45, 0.9}) {
    const vpHomogeneousMatrix wMc = facing(D, 0.01, 0.0);
    const IdealFrame f = renderer.render(wMc);
    const DepthImage d = model.apply(f);
    vpColVector rightCentre = vpColVector(wMc.getTranslationVector());
    rightCentre[0] += B; // the camera is not rotated here: x_c is x_w
    size_t agree = 0, disagree = 0, shadowed = 0;
    double shadowU = 0;
    for (unsigned int v = 0; v < cam.height; ++v)
      for (unsigned int u = 0; u < cam.width; ++u) {
        vpColVector p;
        if (wallWithBoreHit(pixelRay(cam, wMc, u, v), 0, 0, r, L, &p) <= 0)
          continue;
        // The segment from the right imager to a point in the bore is in the air iff it crosses the mouth.
        bool visible = true;
        if (p[2] > 1e-9) {
          const double t = -rightCentre[2] / (p[2] - rightCentre[2]);
          const vpColVector q = rightCentre + t * (p - rightCentre);
          visible = std::hypot(q[0], q[1]) < r;
        }
        const bool modelShadow = d.at(u, v) == 0;
        if (!visible) {
          ++shadowed;
          shadowU += u;
        }
        (visible != modelShadow ? agree : disagree) += 1;
      }
    std::cout << "  shadow at " << D << " m: " << shadowed << " px by the geometry, " << disagree
              << " px where the model disagrees\n";
    ASSERT_GT(shadowed, 20u) << "the geometry should cast a shadow at " << D;
    // Both masks are sampled at pixel centres; only rim pixels may disagree.
    EXPECT_LT(disagree, 0.1 * shadowed + 0.5 * (424.2 * 2 * r / D)) << "at " << D << " m, agree " << agree;
    // The strip hugs the mouth's right rim: its pixels sit right of the mouth centre by over a quarter diameter.
    EXPECT_GT(shadowU / shadowed, 424.0 - 424.2 * 0.01 / D + 0.25 * 424.2 * 2 * r / D) << "at " << D;
  }
}

TEST(D435, EdgeSmearingFattensTheForeground)
{
  const CameraModel cam = d435Camera();
  const Scene scene = wallScene(true);
  OsmesaRenderer renderer(scene, cam);
  D435Settings s = only(false, false, false);
  D435Model clean(cam, s);
  s.edgeSmearing = true;
  s.smearRadius = 2;
  D435Model smeared(cam, s);
  const IdealFrame f = renderer.render(facing(0.6));
  const DepthImage a = clean.apply(f), b = smeared.apply(f);
  int holeA = 0, holeB = 0;
  for (size_t i = 0; i < a.mm.size(); ++i) {
    holeA += a.mm[i] > 610;
    holeB += b.mm[i] > 610;
  }
  EXPECT_LT(holeB, holeA) << "the hole looks smaller";
  EXPECT_GT(holeB, 0);
}

TEST(D435, RejectsSettingsThatMakeNoSense)
{
  D435Settings s;
  s.maxRange = 0.1;
  EXPECT_THROW(D435Model(d435Camera(), s), std::invalid_argument);
}

namespace
{

//! The wall and hole at 0.45 m, tilted, and a post in front: every effect of the model has pixels to act on.
IdealFrame busyFrame(const CameraModel &cam)
{
  Scene scene = wallScene(true);
  Primitive post;
  post.wMp = vpHomogeneousMatrix(0.05, 0.0, -0.12, 0, 0, 0);
  post.sizeX = 0.015;
  post.sizeY = 0.5;
  post.sizeZ = 0.015;
  scene.clutter.push_back(post);
  OsmesaRenderer renderer(scene, cam);
  return renderer.render(facing(0.45, 0.005, 0.0, 0.1, -0.15), false);
}

//! Error statistics of measured depth against the ideal depth over the pixels the model reports.
struct ErrorStats {
  double n = 0, mean = 0, var = 0;
};

ErrorStats errors(const IdealFrame &ideal, const DepthImage &d)
{
  double s = 0, s2 = 0, n = 0;
  for (size_t i = 0; i < d.mm.size(); ++i)
    if (d.mm[i] > 0) {
      const double e = 1e-3 * d.mm[i] - ideal.depth[i];
      s += e;
      s2 += e * e;
      n += 1;
    }
  return {n, s / n, s2 / n - (s / n) * (s / n)};
}

} // namespace

TEST(D435, WithoutNoiseTheModelIsTheReferenceModelPixelForPixel)
{
  const CameraModel cam = d435Camera();
  const IdealFrame f = busyFrame(cam);
  for (int effects = 0; effects < 8; ++effects) {
    D435Settings s = only(false, effects & 1, effects & 2);
    s.edgeSmearing = effects & 4;
    s.smearRadius = 2;
    D435Model model(cam, s);
    test::ReferenceD435 reference(cam, s);
    const DepthImage a = model.apply(f), b = reference.apply(f);
    size_t differ = 0, zeros = 0;
    for (size_t i = 0; i < a.mm.size(); ++i) {
      differ += a.mm[i] != b.mm[i];
      zeros += b.mm[i] == 0;
    }
    EXPECT_EQ(differ, 0u) << "band " << (effects & 1) << " shadow " << (effects & 2) << " smear " << (effects & 4);
    if (effects & 2) {
      EXPECT_GT(zeros, 1000u) << "the post must cast a shadow for the comparison to mean something";
    }
  }
}

TEST(D435, WithNoiseTheModelIsStatisticallyTheReferenceModel)
{
  // Over the same frame, the reference (one random stream, Box-Muller Gaussians) and the model (a hash of pixel
  // and frame, a quantile table): the same pixels reported but for those the noise pushes across minRange or
  // maxRange, and the same mean and variance of the error.
  const CameraModel cam = d435Camera();
  const IdealFrame f = busyFrame(cam);
  D435Model model(cam);
  size_t nearLimits = 0; // pixels within 5 sigma_z of a range limit: the noise may move them in or out
  for (float z : f.depth)
    nearLimits += z > 0 && std::min(std::fabs(z - model.settings().minRange),
                                    std::fabs(z - model.settings().maxRange)) < 5 * model.sigma(z) + 0.5e-3;
  test::ReferenceD435 reference(cam, D435Settings{});
  std::vector<ErrorStats> ours, theirs;
  for (int k = 0; k < 4; ++k) {
    ours.push_back(errors(f, model.apply(f)));
    theirs.push_back(errors(f, reference.apply(f)));
  }
  for (int k = 0; k < 4; ++k) {
    EXPECT_LE(std::fabs(ours[k].n - theirs[k].n), nearLimits);
    // The error's variance is that of sigma_z(z) over the frame plus the millimetre's 1/12 mm^2; its estimate from
    // n samples has a standard error of sqrt(2/n) of it (near Gaussian), and the mean one of sqrt(var / n).
    const double n = ours[k].n, var = theirs[k].var;
    std::printf("  frame %d: %.0f px (%zu near a range limit); error mean %.4f mm vs %.4f mm, RMS %.4f mm vs %.4f mm\n",
                k, n, nearLimits, 1e3 * ours[k].mean, 1e3 * theirs[k].mean, 1e3 * std::sqrt(ours[k].var),
                1e3 * std::sqrt(var));
    EXPECT_NEAR(ours[k].mean, theirs[k].mean, 5 * std::sqrt(2 * var / n));
    EXPECT_NEAR(ours[k].var, var, 5 * std::sqrt(2.0 / n) * var * std::sqrt(2.0));
  }
}

TEST(D435, NoiseIsIndependentFromPixelToPixelAndFrameToFrame)
{
  // On a flat frame at 1.5 m (sigma_z 8.5 mm, the millimetre a small part of it), the correlation of the errors
  // of horizontal and vertical neighbours and of one pixel in successive frames: 0 within 5 / sqrt(n).
  const CameraModel cam = d435Camera();
  D435Model model(cam, only(true, false, false));
  const float z = 1.5f;
  const IdealFrame f = flat(cam, z);
  const DepthImage a = model.apply(f), b = model.apply(f);
  const auto e = [&](const DepthImage &d, size_t i) { return 1e-3 * d.mm[i] - z; };
  double right = 0, down = 0, next = 0, var = 0, n = 0;
  for (unsigned int v = 0; v + 1 < cam.height; ++v)
    for (unsigned int u = 0; u + 1 < cam.width; ++u) {
      const size_t i = static_cast<size_t>(v) * cam.width + u;
      right += e(a, i) * e(a, i + 1);
      down += e(a, i) * e(a, i + cam.width);
      next += e(a, i) * e(b, i);
      var += e(a, i) * e(a, i);
      n += 1;
    }
  const double bound = 5 / std::sqrt(n);
  EXPECT_LT(std::fabs(right / var), bound);
  EXPECT_LT(std::fabs(down / var), bound);
  EXPECT_LT(std::fabs(next / var), bound);
}

namespace
{
//! A vertical step: columns left of `edge` at `near` (m), the others at `far`.
IdealFrame step(const CameraModel &cam, unsigned int edge, float near, float far)
{
  IdealFrame f = flat(cam, far);
  for (unsigned int v = 0; v < cam.height; ++v)
    for (unsigned int u = 0; u < edge; ++u)
      f.depth[static_cast<size_t>(v) * cam.width + u] = near;
  return f;
}
} // namespace

TEST(D435, FatteningOnAStepIsTheSmearRadius)
{
  // The foreground's edge moves into the background by the radius, on every row: the measured shift, averaged over
  // the rows, within a quarter pixel of the setting (docs/d435.md#edge-smearing).
  const CameraModel cam = d435Camera();
  const unsigned int edge = cam.width / 2;
  const IdealFrame f = step(cam, edge, 0.6f, 0.8f);
  for (int radius : {1, 2, 3}) {
    D435Settings s = only(false, false, false);
    s.edgeSmearing = true;
    s.smearRadius = radius;
    D435Model model(cam, s);
    const DepthImage d = model.apply(f);
    double shift = 0;
    for (unsigned int v = 0; v < cam.height; ++v) {
      int near = 0;
      for (unsigned int u = 0; u < cam.width; ++u)
        near += d.at(u, v) < 700;
      shift += near - static_cast<int>(edge);
    }
    shift /= cam.height;
    std::cout << "  smear radius " << radius << " px: the foreground fattened by " << shift << " px\n";
    EXPECT_NEAR(shift, radius, 0.25);
  }
}

TEST(D435, FatteningOnBothSidesOfAnOpeningIsTheSmearRadiusWithTheShadowOn)
{
  // A wall at 0.6 m with a vertical slot to a background at 0.8 m, the stereo shadow on: the shadow is a strip of
  // fx B (1 / 0.6 - 1 / 0.8) = 8.8 px along the slot's right side. A matcher fattens the wall into the slot by the
  // radius on both sides, into the shadow's strip too, which narrows by as much: measured on every row, within a
  // quarter pixel of the setting on each side (docs/d435.md#edge-smearing).
  const CameraModel cam = d435Camera();
  const unsigned int left = 300, right = 500, span = 20; // the slot's columns [left, right); counted +- span
  IdealFrame f = flat(cam, 0.8f);
  for (unsigned int v = 0; v < cam.height; ++v)
    for (unsigned int u = 0; u < cam.width; ++u)
      if (u < left || u >= right)
        f.depth[static_cast<size_t>(v) * cam.width + u] = 0.6f;
  const auto count = [&](const DepthImage &d, unsigned int v, unsigned int from, unsigned int to, bool wall) {
    int n = 0;
    for (unsigned int u = from; u < to; ++u)
      n += wall ? (d.at(u, v) > 0 && d.at(u, v) < 700) : d.at(u, v) == 0;
    return n;
  };
  D435Model plain(cam, only(false, false, true));
  const DepthImage unsmeared = plain.apply(f);
  for (int radius : {1, 2, 3}) {
    D435Settings s = only(false, false, true);
    s.edgeSmearing = true;
    s.smearRadius = radius;
    D435Model model(cam, s);
    const DepthImage d = model.apply(f);
    double leftShift = 0, rightShift = 0;
    int narrowedByTheRadius = 0;
    for (unsigned int v = 0; v < cam.height; ++v) {
      leftShift += count(d, v, left - span, left + span, true) - static_cast<int>(span);
      rightShift += count(d, v, right - span, right + span, true) - static_cast<int>(span);
      const int shadow = count(unsmeared, v, right - span, right, false);
      narrowedByTheRadius += shadow > radius && count(d, v, right - span, right, false) == shadow - radius;
    }
    leftShift /= cam.height;
    rightShift /= cam.height;
    std::cout << "  smear radius " << radius << " px, shadow on: the wall fattened by " << leftShift
              << " px on the slot's left and " << rightShift << " px on its right (the shadow's side)\n";
    EXPECT_NEAR(leftShift, radius, 0.25);
    EXPECT_NEAR(rightShift, radius, 0.25);
    EXPECT_EQ(narrowedByTheRadius, static_cast<int>(cam.height)) << "the shadow strip is narrower by the radius";
  }
}

TEST(D435, FlyingPixelsAreTheirFractionOfTheEdgesPixelsAndReproducible)
{
  // Stripes 8 px wide at 0.6 and 0.7 m: the two columns either side of each step are edge pixels, some 100 000 of
  // them, so the binomial spread of the measured fraction is a few tenths of a percent of the setting. A flying
  // pixel reads between the surfaces; one drawn within a millimetre of its own surface reads as that surface in
  // 1 mm steps, a share of about 1.5 mm / 100 mm of them, well inside the 10% asked.
  const CameraModel cam = d435Camera();
  constexpr unsigned int kStripe = 8;
  IdealFrame f = flat(cam, 0.7f);
  for (unsigned int v = 0; v < cam.height; ++v)
    for (unsigned int u = 0; u < cam.width; ++u)
      if ((u / kStripe) % 2 == 0)
        f.depth[static_cast<size_t>(v) * cam.width + u] = 0.6f;
  for (double fraction : {0.05, 0.3, 0.8}) {
    D435Settings s = only(false, false, false);
    s.flyingFraction = fraction;
    D435Model model(cam, s);
    const DepthImage d = model.apply(f);
    int flying = 0, elsewhere = 0, edgePixels = 0;
    for (unsigned int v = 0; v < cam.height; ++v)
      for (unsigned int u = 0; u < cam.width; ++u) {
        const int own = (u / kStripe) % 2 == 0 ? 600 : 700, mm = d.at(u, v);
        ASSERT_TRUE(mm >= 600 && mm <= 700) << u << ", " << v << ": " << mm;
        const bool atEdge = (u % kStripe == kStripe - 1 && u + 1 < cam.width) || (u % kStripe == 0 && u > 0);
        edgePixels += atEdge;
        (atEdge ? flying : elsewhere) += std::abs(mm - own) > 1;
      }
    const double measured = static_cast<double>(flying) / edgePixels;
    std::cout << "  flying fraction " << fraction << ": " << measured << " of " << edgePixels << " edge pixels\n";
    EXPECT_NEAR(measured, fraction, 0.1 * fraction);
    EXPECT_EQ(elsewhere, 0);
    // The same seed gives the same frame, the next frame and another seed other flying pixels.
    D435Model again(cam, s);
    EXPECT_EQ(again.apply(f).mm, d.mm);
    EXPECT_NE(model.apply(f).mm, d.mm);
    s.seed = 2;
    EXPECT_NE(D435Model(cam, s).apply(f).mm, d.mm);
  }
}

TEST(D435, FlyingPixelsOnAWindowAreTheWholeFramesThere)
{
  const CameraModel cam = d435Camera();
  const IdealFrame f = step(cam, cam.width / 2, 0.6f, 0.7f);
  D435Settings s = only(true, true, true);
  s.flyingFraction = 0.5;
  D435Model whole(cam, s), windowed(cam, s);
  const DepthImage all = whole.apply(f);
  const ImageWindow w{cam.width / 2 - 20, 100, 40, 60};
  DepthImage part;
  windowed.apply(f, w, part);
  for (unsigned int v = w.v0; v < w.v1(); ++v)
    for (unsigned int u = w.u0; u < w.u1(); ++u)
      ASSERT_EQ(part.at(u, v), all.at(u, v)) << u << ", " << v;
}

TEST(D435, TheDisparityStepPutsEveryReadingOnTheMatchersGrid)
{
  // A ramp of depths from 1.0 to 1.4 m, no noise: with the D4's 1/32 px step, every reading's disparity fx B / z is
  // a multiple of 1/32 px but for the 1 mm rounding of the output, which moves it by at most about fx B / z^2 * 0.5
  // mm: 0.34 of a step at 1.0 m. Without the step the readings' disparities fall anywhere between the multiples.
  const CameraModel cam = d435Camera();
  const double fxB = cam.intrinsics.get_px() * d435::kBaseline, step = 1.0 / 32;
  IdealFrame ramp = flat(cam, 0);
  for (size_t i = 0; i < ramp.depth.size(); ++i)
    ramp.depth[i] = static_cast<float>(1.0 + 0.4 * static_cast<double>(i) / ramp.depth.size());
  for (bool stepped : {true, false}) {
    D435Settings s = only(false, false, false);
    s.disparityStep = stepped ? step : 0.0;
    const DepthImage d = D435Model(cam, s).apply(ramp);
    int off = 0, n = 0;
    for (size_t i = 0; i < d.mm.size(); i += 7) {
      const double z = 1e-3 * d.mm[i], disparity = fxB / z;
      const double fromGrid = std::abs(disparity / step - std::round(disparity / step));
      // The reading z is the stepped depth within 0.5 mm: its disparity within fx B (1 / (z - 0.5 mm) - 1 / z).
      const double rounding = fxB * 0.5e-3 / (z * (z - 0.5e-3)) / step;
      off += fromGrid > rounding + 1e-9;
      ++n;
    }
    std::cout << "  disparity step " << (stepped ? "1/32 px" : "none") << ": " << off << " of " << n
              << " readings off the 1/32 px grid beyond the 1 mm rounding\n";
    if (stepped)
      EXPECT_EQ(off, 0);
    else
      EXPECT_GT(off, n / 4);
  }
}

TEST(D435, AxialNoiseIsIntelsLawFrom03To12MetresInTenthMillimetreUnits)
{
  // In 0.1 mm units the output's rounding (0.03 mm RMS) is far below the noise even at 0.3 m (0.34 mm): the
  // measured RMS on a frontal plane is the law's within 10% at each range. The minimum range is lowered so that the
  // plane at 0.3 m is not cut in half by it.
  const CameraModel cam = d435Camera();
  D435Settings s = only(true, false, false);
  s.depthUnit = 1e-4;
  s.minRange = 0.1;
  D435Model model(cam, s);
  for (double z : {0.3, 0.6, 0.9, 1.2}) {
    const double law = d435::axialNoise(z, cam.intrinsics.get_px());
    const DepthImage d = model.apply(flat(cam, static_cast<float>(z)));
    double sum = 0, sum2 = 0, n = 0;
    for (std::uint16_t units : d.mm) {
      const double e = 1e-4 * units - z;
      sum += e;
      sum2 += e * e;
      n += 1;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    std::cout << "  0.1 mm units, sigma_z at " << z << " m: measured " << 1e3 * sd << " mm, law " << 1e3 * law
              << " mm\n";
    EXPECT_NEAR(sd, law, 0.1 * law) << z;
    EXPECT_NEAR(mean, 0.0, 0.05 * law) << z;
  }
}
