// The outline's edge map (src/view/edge_map.h) against its definition: every undirected edge
// of the usable triangles once, by (a, b), with its sides in triangle order.

#include "view/edge_map.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "hatch/mesh/weld.h"
#include "support/mesh_suite.h"

namespace hatch {
namespace {

// The map by its definition, through std::map.
detail::EdgeMap referenceMap(const TriangleSoup& m, const std::vector<char>& usable) {
  std::map<std::pair<int, int>, std::vector<detail::Side>> byEdge;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    if (!usable[t]) continue;
    const Tri& f = m.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      byEdge[std::minmax(a, b)].push_back({t, a, b});
    }
  }
  detail::EdgeMap out;
  for (const auto& [ab, sides] : byEdge) {
    out.edges.push_back({ab.first, ab.second, static_cast<int>(out.sides.size()), static_cast<int>(sides.size())});
    out.sides.insert(out.sides.end(), sides.begin(), sides.end());
  }
  return out;
}

void expectSameMap(const detail::EdgeMap& got, const detail::EdgeMap& want, const std::string& name) {
  ASSERT_EQ(got.edges.size(), want.edges.size()) << name;
  ASSERT_EQ(got.sides.size(), want.sides.size()) << name;
  for (size_t k = 0; k < got.edges.size(); ++k) {
    const detail::Edge &g = got.edges[k], &w = want.edges[k];
    ASSERT_TRUE(g.a == w.a && g.b == w.b && g.first == w.first && g.count == w.count) << name << " edge " << k;
  }
  for (size_t s = 0; s < got.sides.size(); ++s) {
    const detail::Side &g = got.sides[s], &w = want.sides[s];
    ASSERT_TRUE(g.tri == w.tri && g.from == w.from && g.to == w.to) << name << " side " << s;
  }
}

TEST(EdgeMap, MatchesItsDefinitionOnTheSuiteWeldedAndAsSoups) {
  for (const auto& m : test::meshSuite()) {
    for (const bool weld : {true, false}) {
      const TriangleSoup mesh = weld ? weldForTopology(m.soup).mesh : m.soup;
      const std::vector<char> usable = detail::usableTriangles(mesh);
      expectSameMap(detail::buildEdgeMap(mesh, usable), referenceMap(mesh, usable), m.name);
    }
  }
}

// A vertex with many sides (a fan of 200 triangles, some repeated edges both ways round).
TEST(EdgeMap, MatchesItsDefinitionAroundAHubVertex) {
  TriangleSoup fan;
  fan.positions.push_back(Vec3::Zero());
  const int n = 200;
  for (int i = 0; i < n; ++i) fan.positions.push_back(Vec3(std::cos(0.03 * i), std::sin(0.03 * i), 0.01 * (i % 7)));
  for (int i = 0; i + 1 < n; ++i) fan.triangles.push_back(i % 3 == 0 ? Tri{0, i + 2, i + 1} : Tri{0, i + 1, i + 2});
  for (int i = 0; i + 3 < n; i += 5) fan.triangles.push_back({i + 3, 0, i + 1});  // edges shared by 3 faces
  const std::vector<char> usable = detail::usableTriangles(fan);
  expectSameMap(detail::buildEdgeMap(fan, usable), referenceMap(fan, usable), "fan");
}

}  // namespace
}  // namespace hatch
