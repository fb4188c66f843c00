// The model's parts (LoadParams::partsBy): OBJ materials with their mtllib colours,
// groups and objects, PLY face colours in ASCII and binary, and what happens to parts
// of dropped faces.

#include <gtest/gtest.h>

#include <omp.h>

#include <cstring>

#include "hatch/mesh/load.h"
#include "mesh_files.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

using test::writeText;

// Four triangles side by side along x: triangle k spans x in [2k, 2k + 1].
const char* kVertices =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
    "v 2 0 0\nv 3 0 0\nv 2 1 0\n"
    "v 4 0 0\nv 5 0 0\nv 4 1 0\n"
    "v 6 0 0\nv 7 0 0\nv 6 1 0\n";

std::vector<std::string> names(const TriangleSoup& s) {
  std::vector<std::string> out;
  for (const MeshPart& p : s.parts) out.push_back(p.name);
  return out;
}

TriangleSoup load(const std::string& path, PartsBy by) {
  LoadParams params;
  params.partsBy = by;
  return loadMesh(path, nullptr, params);
}

TEST(MeshParts, ObjMaterialsGroupsAndColours) {
  const std::string dir = test::tempDir("mesh-parts");
  writeText(dir + "/m.mtl", "newmtl wood\nKd 0.5 0.25 0\nnewmtl metal\nKa 1 1 1\n");
  writeText(dir + "/m.obj", std::string("mtllib m.mtl\n") + kVertices +
                                "f 1 2 3\n"                         // before any usemtl / g: default
                                "o body\ng top\nusemtl wood\nf 4 5 6\n"
                                "g bottom\nusemtl metal\nf 7 8 9\n"
                                "usemtl wood\nf 10 11 12\n"
                                "usemtl unused\n");  // no face after it: no part
  const TriangleSoup m = load(dir + "/m.obj", PartsBy::Material);
  EXPECT_EQ(names(m), (std::vector<std::string>{"default", "wood", "metal"}));
  EXPECT_EQ(m.triangleParts, (std::vector<int>{0, 1, 2, 1}));
  EXPECT_TRUE(m.parts[1].hasColor);
  EXPECT_EQ(m.parts[1].color, Vec3(0.5, 0.25, 0));
  EXPECT_FALSE(m.parts[2].hasColor);  // metal has no Kd
  const TriangleSoup g = load(dir + "/m.obj", PartsBy::Group);
  EXPECT_EQ(names(g), (std::vector<std::string>{"default", "top", "bottom"}));
  EXPECT_EQ(g.triangleParts, (std::vector<int>{0, 1, 2, 2}));
  // By colour: wood's Kd; metal has none and joins the default part
  const TriangleSoup c = load(dir + "/m.obj", PartsBy::Color);
  EXPECT_EQ(names(c), (std::vector<std::string>{"default", "#804000"}));
  EXPECT_EQ(c.triangleParts, (std::vector<int>{0, 1, 0, 1}));
  // No parts asked for: nothing filled
  EXPECT_TRUE(loadMesh(dir + "/m.obj").triangleParts.empty());
  // Objects make the groups where a file has no g
  writeText(dir + "/o.obj", std::string(kVertices) + "o a\nf 1 2 3\nf 4 5 6\no b\nf 7 8 9\nf 10 11 12\n");
  const TriangleSoup o = load(dir + "/o.obj", PartsBy::Group);
  EXPECT_EQ(names(o), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(o.triangleParts, (std::vector<int>{0, 0, 1, 1}));
}

// A file of a megabyte and more is scanned in pieces, one per thread: its materials,
// groups and objects are the same with one thread and two.
TEST(MeshParts, LargeObjHasTheSamePartsWithOneAndTwoThreads) {
  const std::string dir = test::tempDir("mesh-parts-large");
  writeText(dir + "/m.mtl", "newmtl wood\nKd 0.5 0.25 0\nnewmtl metal\nKd 0.1 0.1 0.1\n");
  std::string obj = "mtllib m.mtl\n";
  const int quads = 40000;  // strips of two triangles, about 1.9 MB
  for (int k = 0; k <= quads; ++k) obj += "v " + std::to_string(k) + " 0 0\nv " + std::to_string(k) + " 1 0.5\n";
  for (int k = 0; k < quads; ++k) {
    if (k % 9000 == 0) obj += k % 18000 == 0 ? "o part" + std::to_string(k) + "\nusemtl wood\n" : "usemtl metal\n";
    if (k % 7000 == 0) obj += "g strip" + std::to_string(k / 7000) + "\n";
    const int a = 2 * k + 1;
    obj += "f " + std::to_string(a) + " " + std::to_string(a + 2) + " " + std::to_string(a + 3) + "\nf " +
           std::to_string(a) + " " + std::to_string(a + 3) + " " + std::to_string(a + 1) + "\n";
  }
  ASSERT_GT(obj.size(), size_t(1) << 20);
  writeText(dir + "/m.obj", obj);
  for (PartsBy by : {PartsBy::Material, PartsBy::Group, PartsBy::Color}) {
    omp_set_num_threads(1);
    const TriangleSoup one = load(dir + "/m.obj", by);
    omp_set_num_threads(2);
    const TriangleSoup two = load(dir + "/m.obj", by);
    EXPECT_EQ(names(one), names(two));
    EXPECT_EQ(one.triangleParts, two.triangleParts);
    EXPECT_GE(one.parts.size(), 2u);
  }
  omp_set_num_threads(omp_get_num_procs());
  // The groups by name, in file order, each over its 7000 quads.
  const TriangleSoup g = load(dir + "/m.obj", PartsBy::Group);
  ASSERT_EQ(names(g).size(), 6u);
  EXPECT_EQ(names(g).back(), "strip5");
  EXPECT_EQ(g.triangleParts[2 * 7000 * 3], 3);
}

TEST(MeshParts, DroppedFacesTakeTheirPartsWithThemAndOthersKeepTheirs) {
  const std::string dir = test::tempDir("mesh-parts");
  writeText(dir + "/d.obj", std::string(kVertices) +
                                "usemtl a\nf 1 2 3\nusemtl flat\nf 4 4 5\n"  // degenerate: part 'flat' goes
                                "usemtl b\nf 1 2 3\nf 7 8 9\nf 10 11 12\n");  // a duplicate of a's, two more
  const TriangleSoup d = load(dir + "/d.obj", PartsBy::Material);
  EXPECT_EQ(names(d), (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(d.triangleParts.size(), d.triangles.size());
  EXPECT_EQ(d.triangleParts, (std::vector<int>{0, 1, 1}));
  // A format without parts: one part, every triangle in it
  const TriangleSoup off = load(test::dataPath("chair.off"), PartsBy::Material);
  EXPECT_EQ(names(off), std::vector<std::string>{"default"});
  EXPECT_EQ(off.triangleParts, std::vector<int>(off.triangles.size(), 0));
}

std::string plyHeader(const char* format, const char* colorType, int faces) {
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex 6\nproperty float x\nproperty float y\n" +
         "property float z\nelement face " + std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nproperty " + colorType + " red\nproperty " + colorType +
         " green\nproperty " + colorType + " blue\nproperty float quality\nend_header\n";
}

TEST(MeshParts, PlyFaceColoursAsciiAndBinary) {
  const std::string dir = test::tempDir("mesh-parts");
  const float v[6][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {2, 1, 0}};
  writeText(dir + "/a.ply", plyHeader("ascii", "uchar", 3) +
                                "0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 0\n2 1 0\n"
                                "3 0 1 2 255 0 0 0.5\n3 3 4 5 0 0 255 1\n3 2 1 0 255 0 0 2\n");
  const TriangleSoup a = load(dir + "/a.ply", PartsBy::Color);
  EXPECT_EQ(names(a), (std::vector<std::string>{"#ff0000", "#0000ff"}));
  EXPECT_EQ(a.triangleParts, (std::vector<int>{0, 1}));  // the third face is a duplicate
  EXPECT_EQ(a.parts[1].color, Vec3(0, 0, 1));
  // Binary little-endian, float colours in [0, 1]
  std::string bin = plyHeader("binary_little_endian", "float", 2);
  auto put = [&](const void* p, size_t n) { bin.append(static_cast<const char*>(p), n); };
  for (const auto& p : v) put(p, 12);
  const float colors[2][4] = {{0, 1, 0, 7}, {1, 1, 0, 8}};  // rgb, quality
  for (int f = 0; f < 2; ++f) {
    const unsigned char n = 3;
    const int idx[3] = {3 * f, 3 * f + 1, 3 * f + 2};
    put(&n, 1);
    put(idx, 12);
    put(colors[f], 16);
  }
  writeText(dir + "/b.ply", bin);
  const TriangleSoup b = load(dir + "/b.ply", PartsBy::Color);
  EXPECT_EQ(names(b), (std::vector<std::string>{"#00ff00", "#ffff00"}));
  EXPECT_EQ(b.triangleParts, (std::vector<int>{0, 1}));
  EXPECT_EQ(b.positions.size(), 6u);
  EXPECT_EQ(b.positions[4], Vec3(3, 0, 0));  // the colours did not disturb the vertices
  // By material, a PLY has one part
  EXPECT_EQ(names(load(dir + "/b.ply", PartsBy::Material)), std::vector<std::string>{"default"});
}

}  // namespace
}  // namespace hatch
