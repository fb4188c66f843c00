// Smooth contours: Hertzmann & Zorin 2000, "Illustrating smooth surfaces", section 4.1
// (zero set of n . (p - eye) with vertex normals interpolated over each triangle).
#include "smooth_contour.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <omp.h>

#include <Eigen/Geometry>

namespace hatch::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 faceNormal(const TriangleSoup& m, int t) {
  const Tri& f = m.triangles[t];
  const Vec3 n = (m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

int cornerOf(const Tri& f, int v) { return f[0] == v ? 0 : f[1] == v ? 1 : 2; }

int findRoot(std::vector<int>& parent, int c) {
  while (parent[c] != c) c = parent[c] = parent[parent[c]];
  return c;
}

// Triangle corner k's edge (f[k] -> f[k+1]) as an index into map.edges, -1 when unused.
// Each side writes its own slot.
std::vector<int> triangleEdges(const TriangleSoup& m, const EdgeMap& map) {
  std::vector<int> edge(3 * m.triangles.size(), -1);
  const int ne = static_cast<int>(map.edges.size());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < ne; ++k) {
    const Edge& e = map.edges[k];
    for (int s = e.first; s < e.first + e.count; ++s) {
      const Side& side = map.sides[s];
      edge[3 * static_cast<size_t>(side.tri) + cornerOf(m.triangles[side.tri], side.from)] = k;
    }
  }
  return edge;
}

// Corner c = 3 t + k -> the unit normal of its smoothing group (corners of one vertex
// joined through smooth edges), angle-weighted. The corners' shares are computed in
// parallel and summed per group in corner order, so the bits do not depend on the
// thread count.
std::vector<Vec3> cornerNormals(const TriangleSoup& m, const EdgeMap& map, const SmoothParts& parts,
                                const std::vector<int>& edgeOf) {
  const int nt = static_cast<int>(m.triangles.size());
  const size_t nc = 3 * m.triangles.size();
  std::vector<int> root(nc);  // a group's root is its lowest corner
  std::iota(root.begin(), root.end(), 0);
  auto unite = [&](int x, int y) {
    x = findRoot(root, x), y = findRoot(root, y);
    if (x != y) root[std::max(x, y)] = std::min(x, y);
  };
  for (size_t k = 0; k < map.edges.size(); ++k) {
    if (!parts.smooth[k]) continue;
    const Edge& e = map.edges[k];
    const int t0 = map.sides[e.first].tri, t1 = map.sides[e.first + 1].tri;
    for (int v : {e.a, e.b}) unite(3 * t0 + cornerOf(m.triangles[t0], v), 3 * t1 + cornerOf(m.triangles[t1], v));
  }
  for (size_t c = 0; c < nc; ++c) root[c] = root[root[c]];  // parents are lower: one pass flattens
  std::vector<Vec3> normal(nc, Vec3::Zero());
#pragma omp parallel for schedule(static)
  for (int t = 0; t < nt; ++t) {
    if (edgeOf[3 * static_cast<size_t>(t)] < 0) continue;  // not usable
    const Tri& f = m.triangles[t];
    const Vec3 n = parts.flip[t] * parts.normal[t];
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = m.positions[f[(k + 1) % 3]] - m.positions[f[k]];
      const Vec3 w = m.positions[f[(k + 2) % 3]] - m.positions[f[k]];
      normal[3 * static_cast<size_t>(t) + k] = std::atan2(u.cross(w).norm(), u.dot(w)) * n;
    }
  }
  // Sums in place at each group's root (the group's first corner, so a sum starts there).
  for (size_t c = 0; c < nc; ++c) {
    if (root[c] == static_cast<int>(c)) normal[c] = Vec3(Vec3::Zero() + normal[c]);
    else normal[root[c]] += normal[c];
  }
  const int ncInt = static_cast<int>(nc);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < ncInt; ++c) {
    if (root[c] != c) continue;
    const double len = normal[c].norm();
    normal[c] = len > 0 ? Vec3(normal[c] / len) : Vec3::Zero();
  }
#pragma omp parallel for schedule(static)
  for (int c = 0; c < ncInt; ++c)
    if (root[c] != c) normal[c] = normal[root[c]];
  return normal;
}

// The contour segment inside usable triangle t (g changes sign on two of its sides), if any.
// Each crossing is computed from the edge's lower vertex so both triangles of a smooth
// edge get the same point.
bool segmentIn(const TriangleSoup& m, const std::vector<int>& edgeOf, const std::vector<Vec3>& normal,
               const SmoothParts& parts, const Camera& cam, int t, ContourSegment& out) {
  const size_t c0 = 3 * static_cast<size_t>(t);
  if (edgeOf[c0] < 0) return false;  // not usable (every usable triangle has its three edges)
  const Tri& f = m.triangles[t];
  double g[3];
  for (int k = 0; k < 3; ++k) {
    const Vec3& n = normal[c0 + k];
    g[k] = cam.orthographic ? n.dot(cam.forward) : n.dot(m.positions[f[k]] - cam.eye);
  }
  Vec3 p[2];
  int key[2], found = 0;
  for (int k = 0; k < 3 && found < 2; ++k) {
    const int j = (k + 1) % 3;
    if ((g[k] >= 0) == (g[j] >= 0)) continue;
    const int lo = f[k] < f[j] ? k : j, hi = lo == k ? j : k;
    const double s = g[lo] / (g[lo] - g[hi]);
    p[found] = m.positions[f[lo]] + s * (m.positions[f[hi]] - m.positions[f[lo]]);
    const int e = edgeOf[c0 + k];
    key[found++] = e >= 0 && parts.smooth[e] ? e : -1;
  }
  if (found != 2) return false;
  out = {t, p[0], p[1], key[0], key[1]};
  return true;
}

// Triangle -> its candidate edges, in edge order (CSR: start has nt + 1 entries).
void edgesAround(const EdgeMap& map, const std::vector<char>& candidate, int nt, std::vector<int>& start,
                 std::vector<int>& around) {
  const int ne = static_cast<int>(map.edges.size());
  start.assign(static_cast<size_t>(nt) + 1, 0);
  for (int k = 0; k < ne; ++k)
    if (candidate[k]) {
      ++start[map.sides[map.edges[k].first].tri + 1];
      ++start[map.sides[map.edges[k].first + 1].tri + 1];
    }
  for (int t = 0; t < nt; ++t) start[t + 1] += start[t];
  around.resize(start[nt]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < ne; ++k)
    if (candidate[k]) {
      around[fill[map.sides[map.edges[k].first].tri]++] = k;
      around[fill[map.sides[map.edges[k].first + 1].tri]++] = k;
    }
}

}  // namespace

SmoothParts smoothParts(const TriangleSoup& mesh, const EdgeMap& map) {
  const double cosLimit = std::cos(kSplitAngleDeg * kPi / 180.0);
  const int ne = static_cast<int>(map.edges.size()), nt = static_cast<int>(mesh.triangles.size());
  SmoothParts out{std::vector<char>(ne, 0), std::vector<signed char>(nt, 0), std::vector<Vec3>(nt)};
#pragma omp parallel for schedule(static)
  for (int t = 0; t < nt; ++t) {
    const Tri& f = mesh.triangles[t];
    const int nv = static_cast<int>(mesh.positions.size());
    const bool inRange = std::all_of(f.begin(), f.end(), [&](int v) { return v >= 0 && v < nv; });
    out.normal[t] = inRange ? faceNormal(mesh, t) : Vec3::Zero();
  }
  // Candidates: two triangles, normals (made consistent across the edge) close enough.
  std::vector<char> candidate(ne, 0);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < ne; ++k) {
    const Edge& e = map.edges[k];
    if (e.count != 2) continue;
    const Side& s0 = map.sides[e.first];
    const Side& s1 = map.sides[e.first + 1];
    const double same = s0.from == s1.from ? -1.0 : 1.0;  // both run the same way: wound inconsistently
    candidate[k] = same * out.normal[s0.tri].dot(out.normal[s1.tri]) >= cosLimit;
  }
  // Orientation: breadth first over candidate edges from the lowest unvisited triangle,
  // flipping a triangle wound against the one it is reached from.
  std::vector<int> start, around;
  edgesAround(map, candidate, nt, start, around);
  auto sameWay = [&](int k) { return map.sides[map.edges[k].first].from == map.sides[map.edges[k].first + 1].from; };
  std::vector<int> queue;
  queue.reserve(nt);
  for (int root = 0; root < nt; ++root) {
    if (out.flip[root] != 0) continue;
    out.flip[root] = 1;
    queue.assign(1, root);
    for (size_t q = 0; q < queue.size(); ++q) {
      const int t = queue[q];
      for (int i = start[t]; i < start[t + 1]; ++i) {
        const int k = around[i];
        const Edge& e = map.edges[k];
        const int u = map.sides[e.first].tri == t ? map.sides[e.first + 1].tri : map.sides[e.first].tri;
        if (out.flip[u] != 0) continue;
        out.flip[u] = static_cast<signed char>(sameWay(k) ? -out.flip[t] : out.flip[t]);
        queue.push_back(u);
      }
    }
  }
  // Smooth: a candidate whose two triangles ended up oriented alike (not on a Moebius seam).
#pragma omp parallel for schedule(static)
  for (int k = 0; k < ne; ++k) {
    if (!candidate[k]) continue;
    const Edge& e = map.edges[k];
    const int f0 = out.flip[map.sides[e.first].tri], f1 = out.flip[map.sides[e.first + 1].tri];
    out.smooth[k] = sameWay(k) ? f0 != f1 : f0 == f1;
  }
  return out;
}

ContourNormals contourNormals(const TriangleSoup& m, const EdgeMap& map, const SmoothParts& parts) {
  ContourNormals out;
  out.edgeOf = triangleEdges(m, map);
  out.normal = cornerNormals(m, map, parts, out.edgeOf);
  return out;
}

std::vector<ContourSegment> smoothContour(const TriangleSoup& m, const ContourNormals& normals,
                                          const SmoothParts& parts, const Camera& cam) {
  const std::vector<int>& edgeOf = normals.edgeOf;
  const std::vector<Vec3>& normal = normals.normal;
  // Each thread takes a contiguous range of triangles (static schedule) and the ranges are
  // joined in thread order: triangle order for any thread count.
  const int nt = static_cast<int>(m.triangles.size());
  std::vector<std::vector<ContourSegment>> perThread(omp_get_max_threads());
#pragma omp parallel
  {
    std::vector<ContourSegment>& out = perThread[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (int t = 0; t < nt; ++t) {
      ContourSegment c;
      if (segmentIn(m, edgeOf, normal, parts, cam, t, c)) out.push_back(c);
    }
  }
  std::vector<ContourSegment> out;
  for (const auto& v : perThread) out.insert(out.end(), v.begin(), v.end());
  return out;
}

TriangleRings::TriangleRings(const TriangleSoup& mesh, const EdgeMap& map) : mesh_(mesh) {
  const size_t nv = mesh.positions.size();
  std::vector<char> usable(mesh.triangles.size(), 0);
  for (const Side& s : map.sides) usable[s.tri] = 1;
  start_.assign(nv + 1, 0);
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    if (usable[t])
      for (int v : mesh.triangles[t]) ++start_[v + 1];
  for (size_t v = 0; v < nv; ++v) start_[v + 1] += start_[v];
  tris_.resize(start_[nv]);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    if (usable[t])
      for (int v : mesh.triangles[t]) tris_[fill[v]++] = static_cast<int>(t);
}

std::vector<int> TriangleRings::twoRing(int tri) const {
  auto ringOf = [&](const std::vector<int>& seeds) {
    std::vector<int> ring;
    for (int t : seeds)
      for (int v : mesh_.triangles[t]) ring.insert(ring.end(), tris_.begin() + start_[v], tris_.begin() + start_[v + 1]);
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    return ring;
  };
  return ringOf(ringOf({tri}));
}

}  // namespace hatch::detail
