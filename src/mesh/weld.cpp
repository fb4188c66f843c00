// Bounds and vertex welding (contract in include/hatch/mesh/weld.h).

#include "hatch/mesh/weld.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "hash.h"

namespace hatch {

namespace {

// Vertices referenced by a triangle (indices out of range skipped).
std::vector<char> referencedVertices(const TriangleSoup& soup) {
  std::vector<char> used(soup.positions.size(), 0);
  const int n = static_cast<int>(soup.positions.size());
  for (const Tri& t : soup.triangles)
    for (int k : t)
      if (k >= 0 && k < n) used[k] = 1;
  return used;
}

}  // namespace

// Min and max are exact, so the per-thread boxes merge to the same box for any thread count.
std::optional<Bounds> referencedBounds(const TriangleSoup& soup) {
  const std::vector<char> used = referencedVertices(soup);
  const int n = static_cast<int>(soup.positions.size());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
#pragma omp parallel
  {
    Vec3 tlo = lo, thi = hi;
#pragma omp for schedule(static) nowait
    for (int k = 0; k < n; ++k)
      if (used[k]) {
        tlo = tlo.cwiseMin(soup.positions[k]);
        thi = thi.cwiseMax(soup.positions[k]);
      }
#pragma omp critical
    {
      lo = lo.cwiseMin(tlo);
      hi = hi.cwiseMax(thi);
    }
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

// Cell -> the chain of input vertices in it (head: the last inserted; next: per vertex).
// Open addressing over vertex ids, power-of-two size; a slot's cell is read from `cells`.
class CellTable {
 public:
  CellTable(const std::vector<Cell>& cells, size_t capacity)
      : cells_(cells), slots_(detail::tableSize(capacity), -1), next_(cells.size(), -1) {}
  void insert(int v) {
    int& slot = find(cells_[v]);
    next_[v] = slot;
    slot = v;
  }
  int head(const Cell& c) const { return const_cast<CellTable*>(this)->find(c); }  // -1: empty
  int next(int v) const { return next_[v]; }

 private:
  int& find(const Cell& c) {
    const std::uint64_t h = detail::hash3(static_cast<std::uint64_t>(c.x), static_cast<std::uint64_t>(c.y),
                                          static_cast<std::uint64_t>(c.z));
    for (size_t i = h & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1))
      if (slots_[i] < 0 || cells_[slots_[i]] == c) return slots_[i];
  }
  const std::vector<Cell>& cells_;
  std::vector<int> slots_;
  std::vector<int> next_;
};

std::int64_t cellIndex(double scaled) {
  return static_cast<std::int64_t>(std::clamp(std::floor(scaled), -4.0e18, 4.0e18));
}

// Grid cells kCellWidth x tolerance wide: the points within `tolerance` of p lie in p's
// cell and, along each axis, in the neighbour on a side p is within tolerance (plus a
// margin for rounding, in cell widths) of: most points search one cell.
constexpr double kCellWidth = 32.0;
constexpr double kBorderMargin = 0.01;

struct Grid {
  double h, reach;  // cell width; distance to a border, in cell widths, that adds the neighbour
  Cell cellOf(const Vec3& p) const {
    return {cellIndex(p.x() / h), cellIndex(p.y() / h), cellIndex(p.z() / h)};
  }
  // Calls f(j) for every vertex j of the cells that can hold a point within tolerance of p.
  template <class F>
  void around(const CellTable& table, const Vec3& p, const F& f) const {
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      const double s = p[a] / h, fr = s - std::floor(s);
      const std::int64_t k = cellIndex(s);
      lo[a] = fr < reach ? k - 1 : k;
      hi[a] = fr > 1.0 - reach ? k + 1 : k;
    }
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
          for (int j = table.head({x, y, z}); j >= 0; j = table.next(j)) f(j);
  }
};

}  // namespace

// Greedy, in input order: each referenced vertex joins the earliest welded vertex
// within `tolerance`, or starts a new one. Welded vertices therefore appear in the
// order of their first input vertex and sit at its position; every merged vertex is
// within `tolerance` of its welded vertex (no chaining). The welded vertices within
// `tolerance` of vertex i are the earlier vertices there that started one, so:
//  1. (parallel) a vertex with no earlier referenced vertex within `tolerance` starts
//     a welded vertex: the usual case, decided without the others;
//  2. (in input order) every other vertex joins the earliest of its earlier neighbours
//     that started one, or starts one itself.
// The result depends on neither hash order nor thread count.
WeldedMesh weldVertices(const TriangleSoup& soup, double tolerance) {
  WeldedMesh out;
  const int n = static_cast<int>(soup.positions.size());
  out.vertexMap.assign(n, -1);
  const std::vector<char> used = referencedVertices(soup);
  const Grid grid{tolerance > 0 ? kCellWidth * tolerance : 1.0,  // tolerance 0: exact matches, any grid works
                  (tolerance > 0 ? 1.0 / kCellWidth : 0.0) + kBorderMargin};
  const double tol2 = tolerance * tolerance;
  auto close = [&](const Vec3& a, const Vec3& b) { return tolerance > 0 ? (a - b).squaredNorm() <= tol2 : a == b; };
  auto indexed = [&](int i) { return used[i] && soup.positions[i].allFinite(); };  // in the grid
  std::vector<Cell> cells(n, Cell{0, 0, 0});
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (indexed(i)) cells[i] = grid.cellOf(soup.positions[i]);
  CellTable table(cells, n);
  for (int i = 0; i < n; ++i)
    if (indexed(i)) table.insert(i);
  // 1 = starts a welded vertex for certain, 0 = has an earlier neighbour.
  std::vector<char> alone(n, 1);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (indexed(i))
      grid.around(table, soup.positions[i], [&](int j) {
        if (j < i && close(soup.positions[j], soup.positions[i])) alone[i] = 0;
      });
  std::vector<char> starter(n, 0);
  for (int i = 0; i < n; ++i) {
    if (!used[i]) continue;
    int match = -1;  // the earliest earlier starter within tolerance
    if (!alone[i])
      grid.around(table, soup.positions[i], [&](int j) {
        if (j < i && starter[j] && (match < 0 || j < match) && close(soup.positions[j], soup.positions[i])) match = j;
      });
    if (match >= 0) {
      out.vertexMap[i] = out.vertexMap[match];
    } else {
      starter[i] = 1;
      out.vertexMap[i] = static_cast<int>(out.mesh.positions.size());
      out.mesh.positions.push_back(soup.positions[i]);
    }
  }
  const int nt = static_cast<int>(soup.triangles.size());
  out.mesh.triangles.resize(nt);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < nt; ++t) {
    const Tri& f = soup.triangles[t];
    out.mesh.triangles[t] = {out.vertexMap[f[0]], out.vertexMap[f[1]], out.vertexMap[f[2]]};
  }
  return out;
}

WeldedMesh weldForTopology(const TriangleSoup& soup) {
  return weldVertices(soup, kTopologyWeld * computeBounds(soup).diagonal());
}

}  // namespace hatch
