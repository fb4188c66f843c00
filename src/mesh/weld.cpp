// Bounds and vertex welding (contract in include/hatch/mesh/weld.h).

#include "hatch/mesh/weld.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "hash.h"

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

// The newest welded vertex of each grid cell: open addressing, power-of-two size.
class CellTable {
 public:
  explicit CellTable(size_t capacity) : slots_(detail::tableSize(capacity), Slot{{0, 0, 0}, -1}) {}
  // The slot of `c`: its vertex, or -1 if the cell is empty (then set it to insert).
  int& at(const Cell& c) {
    const std::uint64_t h = detail::hash3(static_cast<std::uint64_t>(c.x), static_cast<std::uint64_t>(c.y),
                                          static_cast<std::uint64_t>(c.z));
    for (size_t i = h & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      Slot& s = slots_[i];
      if (s.vertex < 0) {
        s.cell = c;
        return s.vertex;
      }
      if (s.cell == c) return s.vertex;
    }
  }
  int find(const Cell& c) const { return const_cast<CellTable*>(this)->at(c); }  // -1 if empty

 private:
  struct Slot {
    Cell cell;
    int vertex;
  };
  std::vector<Slot> slots_;
};

std::int64_t cellIndex(double scaled) {
  return static_cast<std::int64_t>(std::clamp(std::floor(scaled), -4.0e18, 4.0e18));
}

std::vector<bool> referencedVertices(const TriangleSoup& soup) {
  std::vector<bool> used(soup.positions.size(), false);
  for (const Tri& t : soup.triangles)
    for (int v : t) used[v] = true;
  return used;
}

}  // namespace

// Greedy, in input order: each referenced vertex joins the earliest welded vertex
// within `tolerance`, or starts a new one. Welded vertices therefore appear in the
// order of their first input vertex and sit at its position; every merged vertex is
// within `tolerance` of its welded vertex (no chaining). The result does not depend
// on hash order, so it is deterministic.
// Search: a grid of cells 2 x tolerance wide, so the points within `tolerance` of p
// lie in p's cell and, along each axis, at most the one neighbour on the side p is
// nearer to (both near the middle, for rounding): 8 cells, not 27.
WeldedMesh weldVertices(const TriangleSoup& soup, double tolerance) {
  WeldedMesh out;
  out.vertexMap.assign(soup.positions.size(), -1);
  const std::vector<bool> used = referencedVertices(soup);
  const double h = tolerance > 0 ? 2.0 * tolerance : 1.0;  // tolerance 0: exact matches, any grid works
  const double tol2 = tolerance * tolerance;
  auto close = [&](const Vec3& a, const Vec3& b) { return tolerance > 0 ? (a - b).squaredNorm() <= tol2 : a == b; };
  CellTable newest(soup.positions.size());
  std::vector<int> previous;  // the welded vertex before it in its cell
  for (size_t i = 0; i < soup.positions.size(); ++i) {
    if (!used[i]) continue;
    const Vec3& p = soup.positions[i];
    int match = -1;
    const bool finite = p.allFinite();
    Cell c{0, 0, 0};
    if (finite) {
      std::int64_t lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        const double s = p[a] / h, f = s - std::floor(s);
        const std::int64_t k = cellIndex(s);
        (a == 0 ? c.x : a == 1 ? c.y : c.z) = k;
        lo[a] = f < 0.5 + 1e-9 ? k - 1 : k;
        hi[a] = f > 0.5 - 1e-9 ? k + 1 : k;
      }
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
        for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
          for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
            for (int w = newest.find({x, y, z}); w >= 0; w = previous[w])
              if ((match < 0 || w < match) && close(out.mesh.positions[w], p)) match = w;
    }
    if (match < 0) {
      match = static_cast<int>(out.mesh.positions.size());
      out.mesh.positions.push_back(p);
      previous.push_back(-1);
      if (finite) {
        int& slot = newest.at(c);
        previous[match] = slot;
        slot = match;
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
