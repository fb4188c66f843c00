#pragma once
// The nanoflann dataset adaptor over points held by reference (model units),
// shared by the solver's neighbour search, the field interpolation and the tools.
// The points must outlive the adaptor and any kd-tree built on it. Needs no
// nanoflann header itself.

#include <cstddef>
#include <vector>

#include "hatch/core/types.h"

namespace hatch::detail {

struct PointCloud {
  const std::vector<Vec3>& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return points[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

}  // namespace hatch::detail
