// Bounds and vertex welding (contract in include/hatch/mesh/weld.h).

#include "hatch/mesh/weld.h"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace hatch {

std::optional<Bounds> referencedBounds(const TriangleSoup& soup) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  const int n = static_cast<int>(soup.positions.size());
  for (const Tri& t : soup.triangles)
    for (int k : t)
      if (k >= 0 && k < n) {
        lo = lo.cwiseMin(soup.positions[k]);
        hi = hi.cwiseMax(soup.positions[k]);
      }
  if (!(lo.array() <= hi.array()).all()) return std::nullopt;
  return Bounds{lo, hi};
}

Bounds computeBounds(const TriangleSoup& soup) {
  if (!soup.triangles.empty()) return referencedBounds(soup).value_or(Bounds{});
  Bounds b;
  if (soup.positions.empty()) return b;
  b.lo = b.hi = soup.positions.front();
  for (const Vec3& p : soup.positions) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

namespace {

struct Cell {
  std::int64_t x, y, z;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct CellHash {
  size_t operator()(const Cell& c) const {
    return static_cast<size_t>(c.x * 73856093) ^ static_cast<size_t>(c.y * 19349663) ^
           static_cast<size_t>(c.z * 83492791);
  }
};

// Grid cell of `p` for cell size `h`, clamped so that huge coordinates stay representable.
Cell cellOf(const Vec3& p, double h) {
  auto q = [h](double x) {
    const double c = std::floor(x / h);
    return static_cast<std::int64_t>(std::clamp(c, -4.0e18, 4.0e18));
  };
  return {q(p.x()), q(p.y()), q(p.z())};
}

std::vector<bool> referencedVertices(const TriangleSoup& soup) {
  std::vector<bool> used(soup.positions.size(), false);
  for (const Tri& t : soup.triangles)
    for (int v : t) used[v] = true;
  return used;
}

}  // namespace

// Greedy, in input order: each referenced vertex joins the earliest welded vertex
// within `tolerance` (searched in the 27 grid cells around it, cell size =
// tolerance), or starts a new one. Welded vertices therefore appear in the order of
// their first input vertex and sit at its position; every merged vertex is within
// `tolerance` of its welded vertex (no chaining). The result does not depend on
// hash order, so it is deterministic.
WeldedMesh weldVertices(const TriangleSoup& soup, double tolerance) {
  WeldedMesh out;
  out.vertexMap.assign(soup.positions.size(), -1);
  const std::vector<bool> used = referencedVertices(soup);
  const double h = tolerance > 0 ? tolerance : 1.0;  // tolerance 0: exact matches, any grid works
  const double tol2 = tolerance * tolerance;
  auto close = [&](const Vec3& a, const Vec3& b) { return tolerance > 0 ? (a - b).squaredNorm() <= tol2 : a == b; };
  // Grid of welded vertices: the newest in each cell, and a link to the previous one.
  std::unordered_map<Cell, int, CellHash> newest;
  newest.reserve(soup.positions.size());
  std::vector<int> previous;
  for (size_t i = 0; i < soup.positions.size(); ++i) {
    if (!used[i]) continue;
    const Vec3& p = soup.positions[i];
    int match = -1;
    const Cell c = p.allFinite() ? cellOf(p, h) : Cell{0, 0, 0};
    for (int n = 0; n < 27 && p.allFinite(); ++n) {
      auto it = newest.find({c.x + n % 3 - 1, c.y + (n / 3) % 3 - 1, c.z + n / 9 - 1});
      if (it == newest.end()) continue;
      for (int w = it->second; w >= 0; w = previous[w])
        if ((match < 0 || w < match) && close(out.mesh.positions[w], p)) match = w;
    }
    if (match < 0) {
      match = static_cast<int>(out.mesh.positions.size());
      out.mesh.positions.push_back(p);
      previous.push_back(-1);
      if (p.allFinite()) {
        auto [it, inserted] = newest.try_emplace(c, match);
        if (!inserted) {
          previous[match] = it->second;
          it->second = match;
        }
      }
    }
    out.vertexMap[i] = match;
  }
  out.mesh.triangles.reserve(soup.triangles.size());
  for (const Tri& t : soup.triangles)
    out.mesh.triangles.push_back({out.vertexMap[t[0]], out.vertexMap[t[1]], out.vertexMap[t[2]]});
  return out;
}

WeldedMesh weldForTopology(const TriangleSoup& soup) {
  return weldVertices(soup, kTopologyWeld * computeBounds(soup).diagonal());
}

}  // namespace hatch
