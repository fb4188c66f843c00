#pragma once
// Conservative bounds on the tone at a surface point without the k-nearest query of
// CrossField::normalAt, so the lines style can rule out a scan-line seed by its tone
// before it pays for the query. Internal to illustrate.
//   normalAt(p, t) is the normalised non-negative combination of the sign-aligned
//   normals g_j (n_j or -n_j, whichever agrees with the triangle normal n_T) of some
//   of the k nearest particles of p, or n_T itself. So it lies in the convex cone of
//   those g_j and n_T, and for any direction w, w . n >= min_g w . g when that minimum
//   is positive (w . S >= min * sum w_j >= min * |S|).
//   Which particles: for p in a cube cell of half-diagonal r and centre c, the k-th
//   nearest distance is 1-Lipschitz, so the k nearest of p lie within R_k(c) + 2r of c.
//   A cell keeps the cap (axis, half-angle) holding the normals of all the particles
//   there, sign-aligned to the axis; it is found when a point first falls in the cell.
//   Where the cap and n_T are within 90 degrees of each other, no g_j differs from its
//   cap-aligned normal, so every generator lies in the cap or is n_T, and w . n is at
//   least min(cos(angle(w, axis) + half-angle), w . n_T).
//   If then the view cosine's bound a = -v . n is positive, toneAt does not flip the
//   normal, its view cosine is at least a, and its light cosine at least the bound
//   for -l where that is positive. Margins (1e-9) cover rounding.

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hatch/core/types.h"
#include "hatch/illustrate/cross_field.h"

namespace hatch::detail {

// Lower bounds of toneAt's view cosine and light cosine (the view cosine without a light).
struct ToneBound {
  double view = -1.0;
  double light = -1.0;
};

class NormalBound {
 public:
  // `cell`: the side of the cube cells, model units (about the particle spacing).
  NormalBound(const CrossField& field, double cell);
  // The bound at surface point p on a triangle of unit normal nt, seen along the unit
  // `view` direction, lit from the unit `light` (nullptr: no light); false where no
  // bound is known (the normal may face away, p is outside the cells).
  bool toneBound(const Vec3& p, const Vec3& nt, const Vec3& view, const Vec3* light, ToneBound& out);

 private:
  // cosine <= 0: no cap (no particle near, or their normals spread too wide).
  struct Cap {
    Vec3 axis = Vec3::Zero();
    double cosine = 0.0, sine = 1.0;
  };
  const Cap* cellOf(const Vec3& p);
  Cap build(const Vec3& centre);

  const CrossField& field_;
  double cell_ = 1.0;
  Vec3 origin_ = Vec3::Zero();
  bool usable_ = false;
  std::unordered_map<std::uint64_t, Cap> cells_;
  std::vector<std::pair<size_t, double>> scratch_;
};

}  // namespace hatch::detail
