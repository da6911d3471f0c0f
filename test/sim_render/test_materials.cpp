// SPDX-License-Identifier: GPL-2.0-or-later
// The renderer's surface layers, the D435 model's angle noise term and its material layer, each measured against
// its setting on frames made for it (docs/d435.md#materials, #noise-and-incidence-angle).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <p2pvs/sim/SimulatedD435.h>

#include "RenderTestGeometry.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

const double deg = M_PI / 180.0;

//! A wall 3 m square whose face is turned by angle about the camera's y axis, its centre at distance on the axis.
Scene turnedWall(double distance, double angle, const Material &material = {})
{
  Scene s;
  s.floor.enabled = false;
  s.wall.width = s.wall.height = 3.0;
  s.wall.wMs = vpHomogeneousMatrix(0, 0, distance, 0, angle, 0);
  s.wall.material = material;
  return s;
}

//! The wall's normal in the camera frame (the camera at the world's origin, looking along +z): out of its face.
vpColVector wallNormal(double angle)
{
  return vpColVector{-std::sin(angle), 0.0, -std::cos(angle)};
}

//! The angle between the normal n and the bisector of the directions from P to the origin and to the projector.
double bisectorAngle(const vpColVector &P, const vpColVector &n, double projector)
{
  vpColVector e = -1.0 * P, q = vpColVector{projector, 0, 0} - P;
  e.normalize();
  q.normalize();
  vpColVector b = e + q;
  b.normalize();
  return std::acos(std::min(1.0, std::abs(vpColVector::dotProd(b, n))));
}

vpColVector pointAt(const CameraModel &cam, unsigned int u, unsigned int v, double z)
{
  return vpColVector{z * (u - cam.intrinsics.get_u0()) / cam.intrinsics.get_px(),
                     z * (v - cam.intrinsics.get_v0()) / cam.intrinsics.get_py(), z};
}

//! The central square of the image, side 2 half: where the tests count.
ImageWindow centre(const CameraModel &cam, unsigned int half)
{
  return {cam.width / 2 - half, cam.height / 2 - half, 2 * half, 2 * half};
}

} // namespace

TEST(SurfaceLayers, NormalsAndMaterialsOfAWallAndABore)
{
  const CameraModel cam = d435Camera();
  Scene s = turnedWall(0.6, 25 * deg, materialPreset(MaterialPreset::Machined));
  Hole h;
  h.wMh = holeOnWall(s.wall, 0.05, 0.0);
  h.boreMaterial = materialPreset(MaterialPreset::BoreDeep);
  s.holes.push_back(h);
  OsmesaRenderer r(s, cam);
  const IdealFrame plain = r.render(vpHomogeneousMatrix(), false);
  EXPECT_TRUE(plain.normal.empty() && plain.material.empty() && !plain.materials);
  r.setSurfaceLayers(true);
  const IdealFrame f = r.render(vpHomogeneousMatrix(), false);
  ASSERT_TRUE(f.materials);
  ASSERT_EQ(f.materials->size(), 2u);
  EXPECT_EQ(f.depth, plain.depth); // the depth pass is the same with the layers
  const vpColVector n = wallNormal(25 * deg);
  const vpHomogeneousMatrix cMh = h.wMh; // the camera is the world
  double worst = 0;
  int wall = 0, bore = 0;
  for (unsigned int v = 0; v < cam.height; ++v)
    for (unsigned int u = 0; u < cam.width; ++u) {
      const size_t i = static_cast<size_t>(v) * cam.width + u;
      if (f.depth[i] <= 0) {
        EXPECT_EQ(f.material[i], kNoMaterial);
        continue;
      }
      // In the bore (deeper than the face's plane by a millimetre): the bore's material, else the wall's.
      const vpColVector P = pointAt(cam, u, v, f.depth[i]);
      const vpTranslationVector q = cMh.inverse() * vpTranslationVector(P[0], P[1], P[2]);
      const bool inBore = q[2] > 1e-3 && q[0] * q[0] + q[1] * q[1] < 0.0251 * 0.0251; // side or bottom
      const bool onFace = std::abs(q[2]) < 1e-4;
      if (inBore) {
        ++bore;
        EXPECT_EQ((*f.materials)[f.material[i]].name, "bore_deep") << u << " " << v;
      } else if (onFace) {
        ++wall;
        EXPECT_EQ((*f.materials)[f.material[i]].name, "machined") << u << " " << v;
        const vpColVector m{f.normal[3 * i], f.normal[3 * i + 1], f.normal[3 * i + 2]};
        worst = std::max(worst, std::acos(std::min(1.0, vpColVector::dotProd(m, n))));
      }
    }
  std::printf("surface layers: %d wall and %d bore pixels; worst normal error %.3f deg\n", wall, bore, worst / deg);
  EXPECT_GT(wall, 300000);
  EXPECT_GT(bore, 500);
  EXPECT_LT(worst, 0.6 * deg); // 8 bits a component
}

TEST(SurfaceLayers, MatteAndNoAngleTermLeaveTheFrameBitForBit)
{
  const CameraModel cam = d435Camera();
  Scene s = turnedWall(0.7, 20 * deg);
  Hole h;
  h.wMh = holeOnWall(s.wall, 0.0, 0.0);
  s.holes.push_back(h);
  D435Settings off;
  off.edgeSmearing = true;
  off.flyingFraction = 0.1;
  D435Settings on = off;
  on.materialLayer = true; // on, but every surface matte
  SimulatedD435 a(s, cam, off), b(s, cam, on);
  EXPECT_FALSE(a.renderer().surfaceLayers());
  EXPECT_TRUE(b.renderer().surfaceLayers());
  for (int k = 0; k < 2; ++k)
    EXPECT_EQ(a.capture(vpHomogeneousMatrix(), false).depth.mm, b.capture(vpHomogeneousMatrix(), false).depth.mm);
}

TEST(D435AngleNoise, AxialNoiseFollowsTheLawWithRangeAndIncidence)
{
  const CameraModel cam = d435Camera();
  for (AngleNoise law : {AngleNoise::Nguyen, AngleNoise::Ahn}) {
    const char *name = law == AngleNoise::Nguyen ? "nguyen" : "ahn";
    // A frontal plane at four ranges (Intel's law plus the term at each pixel's incidence), then a plane at 0.6 m
    // turned by 20, 40 and 60 degrees.
    const std::vector<std::pair<double, double>> cases = {{0.3, 0},  {0.6, 0},  {0.9, 0}, {1.2, 0},
                                                          {0.6, 20}, {0.6, 40}, {0.6, 60}};
    for (const auto &[z, angleDeg] : cases) {
      D435Settings settings;
      settings.leftBand = settings.stereoShadow = false;
      settings.minRange = 0.2; // a frontal plane at 0.3 m reads either side of it
      settings.depthUnit = 1e-4;
      settings.angleNoise = law;
      settings.seed = 7;
      SimulatedD435 camera(turnedWall(z, angleDeg * deg), cam, settings);
      const D435Capture shot = camera.capture(vpHomogeneousMatrix(), false);
      const vpColVector n = wallNormal(angleDeg * deg);
      double sum2 = 0, law2 = 0;
      int count = 0;
      const ImageWindow w = centre(cam, 60);
      for (unsigned int v = w.v0; v < w.v1(); ++v)
        for (unsigned int u = w.u0; u < w.u1(); ++u) {
          const size_t i = static_cast<size_t>(v) * cam.width + u;
          const double zi = shot.ideal.depth[i];
          ASSERT_GT(shot.depth.mm[i], 0);
          vpColVector e = -1.0 * pointAt(cam, u, v, zi);
          e.normalize();
          const double theta = std::acos(std::min(1.0, std::abs(vpColVector::dotProd(e, n))));
          const double sigma = camera.model().sigma(zi, theta);
          const double err = 1e-4 * shot.depth.mm[i] - zi;
          sum2 += err * err / (sigma * sigma);
          law2 += sigma * sigma;
          ++count;
        }
      const double ratio = std::sqrt(sum2 / count);
      std::printf("angle noise %s at %.1f m, %2.0f deg: RMS %.3f mm, the law's %.3f mm, ratio %.3f\n", name, z,
                  angleDeg, 1e3 * ratio * std::sqrt(law2 / count), 1e3 * std::sqrt(law2 / count), ratio);
      EXPECT_NEAR(ratio, 1.0, 0.1) << name << " " << z << " m " << angleDeg << " deg";
    }
  }
  // Reproducible from the seed: the same seed gives the same frame, another seed another.
  D435Settings s;
  s.angleNoise = AngleNoise::Ahn;
  SimulatedD435 a(turnedWall(0.6, 40 * deg), cam, s), b(turnedWall(0.6, 40 * deg), cam, s);
  s.seed = 2;
  SimulatedD435 c(turnedWall(0.6, 40 * deg), cam, s);
  const DepthImage da = a.capture(vpHomogeneousMatrix(), false).depth;
  EXPECT_EQ(da.mm, b.capture(vpHomogeneousMatrix(), false).depth.mm);
  EXPECT_NE(da.mm, c.capture(vpHomogeneousMatrix(), false).depth.mm);
}

TEST(D435AngleNoise, HeldBeyondTheLawsFittedRangeAndNoDepthBeyondTheGrazingLimit)
{
  const CameraModel cam = d435Camera();
  // The term is the law up to 60 degrees (the range it was fitted on) and its 60-degree value beyond.
  const double intel = 0.08 / (424.2 * 0.05);
  const auto nguyen = [&](double z, double t) {
    return intel * z * z + 0.0001 / std::sqrt(z) * t * t / ((M_PI / 2 - t) * (M_PI / 2 - t));
  };
  D435Settings law;
  law.angleNoise = AngleNoise::Nguyen;
  const D435Model model(cam, law);
  for (double t : {0.0, 30.0, 50.0, 60.0})
    EXPECT_NEAR(model.sigma(0.6, t * deg), nguyen(0.6, t * deg), 1e-9) << t;
  for (double t : {61.0, 70.0, 80.0, 89.0})
    EXPECT_NEAR(model.sigma(0.6, t * deg), nguyen(0.6, 60 * deg), 1e-12) << t;

  // A plane turned by 75 degrees at 0.6 m: across the central 240 x 240 pixels the incidence runs from about 60 to
  // 90 degrees; every pixel beyond the limit has no depth, every one within reads (0.5 degree either side is left
  // out for the normals' 8 bits).
  D435Settings s = law;
  s.leftBand = s.stereoShadow = false;
  s.minRange = 0.1;
  SimulatedD435 camera(turnedWall(0.6, 75 * deg), cam, s);
  const D435Capture shot = camera.capture(vpHomogeneousMatrix(), false);
  const vpColVector n = wallNormal(75 * deg);
  int within = 0, beyond = 0, withinRead = 0, beyondRead = 0;
  const ImageWindow w = centre(cam, 120);
  for (unsigned int v = w.v0; v < w.v1(); ++v)
    for (unsigned int u = w.u0; u < w.u1(); ++u) {
      const size_t i = static_cast<size_t>(v) * cam.width + u;
      const double zi = shot.ideal.depth[i];
      if (zi <= 0)
        continue;
      vpColVector e = -1.0 * pointAt(cam, u, v, zi);
      e.normalize();
      const double theta = std::acos(std::min(1.0, std::abs(vpColVector::dotProd(e, n))));
      if (theta < s.grazingLimit - 0.5 * deg) {
        ++within;
        withinRead += shot.depth.mm[i] > 0;
      } else if (theta > s.grazingLimit + 0.5 * deg) {
        ++beyond;
        beyondRead += shot.depth.mm[i] > 0;
      }
    }
  std::printf("grazing limit 75 deg: %d of %d pixels within it read, %d of %d beyond it\n", withinRead, within,
              beyondRead, beyond);
  EXPECT_GT(within, 5000);
  EXPECT_GT(beyond, 5000);
  EXPECT_EQ(withinRead, within);
  EXPECT_EQ(beyondRead, 0);

  // A 50 mm bore seen frontally from 0.6 m: its side is at 85 degrees and more and reads no depth, the face and the
  // bottom read; at a limit of 90 degrees (none) the side reads.
  Scene bore = turnedWall(0.6, 0);
  Hole h;
  h.wMh = holeOnWall(bore.wall, 0.0, 0.0);
  bore.holes.push_back(h);
  for (double limit : {75.0, 90.0}) {
    D435Settings b = law;
    b.grazingLimit = limit * deg;
    SimulatedD435 c(bore, cam, b);
    const D435Capture a = c.capture(vpHomogeneousMatrix(), false);
    int side = 0, sideRead = 0, face = 0, faceRead = 0;
    for (size_t i = 0; i < a.depth.mm.size(); ++i) {
      if (a.ideal.depth[i] <= 0)
        continue;
      const bool onSide = std::abs(a.ideal.normal[3 * i + 2]) < 0.5;
      (onSide ? side : face) += 1;
      (onSide ? sideRead : faceRead) += a.depth.mm[i] > 0;
    }
    std::printf("bore at 0.6 m, grazing limit %.0f deg: %d of %d side pixels read, %d of %d face and bottom\n", limit,
                sideRead, side, faceRead, face);
    ASSERT_GT(side, 200);
    EXPECT_GT(faceRead, 0.9 * face); // but for the left band and the shadow
    if (limit < 90) {
      EXPECT_EQ(sideRead, 0);
    } else {
      EXPECT_GT(sideRead, side / 2);
    }
  }
}

TEST(D435Materials, DropoutAndWrongDepthFractionsFollowTheMaterialAtEachAngle)
{
  const CameraModel cam = d435Camera();
  const Material machined = materialPreset(MaterialPreset::Machined);
  for (double angleDeg : {0.0, 10.0, 30.0, 50.0}) {
    D435Settings off;
    off.leftBand = off.stereoShadow = false;
    off.seed = 3;
    D435Settings on = off;
    on.materialLayer = true;
    SimulatedD435 plain(turnedWall(0.45, angleDeg * deg), cam, off);
    SimulatedD435 metal(turnedWall(0.45, angleDeg * deg, machined), cam, on);
    const vpColVector n = wallNormal(angleDeg * deg);
    double expectedDrop = 0, expectedWrong = 0;
    int drop = 0, wrong = 0, count = 0;
    const ImageWindow w = centre(cam, 120);
    for (int frame = 0; frame < 3; ++frame) {
      const D435Capture a = plain.capture(vpHomogeneousMatrix(), false);
      const D435Capture b = metal.capture(vpHomogeneousMatrix(), false);
      for (unsigned int v = w.v0; v < w.v1(); ++v)
        for (unsigned int u = w.u0; u < w.u1(); ++u) {
          const size_t i = static_cast<size_t>(v) * cam.width + u;
          ASSERT_GT(a.depth.mm[i], 0);
          const MaterialPoint p =
              machined.at(bisectorAngle(pointAt(cam, u, v, a.ideal.depth[i]), n, on.projectorOffset));
          expectedDrop += p.dropout;
          expectedWrong += p.wrong;
          ++count;
          // The same noise draw on both frames: a wrong pixel reads deeper by the wrong depth (at least 5 mm).
          drop += b.depth.mm[i] == 0;
          wrong += b.depth.mm[i] > 0 && b.depth.mm[i] >= a.depth.mm[i] + 4;
        }
    }
    std::printf("machined at %2.0f deg: dropout %.4f (setting %.4f), wrong %.4f (setting %.4f) of %d pixels\n",
                angleDeg, double(drop) / count, expectedDrop / count, double(wrong) / count, expectedWrong / count,
                count);
    EXPECT_NEAR(drop / expectedDrop, 1.0, 0.1) << angleDeg;
    EXPECT_NEAR(wrong / expectedWrong, 1.0, 0.1) << angleDeg;
  }
}

TEST(D435Materials, TheBoresInsideIsInvalidOrReadsDeep)
{
  const CameraModel cam = d435Camera();
  for (MaterialPreset preset : {MaterialPreset::BoreInvalid, MaterialPreset::BoreDeep}) {
    const Material inside = materialPreset(preset);
    Scene s = turnedWall(0.5, 0);
    Hole h;
    h.wMh = holeOnWall(s.wall, 0.0, 0.0);
    h.diameter = 0.08;
    s.holes.push_back(h);
    Scene metalScene = s;
    metalScene.holes[0].boreMaterial = inside;
    D435Settings settings;
    settings.seed = 5;
    SimulatedD435 plain(s, cam, settings), metal(metalScene, cam, settings);
    EXPECT_FALSE(plain.model().settings().materialLayer);
    EXPECT_TRUE(metal.model().settings().materialLayer); // the scene's material turns it on
    int bore = 0, drop = 0, deep = 0;
    const D435Capture a = plain.capture(vpHomogeneousMatrix(), false);
    const D435Capture b = metal.capture(vpHomogeneousMatrix(), false);
    for (size_t i = 0; i < a.depth.mm.size(); ++i) {
      if (a.ideal.depth[i] < 0.505 || a.depth.mm[i] == 0) // the bore's side and bottom (0.65 m), not the face
        continue;
      ++bore;
      drop += b.depth.mm[i] == 0;
      deep += b.depth.mm[i] > 0 && b.depth.mm[i] > a.depth.mm[i];
    }
    const MaterialPoint p = inside.at(0);
    std::printf("%s: %d bore pixels, dropout %.3f (setting %.3f), deep %.3f (setting %.3f)\n", inside.name.c_str(),
                bore, double(drop) / bore, p.dropout, double(deep) / bore, p.wrong);
    ASSERT_GT(bore, 2000);
    EXPECT_NEAR(double(drop) / bore / p.dropout, 1.0, 0.1);
    if (p.wrong > 0) {
      EXPECT_NEAR(double(deep) / bore / p.wrong, 1.0, 0.1);
    }
  }
}

TEST(Chamfer, RenderedDepthIsTheCone)
{
  // A 5 x 45 deg chamfer seen along the axis from 0.3 m: about 7 pixels of cone round a 50 mm bore.
  const CameraModel cam = d435Camera();
  Scene s = turnedWall(0.3, 0);
  Hole h;
  h.wMh = holeOnWall(s.wall, 0.0, 0.0);
  h.chamfer.width = 0.005;
  h.chamferMaterial = materialPreset(MaterialPreset::Machined);
  s.holes.push_back(h);
  OsmesaRenderer r(s, cam);
  r.setSurfaceLayers(true);
  const IdealFrame f = r.render(vpHomogeneousMatrix(), false);
  int wrongMaterial = 0;
  const double D = 0.3, R = 0.025, w = 0.005;
  int onCone = 0;
  double worst = 0;
  for (unsigned int v = 0; v < cam.height; ++v)
    for (unsigned int u = 0; u < cam.width; ++u) {
      const vpColVector P = pointAt(cam, u, v, D); // where the ray crosses the face's plane
      const double rho = std::hypot(P[0], P[1]);
      if (rho < R + 0.3e-3 || rho > R + w - 0.3e-3)
        continue;
      // On the cone rho(depth) = R + w - depth, along the ray rho(depth) = rho (D + depth) / D.
      const double depth = (R + w - rho) / (1 + rho / D);
      const size_t i = static_cast<size_t>(v) * cam.width + u;
      worst = std::max(worst, std::abs(f.depth[i] - (D + depth)));
      wrongMaterial += (*f.materials)[f.material[i]].name != "machined";
      ++onCone;
    }
  std::printf("chamfer: %d pixels on the cone, worst depth error %.4f mm\n", onCone, worst * 1e3);
  EXPECT_GT(onCone, 1200); // a ring of radii 36 to 42 px
  EXPECT_LT(worst, 0.05e-3);
  EXPECT_EQ(wrongMaterial, 0); // the chamfer's own material, not the wall's
  EXPECT_EQ((*f.materials)[f.material[0]].name, "matte");
}
