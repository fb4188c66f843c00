#pragma once
// Mesh input: OBJ, PLY (ASCII/binary), STL (ASCII/binary), OFF, parsed by the
// loader's own scanners (one pass over the memory-mapped file) into a plain soup,
// so that no face is lost or detached.
//
// Faces keep the file's vertex indices (0-based; OBJ's 1-based and negative,
// relative indices are resolved), so non-manifold edges and vertices, fins,
// bow-ties, flipped faces and soups come through as they are. Positions are in
// the file's model units, in double precision for OBJ, OFF and PLY and as the
// file's floats for STL, whose exactly equal corner positions share one vertex.
// Polygons are triangulated: a fan from the first vertex when strictly convex in
// the plane of their Newell normal, ear clipping otherwise (non-convex, or flat
// corners); winding is kept.
// Dropped: degenerate triangles (a repeated index, or zero area: |cross| <= 1e-12
// of the longest edge squared) and, unless LoadParams says otherwise, duplicates
// (the same three indices as an earlier triangle, in any order or winding);
// unreferenced vertices stay.

#include <cstdint>
#include <string>

#include <Eigen/Geometry>  // cross(): users of loaded soups (and tests/support) need it

#include "hatch/core/types.h"

namespace hatch {

struct LoadReport {
  size_t verticesRead = 0;      // vertices in the file (STL: distinct corner positions)
  size_t facesRead = 0;         // faces in the file (polygons count once)
  size_t polygonsTriangulated = 0;
  size_t degenerateDropped = 0; // zero-area or repeated-index triangles
  size_t duplicateDropped = 0;  // same three vertices as an earlier triangle (any order/winding)
  std::uint64_t contentHash = 0;  // fnv1a64 (core/hash.h) of the file's bytes, for provenance
};

// What makes a part of the model (--pens-by), each part in order of first appearance:
//   Material: the OBJ `usemtl` in force, with its `Kd` colour when a `mtllib` file
//             beside the model defines it (a missing .mtl file is not an error);
//   Group:    the OBJ group (`g`; `o` in a file without groups);
//   Color:    the PLY face colour (red, green, blue face properties), or the OBJ
//             material's Kd (materials of one colour are one part), named "#rrggbb".
// Faces before the first name, materials without Kd (Color) and every face of a file
// without that information (STL, OFF, a PLY without face colours) are the part "default".
enum class PartsBy { None, Material, Group, Color };

struct LoadParams {
  // Drop faces on the same three vertices as an earlier face (any order or winding).
  // false keeps them, e.g. to study a model's back-to-back twin faces as they are.
  bool dropDuplicates = true;
  // Not None: fill TriangleSoup::triangleParts and parts (at least one part).
  PartsBy partsBy = PartsBy::None;
};

// Throws Error(Input) naming the file and the cause: missing, unreadable, unknown
// format, parse error (with line or byte offset where known), no faces, NaN/Inf
// coordinates, face index out of range.
// Formats by extension, case-insensitive: .obj .ply .stl .off. A binary STL is one
// of exactly 84 + 50 n bytes, whatever its header says.
TriangleSoup loadMesh(const std::string& path, LoadReport* report = nullptr, const LoadParams& options = {});

// One line for the CLI, e.g. "dropped 3 degenerate, 1 duplicate faces";
// "" when nothing was dropped.
std::string describeDrops(const LoadReport& report);

}  // namespace hatch
