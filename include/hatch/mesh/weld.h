#pragma once
// Connectivity, built only where a stage needs it.

#include <optional>
#include <vector>

#include "hatch/core/types.h"

namespace hatch {

// Bounding box of the vertices referenced by triangles (indices out of range are
// skipped); nullopt when no triangle references a vertex. Model units.
std::optional<Bounds> referencedBounds(const TriangleSoup& soup);

// referencedBounds, but all vertices if the soup has no triangles, and the zero box
// at the origin if it has no vertices either. Model units.
Bounds computeBounds(const TriangleSoup& soup);

struct WeldedMesh {
  TriangleSoup mesh;            // same triangles, in the same order, on merged vertices
  std::vector<int> vertexMap;   // input vertex -> welded vertex (-1: referenced by no triangle)
};

// Merges vertices closer than `tolerance` (model units, absolute; distance <=
// tolerance, 0 merges identical positions only). Deterministic: vertices are
// taken in input order and each joins the earliest welded vertex within
// `tolerance`, or starts a new one at its own position (so no chains: every
// merged vertex is within `tolerance` of its welded vertex). Welded vertices are
// numbered in the order of the input vertex that started them; vertices no
// triangle references are left out.
// Non-finite positions never merge.
// Triangles keep their order and winding; triangles that collapse keep their slot.
WeldedMesh weldVertices(const TriangleSoup& soup, double tolerance);

// Vertices closer than this fraction of the bounding-box diagonal are one vertex for
// the stages that need connectivity (Loop control mesh, outline edges, curvature):
// far below any feature a drawing shows, far above the rounding of coordinates written
// with 6 or more significant digits.
inline constexpr double kTopologyWeld = 1e-6;
// weldVertices(soup, kTopologyWeld x computeBounds(soup).diagonal()).
WeldedMesh weldForTopology(const TriangleSoup& soup);

}  // namespace hatch
