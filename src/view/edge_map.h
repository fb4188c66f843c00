#pragma once
// Internal to the view module: the edge -> incident triangles map of a welded mesh.

#include <vector>

#include "hatch/core/types.h"

namespace hatch::detail {

// One triangle side: triangle `tri` runs from vertex `from` to vertex `to`.
struct Side {
  int tri, from, to;
};

// An undirected edge a < b and its incident sides sides[first, first + count).
struct Edge {
  int a, b;
  int first, count;
};

struct EdgeMap {
  std::vector<Side> sides;  // grouped by edge; inside an edge by triangle index
  std::vector<Edge> edges;  // by (a, b)
};

// Triangles that take part in the edge map: indices in range, three distinct vertices,
// non-zero area, and not a repeat (same vertex set, any order) of an earlier triangle.
std::vector<char> usableTriangles(const TriangleSoup& mesh);

// Edge map of the usable triangles. Deterministic: edges sorted by (a, b), sides by triangle.
// O(T) buckets by the smaller vertex, then a small sort per bucket.
EdgeMap buildEdgeMap(const TriangleSoup& mesh, const std::vector<char>& usable);

}  // namespace hatch::detail
