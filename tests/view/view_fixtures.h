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

// A coarse UV sphere (radius 1, centre 0): `bands` latitude bands by `sectors` longitude
// quads, every other ring of vertices turned by half a sector (so the mesh edges zigzag
// around the outline), quads split in two, pole bands as fans; wound outward.
inline TriangleSoup offsetRingSphere(int bands = 12, int sectors = 24) {
  constexpr double kPi = 3.14159265358979323846;
  TriangleSoup s;
  s.positions.emplace_back(0, 1, 0);
  for (int i = 1; i < bands; ++i) {
    const double polar = kPi * i / bands;
    for (int j = 0; j < sectors; ++j) {
      const double az = 2 * kPi * (j + 0.5 * (i % 2)) / sectors;
      s.positions.emplace_back(std::sin(polar) * std::cos(az), std::cos(polar), std::sin(polar) * std::sin(az));
    }
  }
  s.positions.emplace_back(0, -1, 0);
  const int south = static_cast<int>(s.positions.size()) - 1;
  auto at = [&](int ring, int j) { return 1 + (ring - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) {
    s.triangles.push_back({0, at(1, j + 1), at(1, j)});
    s.triangles.push_back({south, at(bands - 1, j), at(bands - 1, j + 1)});
    for (int i = 1; i + 1 < bands; ++i) {
      s.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return s;
}

// Every triangle's winding reversed.
inline TriangleSoup reversed(TriangleSoup s) {
  for (Tri& t : s.triangles) std::swap(t[1], t[2]);
  return s;
}

}  // namespace hatch::test
