// Tiled z-buffer rasterizer (pixel-centre sampling, perspective-correct depth, near
// clipping), deterministic for any thread count: each tile is written by one loop
// iteration and depth ties go to the lowest triangle index.
#include "hatch/view/depth_buffer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Geometry>
#include <omp.h>

#include "core/big_buffer.h"
#include "hatch/core/error.h"

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace hatch {
namespace {

constexpr int kTile = 32;  // tile side, pixels
constexpr float kFar = std::numeric_limits<float>::infinity();

// The buffer's arrays and the scratch below are tens of MB at 829k faces and a 2048^2
// buffer; their fresh 4 KB pages cost more to fault in than the rasterizing (core/big_buffer.h).
using detail::BigVector;

// Room for n values in v, its whole 2 MB pages advised as transparent huge pages before
// anything touches them.
template <class T>
void reserveHuge(std::vector<T>& v, size_t n) {
  v.reserve(n);
#ifdef __linux__
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  const uintptr_t a = (reinterpret_cast<uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t e = reinterpret_cast<uintptr_t>(v.data() + n) & ~(kHuge - 1);
  if (e > a) madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE);  // advice only
#endif
}

// A vertex in pixel coordinates; w = 1/depth (perspective) or depth (orthographic),
// the quantity that is linear in screen space.
struct ScreenVertex {
  double x = 0, y = 0, w = 0;
};
using ScreenTri = std::array<ScreenVertex, 3>;

struct Projector {
  const Camera& cam;
  double ppu;
  ScreenVertex operator()(const Vec3& c) const {  // c: camera space
    const Eigen::Vector4d clip = cam.projection * Eigen::Vector4d(c.x(), c.y(), c.z(), 1.0);
    const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
    const double depth = -c.z();
    return {0.5 * (nx + 1.0) * cam.width * ppu, 0.5 * (1.0 - ny) * cam.height * ppu,
            cam.orthographic ? depth : 1.0 / depth};
  }
};

// Sutherland-Hodgman clip of a camera-space triangle against depth >= near; fans the
// result (3 or 4 vertices) into `out`.
void clipNear(const std::array<Vec3, 3>& v, double nearPlane, std::vector<std::array<Vec3, 3>>& out) {
  std::array<Vec3, 4> poly;
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = v[k];
    const Vec3& b = v[(k + 1) % 3];
    const double da = -a.z() - nearPlane, db = -b.z() - nearPlane;
    if (da >= 0) poly[n++] = a;
    if ((da >= 0) != (db >= 0)) poly[n++] = a + (da / (da - db)) * (b - a);
  }
  for (int k = 1; k + 1 < n; ++k) out.push_back({poly[0], poly[k], poly[k + 1]});
}

// The pixels whose centres lie in a screen triangle's bounding box: columns i0..i1, rows
// j0..j1 (pixel i's centre is i + 0.5, so minX <= i + 0.5 <= maxX), each clamped to one
// past the buffer's edges; empty (i0 > i1 or j0 > j1) for most triangles of a fine mesh,
// and for a triangle with a non-finite coordinate.
using PixelBox = std::array<int, 4>;  // i0, j0, i1, j1

PixelBox pixelBox(const ScreenTri& t, int cols, int rows) {
  const double minX = std::min({t[0].x, t[1].x, t[2].x}), maxX = std::max({t[0].x, t[1].x, t[2].x});
  const double minY = std::min({t[0].y, t[1].y, t[2].y}), maxY = std::max({t[0].y, t[1].y, t[2].y});
  if (!std::isfinite(minX + maxX + minY + maxY)) return {1, 1, 0, 0};
  auto at = [](double v, int n) { return static_cast<int>(std::clamp(v, -1.0, double(n))); };
  return {at(std::ceil(minX - 0.5), cols), at(std::ceil(minY - 0.5), rows), at(std::floor(maxX - 0.5), cols),
          at(std::floor(maxY - 0.5), rows)};
}

// Draws one screen triangle, of pixel box `box`, into the pixels of the tile [x0, x1) x [y0, y1).
void rasterize(const ScreenTri& t, const PixelBox& box, int id, bool perspective, int x0, int y0, int x1, int y1,
               int cols, float* depth, int* tri) {
  const ScreenVertex &a = t[0], &b = t[1], &c = t[2];
  const int i0 = std::max(x0, box[0]), i1 = std::min(x1 - 1, box[2]);
  const int j0 = std::max(y0, box[1]), j1 = std::min(y1 - 1, box[3]);
  if (i0 > i1 || j0 > j1) return;
  const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (!(std::abs(area) > 0) || !std::isfinite(area)) return;
  const double inv = 1.0 / area;
  for (int j = j0; j <= j1; ++j) {
    const double py = j + 0.5;
    for (int i = i0; i <= i1; ++i) {
      const double px = i + 0.5;
      // Barycentric weights (positive inside for either winding).
      const double l0 = ((c.x - b.x) * (py - b.y) - (c.y - b.y) * (px - b.x)) * inv;
      if (l0 < 0) continue;
      const double l1 = ((a.x - c.x) * (py - c.y) - (a.y - c.y) * (px - c.x)) * inv;
      if (l1 < 0) continue;
      const double l2 = ((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x)) * inv;
      if (l2 < 0) continue;
      const double w = l0 * a.w + l1 * b.w + l2 * c.w;
      const float d = static_cast<float>(perspective ? 1.0 / w : w);
      const size_t k = static_cast<size_t>(j) * cols + i;
      if (d < depth[k] || (d == depth[k] && id < tri[k])) {
        depth[k] = d;
        tri[k] = id;
      }
    }
  }
}

// The screen triangles to draw: soup triangles wholly in front of the near plane
// (by index) plus clipped pieces (with the index of the triangle they came from).
struct ScreenScene {
  BigVector<ScreenVertex> vertices;    // per soup vertex
  BigVector<int> direct;               // soup triangles drawn from `vertices`
  std::vector<ScreenTri> pieces;       // clipped pieces
  std::vector<int> pieceTri;           // their soup triangle
};

ScreenScene project(const TriangleSoup& soup, const Camera& cam, double ppu) {
  const int nv = static_cast<int>(soup.positions.size());
  const int nt = static_cast<int>(soup.triangles.size());
  const bool clip = !cam.orthographic;
  BigVector<char> inFront(nv);
  ScreenScene s;
  s.vertices.resize(nv);
  const Projector proj{cam, ppu};
  const Eigen::Matrix3d r = cam.view.block<3, 3>(0, 0);
  const Vec3 tr = cam.view.block<3, 1>(0, 3);
  // Camera space, recomputed (the same bits) for the few clipped triangles instead of kept.
  auto camPos = [&](int v) -> Vec3 { return r * soup.positions[v] + tr; };
#pragma omp parallel for schedule(static)
  for (int v = 0; v < nv; ++v) {
    const Vec3 c = camPos(v);
    s.vertices[v] = proj(c);
    inFront[v] = !clip || -c.z() >= cam.nearPlane;
  }
  // Per triangle: 0 behind the near plane, 1 wholly in front, 2 crossing, 3 bad index.
  BigVector<char> state(nt);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < nt; ++t) {
    const Tri& f = soup.triangles[t];
    if (f[0] < 0 || f[1] < 0 || f[2] < 0 || f[0] >= nv || f[1] >= nv || f[2] >= nv) {
      state[t] = 3;
      continue;
    }
    const int n = inFront[f[0]] + inFront[f[1]] + inFront[f[2]];
    state[t] = n == 3 ? 1 : n > 0 ? 2 : 0;
  }
  s.direct.reserve(nt);
  for (int t = 0; t < nt; ++t) {
    if (state[t] == 1) {
      s.direct.push_back(t);
    } else if (state[t] == 2) {
      const Tri& f = soup.triangles[t];
      std::vector<std::array<Vec3, 3>> parts;
      clipNear({camPos(f[0]), camPos(f[1]), camPos(f[2])}, cam.nearPlane, parts);
      for (const auto& p : parts) {
        s.pieces.push_back({proj(p[0]), proj(p[1]), proj(p[2])});
        s.pieceTri.push_back(t);
      }
    } else if (state[t] == 3) {
      throw Error(Error::Kind::Input, "", "triangle " + std::to_string(t) + " has a vertex index out of range");
    }
  }
  return s;
}

// Items with a pixel centre in each kTile x kTile tile (by their pixel boxes), in item
// order (counting sort); an item whose box holds no pixel centre is in no tile.
struct TileBins {
  int tilesX = 0, tilesY = 0;
  std::vector<int> start;    // per tile, offsets into entries (tiles + 1 values)
  BigVector<int> entries;    // item indices
  BigVector<PixelBox> pixels;  // per item
};

template <class ItemFn>
TileBins binItems(int nItems, const ItemFn& item, int cols, int rows) {
  TileBins bins;
  const int tx = bins.tilesX = (cols + kTile - 1) / kTile;
  const int ty = bins.tilesY = (rows + kTile - 1) / kTile;
  bins.pixels.resize(nItems);
  BigVector<std::array<int, 4>> box(nItems);  // tile range x0, y0, x1, y1 (inclusive)
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nItems; ++k) {
    const PixelBox p = bins.pixels[k] = pixelBox(item(k), cols, rows);
    const int i0 = std::max(0, p[0]), j0 = std::max(0, p[1]);
    const int i1 = std::min(cols - 1, p[2]), j1 = std::min(rows - 1, p[3]);
    box[k] = i0 > i1 || j0 > j1 ? std::array<int, 4>{1, 1, 0, 0}
                                : std::array<int, 4>{i0 / kTile, j0 / kTile, i1 / kTile, j1 / kTile};
  }
  // Counted and filled by contiguous chunks of items, one per thread: chunk c's items go
  // after those of chunks < c in every tile, so each tile lists its items in item order
  // whatever the number of chunks.
  const size_t nTiles = static_cast<size_t>(tx) * ty;
  const int nChunks = std::max(1, std::min(omp_get_max_threads(), nItems / 4096 + 1));
  auto chunkBegin = [&](int c) { return static_cast<int>(static_cast<long long>(nItems) * c / nChunks); };
  std::vector<std::vector<size_t>> at(nChunks, std::vector<size_t>(nTiles, 0));  // per chunk: count, then offset
#pragma omp parallel for schedule(static, 1)
  for (int c = 0; c < nChunks; ++c)
    for (int k = chunkBegin(c); k < chunkBegin(c + 1); ++k)
      for (int y = box[k][1]; y <= box[k][3]; ++y)
        for (int x = box[k][0]; x <= box[k][2]; ++x) ++at[c][static_cast<size_t>(y) * tx + x];
  bins.start.assign(nTiles + 1, 0);
  size_t total = 0;
  for (size_t t = 0; t < nTiles; ++t) {
    if (total > (size_t(1) << 30)) break;
    bins.start[t] = static_cast<int>(total);
    for (int c = 0; c < nChunks; ++c) total += std::exchange(at[c][t], total);
  }
  if (total > (size_t(1) << 30)) throw Error(Error::Kind::Runtime, "", "depth buffer: too many triangle-tile overlaps");
  bins.start[nTiles] = static_cast<int>(total);
  bins.entries.resize(total);
#pragma omp parallel for schedule(static, 1)
  for (int c = 0; c < nChunks; ++c)
    for (int k = chunkBegin(c); k < chunkBegin(c + 1); ++k)
      for (int y = box[k][1]; y <= box[k][3]; ++y)
        for (int x = box[k][0]; x <= box[k][2]; ++x) bins.entries[at[c][static_cast<size_t>(y) * tx + x]++] = k;
  return bins;
}

}  // namespace

DepthBuffer::DepthBuffer(const TriangleSoup& soup, const Camera& camera, double pixelsPerUnit)
    : ppu_(pixelsPerUnit), camera_(camera) {
  if (!(pixelsPerUnit > 0) || !std::isfinite(pixelsPerUnit))
    throw Error(Error::Kind::Usage, "", "depth buffer resolution must be positive");
  const double c = std::ceil(camera.width * ppu_), r = std::ceil(camera.height * ppu_);
  if (!(c * r <= kMaxDepthBufferPixels)) throw Error(Error::Kind::Usage, "", "depth buffer too large");
  cols_ = std::max(1, static_cast<int>(c));
  rows_ = std::max(1, static_cast<int>(r));
  reserveHuge(depth_, static_cast<size_t>(cols_) * rows_);
  reserveHuge(triangle_, static_cast<size_t>(cols_) * rows_);
  depth_.assign(static_cast<size_t>(cols_) * rows_, kFar);
  triangle_.assign(depth_.size(), -1);

  const ScreenScene scene = project(soup, camera, ppu_);
  const int nDirect = static_cast<int>(scene.direct.size());
  const int nItems = nDirect + static_cast<int>(scene.pieces.size());
  auto item = [&](int k) -> ScreenTri {
    if (k >= nDirect) return scene.pieces[k - nDirect];
    const Tri& f = soup.triangles[scene.direct[k]];
    return {scene.vertices[f[0]], scene.vertices[f[1]], scene.vertices[f[2]]};
  };
  auto itemTri = [&](int k) { return k < nDirect ? scene.direct[k] : scene.pieceTri[k - nDirect]; };

  // Bin items into tiles, then rasterize tiles; each iteration writes only its own tile's pixels.
  const TileBins bins = binItems(nItems, item, cols_, rows_);
  const int tilesX = bins.tilesX, nTiles = bins.tilesX * bins.tilesY;
  const std::vector<int>& start = bins.start;
  const BigVector<int>& entries = bins.entries;
  const bool perspective = !camera.orthographic;
#pragma omp parallel for schedule(dynamic, 4)
  for (int tile = 0; tile < nTiles; ++tile) {
    const int x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
    const int x1 = std::min(cols_, x0 + kTile), y1 = std::min(rows_, y0 + kTile);
    for (int e = start[tile]; e < start[tile + 1]; ++e)
      rasterize(item(entries[e]), bins.pixels[entries[e]], itemTri(entries[e]), perspective, x0, y0, x1, y1, cols_,
                depth_.data(), triangle_.data());
  }
}

double DepthBuffer::depthAt(double x, double y) const {
  const double i = std::floor(x * ppu_), j = std::floor(y * ppu_);
  if (!(i >= 0 && j >= 0 && i < cols_ && j < rows_)) return INFINITY;
  return pixelDepth(static_cast<int>(i), static_cast<int>(j));
}

int DepthBuffer::triangleAt(double x, double y) const {
  const double i = std::floor(x * ppu_), j = std::floor(y * ppu_);
  if (!(i >= 0 && j >= 0 && i < cols_ && j < rows_)) return -1;
  return pixelTriangle(static_cast<int>(i), static_cast<int>(j));
}

double DepthBuffer::farthestAround(double x, double y) const {
  const double fi = std::floor(x * ppu_ - 0.5), fj = std::floor(y * ppu_ - 0.5);
  if (!(fi >= 0 && fj >= 0 && fi + 1 < cols_ && fj + 1 < rows_)) return INFINITY;
  const int i = static_cast<int>(fi), j = static_cast<int>(fj);
  return std::max({pixelDepth(i, j), pixelDepth(i + 1, j), pixelDepth(i, j + 1), pixelDepth(i + 1, j + 1)});
}

bool DepthBuffer::visible(const Vec3& p, double tolerance) const {
  const Vec3 q = camera_.toDrawing(p);
  if (!camera_.orthographic && !(q.z() >= camera_.nearPlane)) return false;
  return q.z() <= farthestAround(q.x(), q.y()) + tolerance;
}

}  // namespace hatch
