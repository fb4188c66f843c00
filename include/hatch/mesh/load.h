#pragma once
// Mesh input: OBJ, PLY (ASCII/binary), STL (ASCII/binary), OFF through OpenMesh's
// readers, imported into a plain soup so that no face is lost or detached.

#include <string>

#include "hatch/core/types.h"

namespace hatch {

struct LoadReport {
  size_t verticesRead = 0;      // vertices in the file
  size_t facesRead = 0;         // faces in the file (polygons count once)
  size_t polygonsTriangulated = 0;
  size_t degenerateDropped = 0; // zero-area or repeated-index triangles
  size_t duplicateDropped = 0;  // same three vertices as an earlier triangle (any order/winding)
};

// Throws Error(Input) naming the file and the cause: missing, unreadable, unknown
// format, parse error (with line or byte offset where known), no faces, NaN/Inf
// coordinates, face index out of range.
TriangleSoup loadMesh(const std::string& path, LoadReport* report = nullptr);

}  // namespace hatch
