#pragma once
// Small helpers shared by the view tests.

#include <cmath>

#include "hatch/view/camera.h"

namespace hatch::test {

inline CameraParams viewParams(double az, double el, bool ortho, double margin = -1.0, char up = 'y') {
  CameraParams p;
  p.azimuthDeg = az;
  p.elevationDeg = el;
  p.orthographic = ortho;
  p.margin = margin;
  p.up = up;
  return p;
}

// A unit cube [0,1]^3, 12 triangles wound outward.
inline TriangleSoup unitCube() {
  TriangleSoup s;
  for (int k = 0; k < 8; ++k) s.positions.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  s.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return s;
}

// Every triangle's winding reversed.
inline TriangleSoup reversed(TriangleSoup s) {
  for (Tri& t : s.triangles) std::swap(t[1], t[2]);
  return s;
}

}  // namespace hatch::test
