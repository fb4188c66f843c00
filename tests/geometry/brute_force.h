#pragma once
// The reference for the geometry tests: closest point over every triangle of a soup,
// the lexicographic minimum of (squared distance, index), as TriangleIndex defines it.

#include <limits>
#include <vector>

#include "hatch/geometry/triangle_index.h"

namespace hatch::test {

struct Brute {
  int triangle = -1;
  Vec3 position = Vec3::Zero();
  double d2 = std::numeric_limits<double>::infinity();
};

// `d2s`, if given, receives every triangle's squared distance.
inline Brute bruteClosest(const TriangleSoup& s, const Vec3& p, std::vector<double>* d2s = nullptr) {
  Brute best;
  if (d2s) d2s->resize(s.triangles.size());
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    const Tri& f = s.triangles[t];
    const Vec3 q = closestPointOnTriangle(p, s.positions[f[0]], s.positions[f[1]], s.positions[f[2]]);
    const double d2 = (p - q).squaredNorm();
    if (d2s) (*d2s)[t] = d2;
    if (d2 < best.d2) best = {static_cast<int>(t), q, d2};
  }
  return best;
}

}  // namespace hatch::test
