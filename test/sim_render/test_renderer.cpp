// SPDX-License-Identifier: GPL-2.0-or-later
#include <cmath>
#include <iostream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <p2pvs/sim/D435.h>
#include <p2pvs/sim/OsmesaRenderer.h>

#include "RenderTestGeometry.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

const double deg = M_PI / 180.0;

float depthAt(const IdealFrame &f, unsigned int u, unsigned int v)
{
  return f.depth[static_cast<size_t>(v) * f.width + u];
}

void expectPlane(const CameraModel &cam, const vpHomogeneousMatrix &wMc)
{
  // Wide enough that grazing rays at the frame's edge still meet it before the far plane.
  OsmesaRenderer renderer(wallScene(false, 0, 0, 30.0), cam);
  const IdealFrame f = renderer.render(wMc);
  double worst = 0;
  size_t hits = 0;
  for (unsigned int v = 0; v < cam.height; ++v)
    for (unsigned int u = 0; u < cam.width; ++u) {
      const double z = planeHit(pixelRay(cam, wMc, u, v));
      ASSERT_GT(z, 0) << "the test wants the plane to fill the frame";
      worst = std::max(worst, std::fabs(depthAt(f, u, v) - z));
      ++hits;
    }
  EXPECT_EQ(hits, static_cast<size_t>(cam.width) * cam.height);
  std::cout << "  plane at " << wMc.getTranslationVector().t() << ": worst depth error " << 1e3 * worst << " mm over "
            << hits << " px\n";
  EXPECT_LT(worst, 0.5e-3) << "worst depth error (m)";
}

} // namespace

TEST(OsmesaRenderer, RunsOnLlvmpipe)
{
  OsmesaRenderer renderer(wallScene(false), d435Camera());
  EXPECT_NE(renderer.glRenderer().find("llvmpipe"), std::string::npos) << renderer.glRenderer();
}

TEST(OsmesaRenderer, FrontoParallelPlaneDepthIsExact)
{
  expectPlane(d435Camera(), facing(0.9));
}

TEST(OsmesaRenderer, TiltedPlaneDepthIsExactAtSeveralDistances)
{
  expectPlane(d435Camera(), facing(0.6, 0.05, -0.02, 10 * deg, -20 * deg));
  expectPlane(d435Camera(), facing(1.5, -0.2, 0.1, -15 * deg, 25 * deg));
  expectPlane(d435Camera(D435Mode::Depth640x480), facing(2.8, 0.0, 0.0, 5 * deg, 30 * deg));
}

TEST(OsmesaRenderer, AKnownPointProjectsWhereTheIntrinsicsSay)
{
  const CameraModel cam = d435Camera();
  const vpHomogeneousMatrix wMc = facing(1.0);
  // Thin plates parallel to the image plane: their images are squares centred on the projection of their centre.
  const double X[] = {0.0, 0.31, -0.27, 0.12}, Y[] = {0.0, 0.17, -0.2, -0.05}, Z[] = {0.8, 0.7, 0.6, 0.5};
  for (int k = 0; k < 4; ++k) {
    Scene s = wallScene(false);
    Primitive plate;
    plate.wMp = vpHomogeneousMatrix(X[k], Y[k], -1.0 + Z[k], 0, 0, 0);
    plate.sizeX = plate.sizeY = 0.03;
    plate.sizeZ = 0.0005;
    s.clutter.push_back(plate);
    OsmesaRenderer renderer(s, cam);
    const IdealFrame f = renderer.render(wMc);
    double su = 0, sv = 0, n = 0;
    for (unsigned int v = 0; v < f.height; ++v)
      for (unsigned int u = 0; u < f.width; ++u)
        if (depthAt(f, u, v) < 0.95) {
          su += u;
          sv += v;
          n += 1;
        }
    const double zFront = Z[k] - 0.5 * plate.sizeZ;
    ASSERT_GT(n, 50);
    EXPECT_NEAR(su / n, cam.intrinsics.get_px() * X[k] / zFront + cam.intrinsics.get_u0(), 0.5) << "plate " << k;
    EXPECT_NEAR(sv / n, cam.intrinsics.get_py() * Y[k] / zFront + cam.intrinsics.get_v0(), 0.5) << "plate " << k;
    // And the plate's pixel count is its projected area.
    const double side = cam.intrinsics.get_px() * plate.sizeX / zFront;
    EXPECT_NEAR(n, side * side, 2 * 2 * side) << "plate " << k;
  }
}

TEST(OsmesaRenderer, HoleIsDeeperThanTheWallByItsGeometry)
{
  const CameraModel cam = d435Camera();
  const double D = 0.9;
  const Hole hole = wallScene(true).holes[0];
  const double r = 0.5 * hole.diameter, L = hole.depth;
  for (double offset : {0.0, 0.04}) {
    Scene s = wallScene(true, offset, -offset);
    OsmesaRenderer renderer(s, cam);
    const vpHomogeneousMatrix wMc = facing(D);
    const IdealFrame f = renderer.render(wMc);
    double worst = 0;
    for (unsigned int v = 0; v < cam.height; ++v)
      for (unsigned int u = 0; u < cam.width; ++u) {
        const double z = wallWithBoreHit(pixelRay(cam, wMc, u, v), offset, -offset, r, L);
        // Pixels on the mouth's and the bottom's rims depend on the polygon: skip where a neighbour disagrees.
        const double zl = wallWithBoreHit(pixelRay(cam, wMc, u - 1, v), offset, -offset, r, L);
        const double zr = wallWithBoreHit(pixelRay(cam, wMc, u + 1, v), offset, -offset, r, L);
        const double zu = wallWithBoreHit(pixelRay(cam, wMc, u, v - 1), offset, -offset, r, L);
        const double zd = wallWithBoreHit(pixelRay(cam, wMc, u, v + 1), offset, -offset, r, L);
        if (std::fabs(zl - z) > 0.01 || std::fabs(zr - z) > 0.01 || std::fabs(zu - z) > 0.01 ||
            std::fabs(zd - z) > 0.01)
          continue;
        worst = std::max(worst, std::fabs(depthAt(f, u, v) - z));
      }
    EXPECT_LT(worst, 0.5e-3) << "offset " << offset;
    // Looking into the bore's mouth from its axis, the centre pixel sees the bottom.
    const double uc = cam.intrinsics.get_px() * offset / D + cam.intrinsics.get_u0();
    const double vc = cam.intrinsics.get_py() * -offset / D + cam.intrinsics.get_v0();
    EXPECT_NEAR(depthAt(f, std::lround(uc), std::lround(vc)), D + L, 0.5e-3);
    // The mouth is a circle parallel to the image: its image diameter is fx D / z; every ray through it goes deeper.
    int inside = 0;
    for (unsigned int u = 0; u < cam.width; ++u)
      inside += depthAt(f, u, std::lround(vc)) > D + 1e-3;
    EXPECT_NEAR(inside, cam.intrinsics.get_px() * hole.diameter / D, 1.0) << "offset " << offset;
  }
}

TEST(OsmesaRenderer, TiltedBoreSeenAlongItsAxis)
{
  const CameraModel cam = d435Camera();
  Scene s = wallScene(false);
  Hole h;
  h.wMh = holeOnWall(s.wall, 0.1, 0.05, 12 * deg, -8 * deg);
  s.holes.push_back(h);
  OsmesaRenderer renderer(s, cam);
  // The camera on the bore's axis, 0.7 m out, looking down it: the centre pixel sees the bottom centre.
  const vpHomogeneousMatrix wMc = h.wMh * vpHomogeneousMatrix(0, 0, -0.7, 0, 0, 0);
  const IdealFrame f = renderer.render(wMc);
  EXPECT_NEAR(depthAt(f, 424, 240), 0.7 + h.depth, 0.5e-3);
}

TEST(OsmesaRenderer, SeesNothingWithTheWallBehind)
{
  OsmesaRenderer renderer(wallScene(true), d435Camera());
  const IdealFrame f = renderer.render(facing(0.9, 0, 0, 0, M_PI));
  for (float z : f.depth)
    ASSERT_EQ(z, 0.0f);
}

TEST(OsmesaRenderer, SeesNothingFromInsideTheWall)
{
  OsmesaRenderer renderer(wallScene(true, 0.2, 0.0), d435Camera());
  // Deep inside, just behind the front face looking out (closer than the near plane), and looking sideways.
  for (const vpHomogeneousMatrix &wMc :
       {facing(-0.15), facing(-0.005, 0, 0, 0, M_PI), facing(-0.1, -0.1, 0.0, 0, 0.5 * M_PI), facing(-0.29)}) {
    const IdealFrame f = renderer.render(wMc);
    size_t nonZero = 0;
    for (float z : f.depth)
      nonZero += z != 0.0f;
    EXPECT_EQ(nonZero, 0u) << wMc;
  }
}

TEST(OsmesaRenderer, ClippedFrontFacesDoNotLetTheCameraSeeThroughMatter)
{
  // 1 cm from the wall the front face is inside the near plane: the rays go on into the slab and meet only back
  // faces (the slab's back, the bore from outside), which read as no depth rather than as a far surface.
  OsmesaRenderer renderer(wallScene(true, 0.05, 0.0), d435Camera());
  const IdealFrame f = renderer.render(facing(0.01));
  for (float z : f.depth)
    ASSERT_EQ(z, 0.0f);
}

TEST(OsmesaRenderer, ACameraInTheBoreSeesItsBottom)
{
  OsmesaRenderer renderer(wallScene(true), d435Camera());
  const IdealFrame f = renderer.render(facing(-0.05));
  EXPECT_NEAR(depthAt(f, 424, 240), 0.1, 0.5e-3);
}

TEST(OsmesaRenderer, ExtrasMoveWithoutRemeshing)
{
  OsmesaRenderer renderer(wallScene(false), d435Camera());
  Primitive link;
  link.shape = Primitive::Shape::Cylinder;
  link.sizeX = link.sizeY = 0.1;
  link.sizeZ = 0.5;
  for (double z : {-0.5, -0.3}) {
    link.wMp = vpHomogeneousMatrix(0, 0, z, 0, 0, 0);
    renderer.setExtras({link});
    const IdealFrame f = renderer.render(facing(1.0));
    // Seen end-on, the cylinder's near cap is at z_w = z - 0.25, i.e. 1 + z - 0.25 from the camera.
    EXPECT_NEAR(depthAt(f, 424, 240), 1.0 + z - 0.25, 0.5e-3);
  }
}

TEST(OsmesaRenderer, FloorIsAPlaneSeenFromAbove)
{
  Scene s = wallScene(false);
  s.floor.enabled = true;
  // World y is down here: the floor's up axis z_f is -y_w, its plane 0.5 m below the camera.
  s.floor.wMf = vpHomogeneousMatrix(0, 0.5, -1, 0.5 * M_PI, 0, 0);
  OsmesaRenderer renderer(s, d435Camera());
  const vpHomogeneousMatrix wMc = facing(1.0);
  const IdealFrame f = renderer.render(wMc);
  for (unsigned int v : {300u, 460u, 479u}) {
    const double yBar = (v - 240.0) / 424.2;
    const double expected = std::min(1.0, 0.5 / yBar); // the floor until the wall (1 m ahead) hides it
    EXPECT_NEAR(depthAt(f, 424, v), expected, 0.5e-3) << "row " << v;
  }
  // From below, the floor is the inside of matter.
  EXPECT_TRUE(insideSolid(s, vpTranslationVector(0, 0.6, -1)));
}

TEST(OsmesaRenderer, TwoRenderersInterleaveInOneThread)
{
  OsmesaRenderer nearWall(wallScene(false), d435Camera());
  OsmesaRenderer farWall(wallScene(false), d435Camera(D435Mode::Depth640x480));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(depthAt(nearWall.render(facing(0.5)), 424, 240), 0.5, 0.5e-3);
    EXPECT_NEAR(depthAt(farWall.render(facing(2.0)), 320, 240), 2.0, 0.5e-3);
  }
}

TEST(OsmesaRenderer, OneRendererPerThreadRunsInParallel)
{
  // A campaign on a thread pool gives each worker its own renderer (an OSMesa context is current per thread).
  std::vector<double> seen(4, 0.0);
  std::vector<std::thread> workers;
  for (int k = 0; k < 4; ++k)
    workers.emplace_back([k, &seen] {
      OsmesaRenderer renderer(wallScene(false), d435Camera(D435Mode::Depth640x480));
      for (int i = 0; i < 5; ++i)
        seen[k] = depthAt(renderer.render(facing(0.5 + 0.25 * k)), 320, 240);
    });
  for (std::thread &w : workers)
    w.join();
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(seen[k], 0.5 + 0.25 * k, 0.5e-3) << "worker " << k;
}

namespace
{
//! Pixels where a culled frame differs from the full one, and those of them where the full frame read no depth.
struct CullDiff {
  size_t differ = 0, fullSawBackFace = 0;
};
CullDiff cullDiff(const IdealFrame &full, const IdealFrame &culled)
{
  CullDiff d;
  for (size_t i = 0; i < full.depth.size(); ++i)
    if (full.depth[i] != culled.depth[i] || full.rgb[3 * i] != culled.rgb[3 * i] ||
        full.rgb[3 * i + 1] != culled.rgb[3 * i + 1] || full.rgb[3 * i + 2] != culled.rgb[3 * i + 2]) {
      ++d.differ;
      d.fullSawBackFace += full.depth[i] == 0.0f && culled.depth[i] > 0.0f;
    }
  return d;
}
} // namespace

TEST(OsmesaRenderer, CullingBackFacesKeepsThePictureOfClosedShapesSeenFromOutside)
{
  // A box and a tilted cylinder before the wall, seen from outside: a culled render is the full one pixel for pixel,
  // depth and colour, whole and in a window, but where the full render let a back face win a depth tie along a
  // silhouette (it reads no depth there, black): a few pixels, where the culled one sees the front face.
  Scene s = wallScene(true);
  Primitive box, cyl;
  box.wMp = vpHomogeneousMatrix(0.08, -0.05, -0.3, 0.3, 0.4, 0.1);
  box.sizeX = 0.1;
  box.sizeY = 0.06;
  box.sizeZ = 0.2;
  cyl.shape = Primitive::Shape::Cylinder;
  cyl.wMp = vpHomogeneousMatrix(-0.1, 0.04, -0.2, 0.2, 0.9, 0);
  cyl.sizeX = cyl.sizeY = 0.05;
  cyl.sizeZ = 0.3;
  s.extras = {box, cyl};
  const CameraModel cam = d435Camera();
  OsmesaRenderer all(s, cam), culled(s, cam, FaceCulling::backFaces);
  for (const vpHomogeneousMatrix &wMc : {facing(1.0), facing(0.8, 0.05, -0.03, 0.1, 0.2)}) {
    const IdealFrame a = all.render(wMc, true), b = culled.render(wMc, true);
    size_t onShapes = 0;
    for (size_t i = 0; i < a.depth.size(); ++i)
      onShapes += a.depth[i] > 0 && a.depth[i] < 0.95f;
    EXPECT_GT(onShapes, 2000u) << "the test needs the shapes in the picture";
    const CullDiff d = cullDiff(a, b);
    EXPECT_EQ(d.differ, d.fullSawBackFace);
    EXPECT_LT(d.differ, onShapes / 200);
    const ImageWindow w{200, 100, 300, 250};
    IdealFrame aw, bw;
    all.render(wMc, w, aw, true);
    culled.render(wMc, w, bw, true);
    const CullDiff dw = cullDiff(aw, bw);
    EXPECT_EQ(dw.differ, dw.fullSawBackFace);
    EXPECT_LE(dw.differ, d.differ);
  }
  // A camera 1 cm before a face of the box, looking in: the near plane clips that face, and the box's far side is
  // seen from behind. All faces drawn, that reads no depth; culled, the wall behind shows: the option is no no-op.
  const vpHomogeneousMatrix atFace = box.wMp * vpHomogeneousMatrix(0, 0, -0.5 * box.sizeZ - 0.01, 0, 0, 0);
  ASSERT_FALSE(insideSolid(s, atFace.getTranslationVector()));
  const IdealFrame a = all.render(atFace, false), b = culled.render(atFace, false);
  EXPECT_EQ(depthAt(a, 424, 240), 0.0f);
  EXPECT_GT(depthAt(b, 424, 240), 0.05f);
}

TEST(OsmesaRenderer, DepthAndColourRendersOfTwoRenderersInterleaveUnchanged)
{
  // One renderer's depth-only frames between another's colour frames (the loop's sensor and the video's views):
  // each reads what it reads alone.
  OsmesaRenderer depthOnly(wallScene(true), d435Camera()),
      coloured(wallScene(true), d435Camera(D435Mode::Depth640x480));
  const vpHomogeneousMatrix p = facing(0.7, 0.02, 0.01, 0.05, -0.04), q = facing(1.1, -0.03, 0.02, -0.1, 0.05);
  const IdealFrame d0 = depthOnly.render(p, false), c0 = coloured.render(q, true);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(coloured.render(q, true).rgb == c0.rgb);
    EXPECT_TRUE(depthOnly.render(p, false).depth == d0.depth);
  }
  OsmesaRenderer alone(wallScene(true), d435Camera(D435Mode::Depth640x480));
  const IdealFrame c1 = alone.render(q, true);
  EXPECT_TRUE(c1.rgb == c0.rgb);
  EXPECT_TRUE(c1.depth == c0.depth);
}
