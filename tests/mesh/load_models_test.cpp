// Every shipped model (data/) and every model in ../shared/data/ loads with the
// vertex and face counts its README lists.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "hatch/mesh/load.h"
#include "mesh_files.h"
#include "support/mesh_suite.h"

namespace hatch::test {
namespace {

namespace fs = std::filesystem;

struct ReadmeModel {
  std::string path;
  size_t vertices, faces;
  bool quads;  // the cell names quads ("180 quads", "180 faces: 160 quads, ..."): polygon input
};

// Rows "| file | V / F [note] | ..." of a README's model table; the note may say the faces are quads
// or that some repeat ("5205 / 11102 (502 of them repeated)").
std::vector<ReadmeModel> readmeModels(const std::string& dir) {
  std::vector<ReadmeModel> out;
  std::ifstream in(fs::path(dir) / "README.md");
  const std::regex row(R"(^\|\s*([\w.]+\.(obj|off|ply|stl))\s*\|\s*(\d+)\s*/\s*(\d+)([^|]*)\|)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, row))
      out.push_back({(fs::path(dir) / m[1].str()).string(), std::stoul(m[3].str()), std::stoul(m[4].str()),
                     m[5].str().find("quad") != std::string::npos});
  return out;
}

// Triangles a fan or ear clipping makes of an OBJ's polygons: the sum of (corners - 2).
size_t objTriangleCount(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    std::istringstream tokens(line);
    std::string word;
    size_t corners = 0;
    if (tokens >> word && word == "f")
      while (tokens >> word) ++corners;
    n += corners >= 3 ? corners - 2 : 0;
  }
  return n;
}

void checkModels(const std::string& dir, size_t minimum) {
  if (!fs::exists(fs::path(dir) / "README.md")) GTEST_SKIP() << dir << " not found";
  const std::vector<ReadmeModel> models = readmeModels(dir);
  EXPECT_GE(models.size(), minimum) << "README table rows";
  for (const ReadmeModel& m : models) {
    if (!fs::exists(m.path)) {
      ADD_FAILURE() << m.path << " listed in the README but missing";
      continue;
    }
    LoadReport r;
    TriangleSoup s = loadMesh(m.path, &r);
    EXPECT_EQ(s.positions.size(), m.vertices) << m.path;
    EXPECT_EQ(r.facesRead, m.faces) << m.path;
    // "180 quads" in the READMEs: spot_quads.obj really has 160 quads, 16 pentagons and 4 triangles (372 triangles).
    if (m.quads) {
      EXPECT_EQ(s.triangles.size(), objTriangleCount(m.path)) << m.path;
      EXPECT_GE(s.triangles.size(), 2 * m.faces) << m.path;
    } else {
      EXPECT_EQ(s.triangles.size() + r.duplicateDropped, m.faces) << m.path;
    }
    EXPECT_EQ(r.degenerateDropped, 0u) << m.path << ": " << describeDrops(r);
    // Only the dragon repeats faces (its README row says 502 of them).
    if (m.path.find("dragon") == std::string::npos) {
      EXPECT_EQ(r.duplicateDropped, 0u) << m.path << ": " << describeDrops(r);
    }
    for (const Tri& t : s.triangles)
      for (int v : t) ASSERT_TRUE(v >= 0 && static_cast<size_t>(v) < s.positions.size()) << m.path;
  }
}

TEST(LoadModels, ShippedModelsMatchTheirReadme) { checkModels(fs::path(HATCH_DATA_DIR).string(), 7); }

TEST(LoadModels, SharedModelsMatchTheirReadme) { checkModels(fs::path(HATCH_SHARED_DATA_DIR).string(), 17); }

size_t nonManifoldEdges(const TriangleSoup& s) {
  std::map<std::pair<int, int>, int> use;
  for (const Tri& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++use[std::minmax(t[k], t[(k + 1) % 3])];
  size_t n = 0;
  for (const auto& [e, count] : use) n += count > 2;
  return n;
}

TEST(LoadModels, SoupAndNonManifoldModelsKeepEveryFace) {
  const std::string wuson = dataPath("wuson_soup.ply"), dragon = sharedDataPath("dragon_nonmanifold.ply");
  if (!wuson.empty()) {
    EXPECT_EQ(loadMesh(wuson).triangles.size(), 3732u);
  }
  if (dragon.empty()) GTEST_SKIP() << "dragon_nonmanifold.ply not found";
  // Every face as in the file: 11102, with the README's 803 non-manifold edges.
  LoadReport all;
  TriangleSoup d = loadMesh(dragon, &all, LoadParams{.dropDuplicates = false});
  EXPECT_EQ(d.triangles.size(), 11102u);
  EXPECT_EQ(all.duplicateDropped, 0u);
  EXPECT_EQ(nonManifoldEdges(d), 803u);
  // By default the 502 repeated faces (83 same winding, 419 flipped twins) go; 494 non-manifold edges remain.
  LoadReport r;
  TriangleSoup u = loadMesh(dragon, &r);
  EXPECT_EQ(r.facesRead, 11102u);
  EXPECT_EQ(r.duplicateDropped, 502u);
  EXPECT_EQ(u.triangles.size(), 10600u);
  EXPECT_EQ(nonManifoldEdges(u), 494u);
}

TEST(LoadModels, ConvertedModelsLoadTheSameInEveryFormat) {
  const std::string spot = dataPath("spot.obj");
  if (spot.empty()) GTEST_SKIP() << "spot.obj not found";
  const TriangleSoup s = loadMesh(spot);
  const std::string dir = tempDir("mesh-convert");
  const Polygons f = polygonsOf(s);
  for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
           {"spot.off", offText(s.positions, f)}, {"spot.ply", plyBinaryBytes(s.positions, f)},
           {"spot_ascii.ply", plyAsciiText(s.positions, f)}, {"spot.obj", objText(s.positions, f, true)}}) {
    const std::string path = (fs::path(dir) / name).string();
    writeText(path, bytes);
    TriangleSoup got = loadMesh(path);
    EXPECT_EQ(got.positions, s.positions) << name;
    EXPECT_EQ(got.triangles, s.triangles) << name;
  }
}

}  // namespace
}  // namespace hatch::test
