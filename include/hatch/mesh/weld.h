#pragma once
// Connectivity, built only where a stage needs it.

#include <vector>

#include "hatch/core/types.h"

namespace hatch {

// Bounding box of the vertices referenced by triangles (all vertices if none).
Bounds computeBounds(const TriangleSoup& soup);

struct WeldedMesh {
  TriangleSoup mesh;            // same triangles, in the same order, on merged vertices
  std::vector<int> vertexMap;   // input vertex -> welded vertex
};

// Merges vertices closer than `tolerance` (model units, absolute). Deterministic.
// Triangles keep their order and winding; triangles that collapse keep their slot.
WeldedMesh weldVertices(const TriangleSoup& soup, double tolerance);

}  // namespace hatch
