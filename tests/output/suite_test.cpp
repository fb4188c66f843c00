// Paths and writers over the mesh suite: each mesh's real outline layer (view module)
// is cut into shuffled, reversed pieces, re-merged and ordered, then written as
// SVG, PDF and PNG and read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>

#include "hatch/draw/paths.h"
#include "hatch/output/write.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"
#include "hatch/view/outline.h"
#include "sample_drawing.h"
#include "support/mesh_suite.h"

namespace hatch {
namespace {

// Every stroke cut at every third vertex; pieces shuffled, every other one reversed.
std::vector<Stroke> cutIntoPieces(const std::vector<Stroke>& strokes, unsigned seed) {
  std::vector<Stroke> pieces;
  for (const Stroke& s : strokes) {
    for (size_t a = 0; a + 1 < s.points.size(); a += 3) {
      const size_t b = std::min(a + 3, s.points.size() - 1);
      Stroke p;
      p.points.assign(s.points.begin() + static_cast<long>(a), s.points.begin() + static_cast<long>(b) + 1);
      if (pieces.size() % 2) std::reverse(p.points.begin(), p.points.end());
      pieces.push_back(p);
    }
  }
  std::mt19937 rng(seed);
  std::shuffle(pieces.begin(), pieces.end(), rng);
  return pieces;
}

size_t countPaths(const std::string& svg) {
  size_t n = 0;
  for (size_t at = svg.find("<path "); at != std::string::npos; at = svg.find("<path ", at + 1)) ++n;
  return n;
}

TEST(Suite, OutlinesMergeOrderAndWriteForEveryMesh) {
  const std::string dir = test::tempDir("suite");
  for (const test::NamedMesh& mesh : test::meshSuite()) {
    SCOPED_TRACE(mesh.name);
    const Camera camera = makeCamera(mesh.soup, CameraParams{}, 210, 297);
    const DepthBuffer depth(mesh.soup, camera, 3.0);
    Layer outline = drawOutline(mesh.soup, camera, depth, OutlineParams{});
    ASSERT_FALSE(outline.strokes.empty());

    // Re-merging the pieces restores the ink exactly and never more strokes
    Layer pieces = makeLayer(LayerRole::Hatch, 0.3);
    pieces.strokes = cutIntoPieces(outline.strokes, 17u);
    const PathStats cut = measurePaths(pieces), whole = measurePaths(outline);
    PathParams exact;
    exact.mergeTolerance = 1e-9;
    optimizePaths(pieces, exact);
    const PathStats merged = measurePaths(pieces);
    EXPECT_NEAR(merged.ink, whole.ink, 1e-9 * whole.ink + 1e-9);
    EXPECT_LE(merged.strokes, whole.strokes);
    EXPECT_LT(merged.travel, cut.travel);

    // The outline itself: travel never grows, ink grows only by bridged gaps
    Layer ordered = outline;
    optimizePaths(ordered, PathParams{});
    const PathStats after = measurePaths(ordered);
    EXPECT_LE(after.travel, whole.travel + 1e-9);
    EXPECT_GE(after.ink, whole.ink - 1e-9);
    EXPECT_LE(after.ink, whole.ink + 0.05 * static_cast<double>(whole.strokes) + 1e-9);
    std::printf("[ suite ] %-16s outline %4zu strokes, ink %8.1f, travel %8.1f -> %4zu strokes, travel %8.1f; "
                "%5zu pieces re-merged into %4zu\n",
                mesh.name.c_str(), whole.strokes, whole.ink, whole.travel, after.strokes, after.travel, cut.strokes,
                merged.strokes);

    // All three writers
    Drawing d;
    d.width = 210;
    d.height = 297;
    d.unit = "mm";
    d.title = mesh.name;
    d.layers = {ordered, pieces};
    const std::string base = dir + "/" + mesh.name;
    writeDrawing(d, base + ".svg", OutputParams{});
    EXPECT_EQ(std::system(("xmllint --noout '" + base + ".svg'").c_str()), 0);
    EXPECT_EQ(countPaths(test::readFile(base + ".svg")), after.strokes + merged.strokes);
    OutputParams png;
    png.dpi = 50;
    writeDrawing(d, base + ".png", png);
    const GrayImage img = test::readPngGray(base + ".png");
    const double ink = test::inkOf(img), ref = test::inkOf(rasterize(d, 50 / 25.4));
    EXPECT_GT(ink, 50.0);
    EXPECT_NEAR(ink, ref, 0.002 * ref);
    writeDrawing(d, base + ".pdf", OutputParams{});
    EXPECT_EQ(test::readFile(base + ".pdf").rfind("%PDF-", 0), 0u);
  }
}

}  // namespace
}  // namespace hatch
