#pragma once
// Private to src/mesh: the part of every face of a scan (load.h, PartsBy).

#include <string>
#include <vector>

#include "hatch/mesh/load.h"
#include "scan.h"

namespace hatch::detail {

struct FaceParts {
  std::vector<int> face;         // the part of each face of the scan, an index into `parts`
  std::vector<MeshPart> parts;   // in order of first appearance; at least one
};

// `path` is the model file (OBJ material libraries are looked up beside it). Never
// throws on missing or unreadable material libraries: their colours are just absent.
FaceParts faceParts(const std::string& path, const Scan& scan, PartsBy by);

}  // namespace hatch::detail
