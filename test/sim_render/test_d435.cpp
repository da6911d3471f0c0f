// SPDX-License-Identifier: GPL-2.0-or-later
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include <p2pvs/sim/D435.h>
#include <p2pvs/sim/OsmesaRenderer.h>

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
