// loadMesh on generated fixtures, written in every format and read back.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <omp.h>

#include "hatch/core/error.h"
#include "hatch/mesh/load.h"
#include "mesh_files.h"
#include "support/mesh_suite.h"

namespace hatch::test {
namespace {

// The formats that keep vertex indices (STL stores corners, not indices).
struct IndexedFormat {
  const char* name;
  const char* ext;
  std::string (*bytes)(const std::vector<Vec3>&, const Polygons&);
};

std::string plyLE(const std::vector<Vec3>& v, const Polygons& f) { return plyBinaryBytes(v, f, false); }
std::string plyBE(const std::vector<Vec3>& v, const Polygons& f) { return plyBinaryBytes(v, f, true); }
std::string objAbs(const std::vector<Vec3>& v, const Polygons& f) { return objText(v, f, false); }
std::string objRel(const std::vector<Vec3>& v, const Polygons& f) { return objText(v, f, true); }

const std::vector<IndexedFormat>& indexedFormats() {
  static const std::vector<IndexedFormat> formats = {
      {"obj", ".obj", objAbs}, {"obj_relative", ".obj", objRel}, {"off", ".off", offText},
      {"ply_ascii", ".ply", plyAsciiText}, {"ply_le", ".ply", plyLE}, {"ply_be", ".ply", plyBE}};
  return formats;
}

std::string writeFixture(const std::string& dir, const std::string& name, const std::string& bytes) {
  std::string path = (std::filesystem::path(dir) / name).string();
  writeText(path, bytes);
  return path;
}

// Every triangle of `expected`, with the same indices in the same order, and the same positions.
void expectSameSoup(const TriangleSoup& expected, const TriangleSoup& got, const std::string& what) {
  ASSERT_EQ(got.positions.size(), expected.positions.size()) << what;
  ASSERT_EQ(got.triangles.size(), expected.triangles.size()) << what;
  for (size_t i = 0; i < expected.positions.size(); ++i)
    ASSERT_EQ(got.positions[i], expected.positions[i]) << what << " vertex " << i;
  for (size_t t = 0; t < expected.triangles.size(); ++t)
    ASSERT_EQ(got.triangles[t], expected.triangles[t]) << what << " face " << t;
}

TEST(LoadMesh, RoundTripKeepsIndicesAndExactPositionsInIndexedFormats) {
  const std::string dir = tempDir("mesh-roundtrip");
  for (const NamedMesh& m :
       {NamedMesh{"icosphere", icosphere(2), true}, NamedMesh{"torus", torus(1.0, 0.35, 12, 8), true},
        NamedMesh{"non_manifold", nonManifold(), false}, NamedMesh{"soup", toSoup(icosphere(2)), false}}) {
    for (const IndexedFormat& f : indexedFormats()) {
      const std::string path =
          writeFixture(dir, m.name + "_" + f.name + f.ext, f.bytes(m.soup.positions, polygonsOf(m.soup)));
      LoadReport r;
      TriangleSoup got = loadMesh(path, &r);
      expectSameSoup(m.soup, got, m.name + " as " + f.name);
      EXPECT_EQ(r.verticesRead, m.soup.positions.size());
      EXPECT_EQ(r.facesRead, m.soup.triangles.size());
      EXPECT_EQ(r.degenerateDropped + r.duplicateDropped + r.polygonsTriangulated, 0u);
    }
  }
}

// Corner positions of each triangle, as floats (STL's precision).
std::vector<std::array<Vec3, 3>> cornersAsFloat(const TriangleSoup& s) {
  std::vector<std::array<Vec3, 3>> out;
  for (const Tri& t : s.triangles) {
    std::array<Vec3, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = s.positions[t[k]].cast<float>().cast<double>();
    out.push_back(c);
  }
  return out;
}

TEST(LoadMesh, StlAsciiAndBinaryKeepEveryTriangleInOrderAndShareEqualPositions) {
  const std::string dir = tempDir("mesh-stl");
  for (const NamedMesh& m :
       {NamedMesh{"icosphere", icosphere(2), true}, NamedMesh{"non_manifold", nonManifold(), false},
        NamedMesh{"soup", toSoup(icosphere(2)), false}}) {
    for (int binary = 0; binary < 2; ++binary) {
      const std::string path = writeFixture(dir, m.name + (binary ? "_bin.stl" : "_ascii.stl"),
                                            binary ? stlBinaryBytes(m.soup) : stlAsciiText(m.soup));
      if (binary) {
        ASSERT_EQ(readBytes(path).substr(0, 5), "solid");  // the header that fools naive readers
      }
      TriangleSoup got = loadMesh(path);
      ASSERT_EQ(got.triangles.size(), m.soup.triangles.size()) << path;
      EXPECT_EQ(cornersAsFloat(got), cornersAsFloat(m.soup)) << path;
      // Equal positions are shared: the soup's 960 corners become the sphere's 162 vertices.
      EXPECT_EQ(got.positions.size(), m.name == "non_manifold" ? m.soup.positions.size() : 162u) << path;
    }
  }
}

// Edges used by more than two triangles, and vertices whose triangles form several fans.
std::map<std::pair<int, int>, int> edgeUse(const TriangleSoup& s) {
  std::map<std::pair<int, int>, int> use;
  for (const Tri& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++use[std::minmax(t[k], t[(k + 1) % 3])];
  return use;
}

TEST(LoadMesh, FinAndBowTieSurviveWithTheirOriginalIndices) {
  const TriangleSoup nm = nonManifold();
  const Tri fin = nm.triangles[320], bow0 = nm.triangles[321], bow1 = nm.triangles[322];
  const std::string dir = tempDir("mesh-nonmanifold");
  for (const IndexedFormat& f : indexedFormats()) {
    TriangleSoup got =
        loadMesh(writeFixture(dir, std::string("nm_") + f.name + f.ext, f.bytes(nm.positions, polygonsOf(nm))));
    ASSERT_EQ(got.triangles.size(), 323u) << f.name;
    EXPECT_EQ(got.triangles[320], fin);
    EXPECT_EQ(got.triangles[321], bow0);
    EXPECT_EQ(got.triangles[322], bow1);
    EXPECT_EQ(edgeUse(got)[std::minmax(fin[0], fin[1])], 3) << "the fin's edge is shared by three faces";
    EXPECT_EQ(bow0[0], bow1[0]) << "the bow-tie's cones share their apex";
    // Flipped faces (every 17th from 3) stay flipped.
    EXPECT_EQ(got.triangles[3], nm.triangles[3]);
    EXPECT_NE(got.triangles[3], icosphere(2).triangles[3]);
  }
}

// Twice the signed area vector of a triangle.
Vec3 areaVector(const TriangleSoup& s, const Tri& t) {
  return (s.positions[t[1]] - s.positions[t[0]]).cross(s.positions[t[2]] - s.positions[t[0]]);
}

TEST(LoadMesh, PolygonsAreTriangulatedWithTheirWindingAndArea) {
  // A unit quad, a regular pentagon and a non-convex L-shaped hexagon of area 3, all in z = 0, counter-clockwise.
  std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int k = 0; k < 5; ++k) v.emplace_back(3 + std::cos(2 * M_PI * k / 5), std::sin(2 * M_PI * k / 5), 0);
  for (const Vec3& p : std::vector<Vec3>{{10, 0, 0}, {12, 0, 0}, {12, 1, 0}, {11, 1, 0}, {11, 2, 0}, {10, 2, 0}})
    v.push_back(p);
  const Polygons polys = {{0, 1, 2, 3}, {4, 5, 6, 7, 8}, {9, 10, 11, 12, 13, 14}};
  const double areas[] = {1.0, 2.5 * std::sin(2 * M_PI / 5), 3.0};
  const std::string dir = tempDir("mesh-polygons");
  for (const IndexedFormat& f : indexedFormats()) {
    LoadReport r;
    TriangleSoup got = loadMesh(writeFixture(dir, std::string("poly_") + f.name + f.ext, f.bytes(v, polys)), &r);
    ASSERT_EQ(got.triangles.size(), 2u + 3u + 4u) << f.name;
    EXPECT_EQ(r.facesRead, 3u);
    EXPECT_EQ(r.polygonsTriangulated, 3u);
    double area[3] = {0, 0, 0};
    for (const Tri& t : got.triangles) {
      const Vec3 a = areaVector(got, t);
      EXPECT_GT(a.z(), 0) << "winding kept, no zero-area triangle";
      area[t[0] < 4 ? 0 : t[0] < 9 ? 1 : 2] += 0.5 * a.z();
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(area[k], areas[k], 1e-12) << f.name << " polygon " << k;
  }
}

TEST(LoadMesh, PolygonsInAnyPlaneAndWithFlatCornersTriangulateWithoutLosingArea) {
  // The L-shaped hexagon (area 3) and a unit square with its edge midpoints (flat corners, area 1),
  // each forwards and backwards, rotated into a tilted plane.
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(2.0, Vec3::UnitX())).toRotationMatrix();
  const std::vector<std::vector<Vec2>> shapes = {
      {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},
      {{0, 0}, {0.5, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0.5, 1}, {0, 1}, {0, 0.5}}};
  const double areas[] = {3.0, 1.0};
  std::vector<Vec3> v;
  Polygons polys;
  for (int reverse = 0; reverse < 2; ++reverse)
    for (const auto& shape : shapes) {
      std::vector<int> poly;
      for (const Vec2& q : shape) {
        poly.push_back(static_cast<int>(v.size()));
        v.push_back(rot * Vec3(q.x(), q.y(), 0) + Vec3(5, -3, 2));
      }
      if (reverse) std::reverse(poly.begin(), poly.end());
      polys.push_back(poly);
    }
  const std::string dir = tempDir("mesh-tilted");
  for (const IndexedFormat& f : indexedFormats()) {
    LoadReport r;
    TriangleSoup got = loadMesh(writeFixture(dir, std::string("tilted_") + f.name + f.ext, f.bytes(v, polys)), &r);
    EXPECT_EQ(r.degenerateDropped, 0u) << f.name;
    ASSERT_EQ(got.triangles.size(), 2u * (4 + 6)) << f.name;
    std::vector<double> area(4, 0.0);
    for (const Tri& t : got.triangles) {
      const size_t p = t[0] < 6 ? 0 : t[0] < 14 ? 1 : t[0] < 20 ? 2 : 3;
      const Vec3 normal = rot * Vec3(0, 0, p < 2 ? 1 : -1);  // reversed polygons face the other way
      const Vec3 a = areaVector(got, t);
      EXPECT_GT(a.dot(normal), 1e-9) << f.name << ": every triangle non-degenerate and wound like its polygon";
      area[p] += 0.5 * a.norm();
    }
    for (size_t p = 0; p < 4; ++p) EXPECT_NEAR(area[p], areas[p % 2], 1e-12) << f.name << " polygon " << p;
  }
}

TEST(LoadMesh, SpotControlMeshTriangulatesIntoAClosedConsistentlyWoundSurface) {
  const std::string path = dataPath("spot_quads.obj");
  if (path.empty()) GTEST_SKIP() << "data/spot_quads.obj not found";
  LoadReport r;
  TriangleSoup s = loadMesh(path, &r);
  // The README says "180 quads": 160 quads, 16 pentagons and 4 triangles.
  EXPECT_EQ(r.facesRead, 180u);
  EXPECT_EQ(r.polygonsTriangulated, 176u);
  EXPECT_EQ(s.triangles.size(), 160u * 2 + 16u * 3 + 4u);
  EXPECT_EQ(s.positions.size(), 188u);
  // Closed and consistently wound: every directed edge once, its reverse once; Euler characteristic 2 (genus 0).
  std::map<std::pair<int, int>, int> directed;
  for (const Tri& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << e.first << "-" << e.second;
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << e.first << "-" << e.second;
  }
  EXPECT_EQ(static_cast<long>(s.positions.size()) - static_cast<long>(directed.size() / 2) +
                static_cast<long>(s.triangles.size()),
            2);
}

TEST(LoadMesh, DegenerateAndDuplicateFacesAreDroppedAndCounted) {
  std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  const Polygons faces = {
      {0, 1, 2},     // kept
      {0, 1, 1},     // repeated index: degenerate
      {0, 1, 3},     // collinear: zero area
      {1, 4, 2},     // distinct indices on coincident positions: zero area
      {0, 1, 2},     // duplicate
      {2, 1, 0},     // duplicate, flipped
      {1, 2, 0},     // duplicate, rotated
      {0, 2, 5},     // kept
      {0, 0, 1, 1},  // polygon that collapses to fewer than 3 vertices: degenerate
      {0, 1, 5, 5},  // polygon with a repeated corner: the triangle (0, 1, 5), kept
  };
  const std::string dir = tempDir("mesh-drops");
  for (const IndexedFormat& f : indexedFormats()) {
    LoadReport r;
    TriangleSoup got = loadMesh(writeFixture(dir, std::string("drops_") + f.name + f.ext, f.bytes(v, faces)), &r);
    ASSERT_EQ(got.triangles.size(), 3u) << f.name;
    EXPECT_EQ(got.triangles[0], (Tri{0, 1, 2}));
    EXPECT_EQ(got.triangles[1], (Tri{0, 2, 5}));
    EXPECT_EQ(got.triangles[2], (Tri{0, 1, 5}));
    EXPECT_EQ(r.facesRead, faces.size());
    EXPECT_EQ(r.degenerateDropped, 4u) << f.name;
    EXPECT_EQ(r.duplicateDropped, 3u) << f.name;
    EXPECT_EQ(describeDrops(r), "dropped 4 degenerate, 3 duplicate faces");
  }
}

TEST(LoadMesh, StlDropsDegenerateAndDuplicateFacets) {
  TriangleSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {0, 0, 1}};
  s.triangles = {{0, 1, 2}, {0, 1, 1}, {0, 1, 3}, {2, 1, 0}, {0, 2, 4}};
  const std::string dir = tempDir("mesh-stl-drops");
  for (int binary = 0; binary < 2; ++binary) {
    LoadReport r;
    TriangleSoup got = loadMesh(
        writeFixture(dir, binary ? "d_bin.stl" : "d_ascii.stl", binary ? stlBinaryBytes(s) : stlAsciiText(s)), &r);
    EXPECT_EQ(got.triangles.size(), 2u);
    EXPECT_EQ(r.facesRead, 5u);
    EXPECT_EQ(r.degenerateDropped, 2u);
    EXPECT_EQ(r.duplicateDropped, 1u);
  }
}

TEST(LoadMesh, DescribeDrops) {
  LoadReport r;
  EXPECT_EQ(describeDrops(r), "");
  r.degenerateDropped = 1;
  EXPECT_EQ(describeDrops(r), "dropped 1 degenerate face");
  r.degenerateDropped = 0;
  r.duplicateDropped = 2;
  EXPECT_EQ(describeDrops(r), "dropped 2 duplicate faces");
}

TEST(LoadMesh, ExtensionIsCaseInsensitiveAndCrLfLinesRead) {
  const TriangleSoup s = icosphere(1);
  const std::string dir = tempDir("mesh-case");
  std::string obj = objText(s.positions, polygonsOf(s)), crlf;
  for (char c : obj) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
           {"UPPER.OBJ", obj}, {"crlf.obj", crlf}, {"Mixed.Ply", plyBinaryBytes(s.positions, polygonsOf(s))},
           {"S.STL", stlBinaryBytes(s)}, {"o.OFF", offText(s.positions, polygonsOf(s))}}) {
    TriangleSoup got = loadMesh(writeFixture(dir, name, bytes));
    EXPECT_EQ(got.triangles.size(), 80u) << name;
    EXPECT_EQ(got.positions.size(), 42u) << name;
  }
}

// Files of a megabyte and more are scanned in pieces, one per thread: the same soup with
// one thread and two, relative indices too, and an error late in the file names the
// same line and record either way.
TEST(LoadMesh, LargeObjReadsTheSameWithOneAndTwoThreads) {
  const TriangleSoup s = icosphere(6);  // 40962 vertices, 81920 faces: about 2.3 MB as OBJ
  const std::string dir = tempDir("mesh-large-obj");
  const std::string abs = objText(s.positions, polygonsOf(s), false);
  ASSERT_GT(abs.size(), size_t(1) << 21);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"abs.obj", abs}, {"rel.obj", objText(s.positions, polygonsOf(s), true)}};
  for (const auto& [name, bytes] : files) {
    const std::string path = writeFixture(dir, name, bytes);
    omp_set_num_threads(1);
    const TriangleSoup one = loadMesh(path);
    omp_set_num_threads(2);
    expectSameSoup(one, loadMesh(path), name);
    expectSameSoup(s, one, name);
  }
  std::string badBytes = abs, lateBytes = abs;
  badBytes += "v 1 2 x\nf 1 2 3\n";
  lateBytes += "f 1 2 40963\n";
  const std::string bad = writeFixture(dir, "bad.obj", badBytes), late = writeFixture(dir, "late.obj", lateBytes);
  for (const std::string& path : {bad, late}) {
    std::string message[2];
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      try {
        loadMesh(path);
        ADD_FAILURE() << path << " loaded";
      } catch (const Error& e) {
        message[threads - 1] = e.what();
      }
    }
    EXPECT_EQ(message[0], message[1]);
    // A comment line, 40962 vertex lines and 81920 face lines come before the bad line.
    EXPECT_NE(message[0].find(path == bad ? ":122884: vertex 40962" : ":122884: face 81920"), std::string::npos)
        << message[0];
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(LoadMesh, ObjExtrasAndOffVariantsRead) {
  const std::string dir = tempDir("mesh-variants");
  // OBJ with texture/normal references, comments, groups and a w coordinate.
  const std::string obj =
      "# c\nmtllib none.mtl\no thing\nv 0 0 0 1\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
      "g side\nusemtl red\ns off\nf 1/1/1 2/2/1 3/3/1 # trailing comment\nf 1//1 3//1 -1//1\n";
  LoadReport r;
  TriangleSoup a = loadMesh(writeFixture(dir, "extras.obj", obj), &r);
  EXPECT_EQ(a.triangles.size(), 1u);  // the second face repeats index 3: degenerate
  EXPECT_EQ(a.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(r.degenerateDropped, 1u);
  // A comment glued to a statement: OpenMesh alone reads "#4" as index -1.
  TriangleSoup c =
      loadMesh(writeFixture(dir, "comment.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 #4\nf 2 4 3#\n"));
  ASSERT_EQ(c.triangles.size(), 2u);
  EXPECT_EQ(c.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(c.triangles[1], (Tri{1, 3, 2}));
  // OFF with comments, counts on the OFF line, colours after vertices and faces.
  const std::string off = "COFF 4 2 0\n# comment\n0 0 0 255 0 0\n1 0 0 0 255 0\n\n0 1 0 0 0 255 # c\n1 1 0 1 1 1\n"
                          "3 0 1 2 1.0 0.0 0.0\n# between\n3 1 3 2\n";
  TriangleSoup b = loadMesh(writeFixture(dir, "colours.off", off));
  ASSERT_EQ(b.triangles.size(), 2u);
  EXPECT_EQ(b.triangles[1], (Tri{1, 3, 2}));
  EXPECT_EQ(b.positions[3], Vec3(1, 1, 0));
}

TEST(LoadMesh, PrintsNothing) {
  // OpenMesh's readers write warnings to stdout/stderr (a missing material library, unknown keywords): silenced.
  const std::string dir = tempDir("mesh-quiet");
  const std::string obj = "mtllib missing.mtl\nusemtl nothing\nweird keyword\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  TriangleSoup a = loadMesh(writeFixture(dir, "noisy.obj", obj));
  std::string wuson = dataPath("wuson_soup.ply");
  if (!wuson.empty()) loadMesh(wuson);
  try {
    loadMesh(writeFixture(dir, "bad.off", "OFF\n3 1 0\n0 0 0\n"));
  } catch (const Error&) {
  }
  const std::string out = testing::internal::GetCapturedStdout(), err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(a.triangles.size(), 1u);
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

TEST(LoadMesh, PlyWithExtraPropertiesAndElements) {
  const std::string dir = tempDir("mesh-ply-extra");
  const std::string ply =
      "ply\nformat ascii 1.0\nobj_info test\nelement vertex 4\nproperty float nx\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 2\nproperty uchar flags\nproperty list uchar uint "
      "vertex_indices\n"
      "end_header\n9 0 0 0 1\n9 1 0 0 2\n9 0 1 0 3\n9 1 1 0.5 4\n7 3 0 1 2\n7 3 1 3 2\n";
  TriangleSoup s = loadMesh(writeFixture(dir, "extra.ply", ply));
  ASSERT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(s.positions[3], Vec3(1, 1, 0.5));
  EXPECT_EQ(s.triangles[1], (Tri{1, 3, 2}));
}

}  // namespace
}  // namespace hatch::test
