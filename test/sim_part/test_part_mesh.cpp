// SPDX-License-Identifier: GPL-2.0-or-later
// A part's mesh: read from each format, checked into a closed solid, inside and outside, the hole frame.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <p2pvs/sim/PartMesh.h>
#include <p2pvs/sim/PartMeshIo.h>

#include "support/ErrorOf.h"

using namespace p2pvs;

namespace
{

using Vec3 = std::array<double, 3>;
using Faces = std::vector<std::vector<std::uint32_t>>;

//! A box [0, a] x [0, b] x [0, c] as 8 vertices and 6 quads wound outward.
void box(double a, double b, double c, std::vector<Vec3> &v, Faces &f)
{
  v = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
  f = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
}

std::string tmp(const std::string &name)
{
  const std::filesystem::path d = std::filesystem::temp_directory_path() / "p2pvs_test_part_mesh";
  std::filesystem::create_directories(d);
  return (d / name).string();
}

std::string errorOf(const std::vector<Vec3> &v, const Faces &f, MeshBuildOptions o = {})
{
  return test::errorOf<MeshError>([&] { buildTriangleMesh(v, f, o, "part.stl"); });
}

std::string loadError(const std::string &path, MeshBuildOptions o = {})
{
  try {
    loadTriangleMesh(path, o);
  } catch (const MeshError &e) {
    return e.what();
  }
  return "";
}

void writeText(const std::string &path, const std::string &text)
{
  std::ofstream(path, std::ios::binary) << text;
}

} // namespace

TEST(PartMesh, ABoxIsAClosedSolidOfItsVolume)
{
  std::vector<Vec3> v;
  Faces f;
  box(2, 3, 5, v, f);
  MeshBuildOptions o;
  o.scale = 1e-3;
  const TriangleMesh m = buildTriangleMesh(v, f, o, "box");
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(meshVolume(m), 30e-9, 1e-20);
  EXPECT_DOUBLE_EQ(m.bounds[4], 3e-3);
}

TEST(PartMesh, AMeshWoundInwardIsTurnedOutward)
{
  std::vector<Vec3> v;
  Faces f;
  box(1, 1, 1, v, f);
  for (auto &q : f)
    std::reverse(q.begin(), q.end());
  EXPECT_NEAR(meshVolume(buildTriangleMesh(v, f, {}, "box")), 1.0, 1e-12);
}

TEST(PartMesh, RepeatedVerticesAreMergedAsAnStlRepeatsThem)
{
  std::vector<Vec3> v, flat;
  Faces f, soup;
  box(1, 2, 3, v, f);
  for (const auto &q : f)
    for (std::size_t k = 1; k + 1 < q.size(); ++k) {
      const std::uint32_t n = static_cast<std::uint32_t>(flat.size());
      flat.push_back(v[q[0]]);
      flat.push_back(v[q[k]]);
      flat.push_back(v[q[k + 1]]);
      soup.push_back({n, n + 1, n + 2});
    }
  const TriangleMesh m = buildTriangleMesh(flat, soup, {}, "soup");
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_NEAR(meshVolume(m), 6.0, 1e-12);
}

TEST(PartMesh, BadMeshesAreErrorsNamingTheSource)
{
  std::vector<Vec3> v;
  Faces f;
  box(1, 1, 1, v, f);
  EXPECT_NE(errorOf({}, {}).find("part.stl: an empty mesh"), std::string::npos);
  auto nan = v;
  nan[5][1] = std::nan("");
  EXPECT_NE(errorOf(nan, f).find("vertex 5 is not finite"), std::string::npos);
  auto open = f;
  open.pop_back();
  EXPECT_NE(errorOf(v, open).find("not a closed 2-manifold: 4 open edges"), std::string::npos);
  auto flipped = f;
  std::reverse(flipped[0].begin(), flipped[0].end());
  EXPECT_NE(errorOf(v, flipped).find("wound the same way"), std::string::npos);
  // A fin: a third face on an edge of the box.
  auto fin = v;
  fin.push_back({0.5, -1, 0});
  auto finFaces = f;
  finFaces.push_back({0, 1, 8});
  finFaces.push_back({1, 0, 8});
  EXPECT_NE(errorOf(fin, finFaces).find("used by more than two triangles"), std::string::npos);
  auto index = f;
  index[2][1] = 99;
  EXPECT_NE(errorOf(v, index).find("face 2 uses vertex 99 of 8"), std::string::npos);
  MeshBuildOptions small;
  small.maxTriangles = 11;
  EXPECT_NE(errorOf(v, f, small).find("12 triangles, more than the limit of 11 (scene.part.max_triangles)"),
            std::string::npos);
  // Two faces back to back enclose nothing.
  EXPECT_NE(errorOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}}).find("no volume"), std::string::npos);
}

TEST(PartMeshIo, TheFourFormatsGiveTheSameSolid)
{
  std::vector<Vec3> v;
  Faces f;
  box(20, 30, 50, v, f);
  MeshBuildOptions mm;
  mm.scale = 1e-3;
  const TriangleMesh ref = buildTriangleMesh(v, f, mm, "box");
  writeBinaryStl(ref, tmp("box.stl"), 1e-3);
  std::string ascii = "solid box\n", obj, ply;
  for (const auto &t : ref.triangles) {
    ascii += "facet normal 0 0 0\nouter loop\n";
    for (std::uint32_t i : t) {
      char line[128];
      std::snprintf(line, sizeof line, "vertex %.9g %.9g %.9g\n", 1e3 * ref.vertices[i][0], 1e3 * ref.vertices[i][1],
                    1e3 * ref.vertices[i][2]);
      ascii += line;
    }
    ascii += "endloop\nendfacet\n";
  }
  ascii += "endsolid box\n";
  writeText(tmp("ascii.STL"), ascii);
  for (const Vec3 &p : v)
    obj += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  for (const auto &q : f) // quads: the reader's polygons are split into triangles
    obj += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " + std::to_string(q[2] + 1) + " " +
           std::to_string(q[3] + 1) + "\n";
  writeText(tmp("box.obj"), obj);
  ply = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3 &p : v)
    ply += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  for (const auto &q : f)
    ply += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
           std::to_string(q[3]) + "\n";
  writeText(tmp("box.ply"), ply);
  for (const char *name : {"box.stl", "ascii.STL", "box.obj", "box.ply"}) {
    SCOPED_TRACE(name);
    const TriangleMesh m = loadTriangleMesh(tmp(name), mm);
    EXPECT_EQ(m.vertices.size(), 8u);
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_NEAR(meshVolume(m), 20e-3 * 30e-3 * 50e-3, 1e-15);
    for (int i = 0; i < 6; ++i)
      EXPECT_DOUBLE_EQ(m.bounds[i], ref.bounds[i]);
  }
  // The unit scales exactly: the same file read in metres is 1000 times larger.
  EXPECT_NEAR(meshVolume(loadTriangleMesh(tmp("box.stl"), {})), 20.0 * 30.0 * 50.0, 1e-9);
}

TEST(PartMeshIo, BadFilesAreErrorsNamingTheFile)
{
  EXPECT_NE(loadError(tmp("none.stl")).find("none.stl: no such mesh file"), std::string::npos);
  writeText(tmp("empty.stl"), "");
  EXPECT_NE(loadError(tmp("empty.stl")).find("empty.stl: an empty file"), std::string::npos);
  writeText(tmp("text.stl"), "solid x\nthis is not a mesh\n");
  EXPECT_NE(loadError(tmp("text.stl")).find("text.stl: "), std::string::npos);
  writeText(tmp("text.ply"), "hello\n");
  EXPECT_NE(loadError(tmp("text.ply")).find("text.ply: not a mesh: expected not a PLY file"), std::string::npos);
  // What VTK's PLY reader would crash on is refused before it reads: a short line, an index out of range, a file
  // without its last newline (test/fuzz/seeds/part_mesh/vtk_ply_crash_*.bin).
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  writeText(tmp("tet.ply"), head + verts + "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n");
  EXPECT_EQ(loadError(tmp("tet.ply")), "");
  writeText(tmp("short.ply"), head + "0 0 0\n1 0\n0 1 0\n0 0 1\n" + "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n");
  EXPECT_NE(loadError(tmp("short.ply")).find("vertex line 2 with a number for each property"), std::string::npos);
  writeText(tmp("index.ply"), head + verts + "3 0 2 1\n3 0 1 3\n3 1 2 9\n3 2 0 3\n");
  EXPECT_NE(loadError(tmp("index.ply")).find("PLY face 3 with vertex indices below 4"), std::string::npos);
  writeText(tmp("end.ply"), head + verts + "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3");
  EXPECT_NE(loadError(tmp("end.ply")).find("last line ends with a newline"), std::string::npos);
  writeText(tmp("box.step"), "ISO-10303-21;\n");
  EXPECT_NE(loadError(tmp("box.step")).find("a mesh file ends in .stl, .obj or .ply"), std::string::npos);
  std::vector<Vec3> v;
  Faces f;
  box(1, 1, 1, v, f);
  writeBinaryStl(buildTriangleMesh(v, f, {}, "box"), tmp("twelve.stl"));
  MeshBuildOptions small;
  small.maxTriangles = 10;
  EXPECT_NE(loadError(tmp("twelve.stl"), small).find("12 triangles, more than the limit of 10"), std::string::npos);
  // A header that claims millions of triangles in a short file: the reader finds them missing.
  std::string lie(84, '\0');
  lie[80] = '\x40';
  lie[82] = '\x0f'; // 983104 triangles
  writeText(tmp("lie.stl"), lie);
  EXPECT_FALSE(loadError(tmp("lie.stl")).empty());
  // Larger than the triangle limit can take, whatever the format.
  writeText(tmp("big.obj"), std::string(4096 + 400 * 10 + 1, '#'));
  EXPECT_NE(loadError(tmp("big.obj"), small).find("bytes, more than 10 triangles"), std::string::npos);
}

TEST(PartGeometry, InsideIsTheSolidAndOutsideIsNot)
{
  std::vector<Vec3> v;
  Faces f;
  box(1, 2, 3, v, f);
  const TriangleMesh m = buildTriangleMesh(v, f, {}, "box");
  EXPECT_TRUE(insidePart(m, {0.5, 1.0, 1.5}));
  EXPECT_TRUE(insidePart(m, {0.999, 0.001, 2.999}));
  EXPECT_FALSE(insidePart(m, {1.001, 1.0, 1.5}));
  EXPECT_FALSE(insidePart(m, {0.5, -0.001, 1.5}));
  EXPECT_FALSE(insidePart(m, {5, 5, 5}));
  // Without the bounds (a hand-made mesh), the answer is the same.
  TriangleMesh noBounds = m;
  noBounds.bounds = TriangleMesh{}.bounds;
  EXPECT_TRUE(insidePart(noBounds, {0.5, 1.0, 1.5}));
  EXPECT_FALSE(insidePart(noBounds, {0.5, 1.0, 3.5}));
}

TEST(PartGeometry, TheHoleFrameIsRightHandedWithItsAxisAndCentre)
{
  for (const Vec3 &axis : {Vec3{0, 0, 1}, Vec3{0.3, -0.2, 0.9}, Vec3{1, 0, 0}, Vec3{-1, 0.1, 0}}) {
    const vpHomogeneousMatrix M = partHoleFrame({0.1, 0.2, 0.3}, axis);
    const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    for (unsigned int i = 0; i < 3; ++i)
      EXPECT_NEAR(M[i][2], axis[i] / n, 1e-15);
    const vpRotationMatrix R = M.getRotationMatrix();
    // det R = x . (y x z) = 1: right-handed.
    const vpColVector x = R.getCol(0), y = R.getCol(1), z = R.getCol(2);
    EXPECT_NEAR(vpColVector::dotProd(x, vpColVector::crossProd(y, z)), 1.0, 1e-12);
    EXPECT_TRUE(M.getRotationMatrix().isARotationMatrix(1e-12));
    EXPECT_DOUBLE_EQ(M[1][3], 0.2);
  }
  // x_h is x_p across the axis.
  const vpHomogeneousMatrix M = partHoleFrame({0, 0, 0}, {0, 0.5, 1});
  EXPECT_NEAR(M[0][0], 1.0, 1e-15);
  EXPECT_THROW(partHoleFrame({0, 0, 0}, {0, 0, 0}), std::invalid_argument);
}
