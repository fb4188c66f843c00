// Mutation fuzzing of the readers (meshoptimizer keeps one fuzzer per reader):
// random byte flips, insertions, deletions and truncations of a valid file of each
// format. Each mutant must either load a valid soup or throw Error(Input): no
// crash, no hang, no other exception. The seed is fixed, so failures reproduce.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>

#include "hatch/core/error.h"
#include "hatch/mesh/load.h"
#include "mesh_files.h"
#include "support/mesh_suite.h"

namespace hatch::test {
namespace {

namespace fs = std::filesystem;

std::string mutate(std::string bytes, std::mt19937& rng) {
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  const int kind = static_cast<int>(pick(5));
  if (kind == 0 && !bytes.empty()) return bytes.substr(0, pick(bytes.size()));  // truncate
  const int edits = 1 + static_cast<int>(pick(8));
  const char interesting[] = {'\0', '\n', ' ', '-', '.', 'e', '9', '/', '#', 'n', '\xff', '\x7f'};
  for (int e = 0; e < edits && !bytes.empty(); ++e) {
    const size_t at = pick(bytes.size());
    switch (kind) {
      case 1: bytes[at] = static_cast<char>(bytes[at] ^ (1 << pick(8))); break;                   // bit flip
      case 2: bytes[at] = interesting[pick(sizeof interesting)]; break;                              // byte set
      case 3: bytes.insert(at, 1, interesting[pick(sizeof interesting)]); break;                     // insertion
      default: bytes.erase(at, 1 + pick(std::min<size_t>(16, bytes.size() - at))); break;           // deletion
    }
  }
  return bytes;
}

void checkMutants(const std::string& name, const std::string& bytes, int cases, unsigned seed) {
  const std::string dir = tempDir("mesh-fuzz");
  std::mt19937 rng(seed);
  int loaded = 0, rejected = 0;
  for (int c = 0; c < cases; ++c) {
    const std::string path = (fs::path(dir) / name).string();
    writeText(path, mutate(bytes, rng));
    try {
      TriangleSoup s = loadMesh(path);
      ASSERT_FALSE(s.triangles.empty()) << name << " case " << c;
      for (const Tri& t : s.triangles)
        for (int v : t) ASSERT_TRUE(v >= 0 && static_cast<size_t>(v) < s.positions.size()) << name << " case " << c;
      for (const Vec3& p : s.positions) ASSERT_TRUE(p.allFinite()) << name << " case " << c;
      ++loaded;
    } catch (const Error& e) {
      if (e.cause().find("disagree") != std::string::npos || e.cause().find("rejected") != std::string::npos)
        fs::copy_file(path, path + ".case" + std::to_string(c),
                      fs::copy_options::overwrite_existing);  // kept to reproduce
      ASSERT_EQ(e.kind(), Error::Kind::Input) << name << " case " << c << ": " << e.what();
      ASSERT_FALSE(e.cause().empty());
      // The validation pass, not OpenMesh, finds what is wrong: it names the line or offset.
      EXPECT_EQ(e.cause().find("disagree"), std::string::npos) << name << " case " << c << ": " << e.what();
      EXPECT_EQ(e.cause().find("rejected the file"), std::string::npos) << name << " case " << c << ": " << e.what();
      ++rejected;
    }
  }
  // Both outcomes occur: the mutations are neither all harmless nor all fatal.
  EXPECT_GT(loaded, 0) << name;
  EXPECT_GT(rejected, 0) << name;
}

// HATCH_FUZZ_CASES=<n> runs n mutants per fixture (default 120; e.g. 5000 in a sanitizer build).
int caseCount() {
  const char* env = std::getenv("HATCH_FUZZ_CASES");
  return env && std::atoi(env) > 0 ? std::atoi(env) : 120;
}

// A textured OBJ (v/vt/vn references, groups, comments).
std::string texturedObj(const TriangleSoup& s) {
  std::ostringstream o;
  o << "mtllib m.mtl\no fixture\n";
  for (const Vec3& p : s.positions) o << "v " << num(p.x()) << " " << num(p.y()) << " " << num(p.z()) << "\n";
  for (size_t i = 0; i < 8; ++i) o << "vt 0." << i << " 0.5\nvn 0 0 1\n";
  o << "g g1\nusemtl a\ns 1\n";
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    o << "f";
    for (int v : s.triangles[t]) o << " " << v + 1 << "/" << 1 + (t + v) % 8 << "/" << 1 + t % 8;
    o << "\n";
  }
  return o.str();
}

// A PLY with properties and elements OpenMesh's own reader mishandles.
std::string richPly(const TriangleSoup& s) {
  std::string o =
      "ply\nformat ascii 1.0\ncomment rich\nelement face " + std::to_string(s.triangles.size()) +
      "\nproperty uchar flags\nproperty list uchar uint vertex_indices\nelement vertex " +
      std::to_string(s.positions.size()) +
      "\nproperty float nx\nproperty double x\nproperty double y\n"
      "property double z\nproperty list uchar float uv\nelement edge 1\nproperty int a\nproperty int b\nend_header\n";
  for (const Tri& t : s.triangles)
    o += "1 3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  for (const Vec3& p : s.positions) o += "0 " + num(p.x()) + " " + num(p.y()) + " " + num(p.z()) + " 2 0.5 0.25\n";
  return o + "0 1\n";
}

class Fuzz : public ::testing::Test {
 protected:
  TriangleSoup mesh_ = nonManifold();
  Polygons faces_ = [this] {
    Polygons f = polygonsOf(mesh_);
    f.push_back({0, 1, 2, 3});  // one polygon
    return f;
  }();
  const int kCases = caseCount();
};

TEST_F(Fuzz, Obj) { checkMutants("m.obj", objText(mesh_.positions, faces_, true), kCases, 1); }
TEST_F(Fuzz, Off) { checkMutants("m.off", offText(mesh_.positions, faces_), kCases, 2); }
TEST_F(Fuzz, PlyAscii) { checkMutants("m.ply", plyAsciiText(mesh_.positions, faces_), kCases, 3); }
TEST_F(Fuzz, PlyBinary) { checkMutants("m.ply", plyBinaryBytes(mesh_.positions, faces_), kCases, 4); }
TEST_F(Fuzz, PlyBinaryBigEndian) { checkMutants("m.ply", plyBinaryBytes(mesh_.positions, faces_, true), kCases, 5); }
TEST_F(Fuzz, StlAscii) { checkMutants("m.stl", stlAsciiText(mesh_), kCases, 6); }
TEST_F(Fuzz, ObjTextured) { checkMutants("t.obj", texturedObj(mesh_), kCases, 8); }
TEST_F(Fuzz, OffWithColours) {
  std::ostringstream off;
  off << "COFF\n# colours\n" << mesh_.positions.size() << " " << faces_.size() << " 0\n";
  for (const Vec3& p : mesh_.positions) off << num(p.x()) << " " << num(p.y()) << " " << num(p.z()) << " 255 0 0 255\n";
  for (const auto& f : faces_) {
    off << f.size();
    for (int v : f) off << " " << v;
    off << " 0.5 0.5 0.5\n";
  }
  checkMutants("c.off", off.str(), kCases, 9);
}
TEST_F(Fuzz, PlyRich) { checkMutants("r.ply", richPly(mesh_), kCases, 10); }
TEST_F(Fuzz, StlBinary) { checkMutants("m.stl", stlBinaryBytes(mesh_), kCases, 7); }

}  // namespace
}  // namespace hatch::test
