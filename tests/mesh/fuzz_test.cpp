// Mutation fuzzing of the readers (meshoptimizer keeps one fuzzer per reader):
// random byte flips, insertions, deletions and truncations of a valid file of each
// format. Each mutant must either load a valid soup or throw Error(Input): no
// crash, no hang, no other exception. The seed is fixed, so failures reproduce.

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "hatch/core/error.h"
#include "hatch/mesh/load.h"
#include "mesh_files.h"
#include "mesh_suite.h"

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
      ASSERT_EQ(e.kind(), Error::Kind::Input) << name << " case " << c << ": " << e.what();
      ASSERT_FALSE(e.cause().empty());
      ++rejected;
    }
  }
  // Both outcomes occur: the mutations are neither all harmless nor all fatal.
  EXPECT_GT(loaded, 0) << name;
  EXPECT_GT(rejected, 0) << name;
}

class Fuzz : public ::testing::Test {
 protected:
  TriangleSoup mesh_ = nonManifold();
  Polygons faces_ = [this] {
    Polygons f = polygonsOf(mesh_);
    f.push_back({0, 1, 2, 3});  // one polygon
    return f;
  }();
  static constexpr int kCases = 120;
};

TEST_F(Fuzz, Obj) { checkMutants("m.obj", objText(mesh_.positions, faces_, true), kCases, 1); }
TEST_F(Fuzz, Off) { checkMutants("m.off", offText(mesh_.positions, faces_), kCases, 2); }
TEST_F(Fuzz, PlyAscii) { checkMutants("m.ply", plyAsciiText(mesh_.positions, faces_), kCases, 3); }
TEST_F(Fuzz, PlyBinary) { checkMutants("m.ply", plyBinaryBytes(mesh_.positions, faces_), kCases, 4); }
TEST_F(Fuzz, PlyBinaryBigEndian) { checkMutants("m.ply", plyBinaryBytes(mesh_.positions, faces_, true), kCases, 5); }
TEST_F(Fuzz, StlAscii) { checkMutants("m.stl", stlAsciiText(mesh_), kCases, 6); }
TEST_F(Fuzz, StlBinary) { checkMutants("m.stl", stlBinaryBytes(mesh_), kCases, 7); }

}  // namespace
}  // namespace hatch::test
