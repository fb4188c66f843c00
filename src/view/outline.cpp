// The outline layer: contour, boundary, non-manifold (and crease) edges of the welded
// mesh, hidden parts removed against the depth buffer, pieces chained into polylines.
#include "hatch/view/outline.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>

#include "edge_map.h"
#include "hatch/core/error.h"
#include "hatch/mesh/weld.h"

namespace hatch {
namespace {

using detail::Edge;
using detail::EdgeMap;
using detail::Side;

constexpr double kPi = 3.14159265358979323846;

int opposite(const Tri& f, int a, int b) {
  for (int k : f)
    if (k != a && k != b) return k;
  return f[0];
}

// Contour test: d_T = side of triangle T's opposite vertex relative to the plane through
// the edge and the eye (orthographic: containing the viewing axis). A triangle wound
// a -> b faces the eye iff d_T > 0 (b -> a: iff d_T < 0). The second triangle is taken
// with the winding consistent with the first (its own winding does not matter), so for
// nonzero d this is d0 * d1 > 0, winding-free. An edge-on triangle (d = 0) counts as
// back-facing, as in the classic facing test, so silhouettes through edge-on faces
// (axis-aligned views of symmetric models) stay closed.
bool isContour(const TriangleSoup& m, const Edge& e, const Side& s0, const Side& s1, const Camera& cam) {
  const Vec3& a = m.positions[e.a];
  const Vec3& b = m.positions[e.b];
  const Vec3 n = (b - a).cross(cam.orthographic ? cam.forward : Vec3(a - cam.eye));
  const double d0 = n.dot(m.positions[opposite(m.triangles[s0.tri], e.a, e.b)] - a);
  const double d1 = n.dot(m.positions[opposite(m.triangles[s1.tri], e.a, e.b)] - a);
  const double o = s0.from == e.a ? 1.0 : -1.0;  // the first triangle's winding along a -> b
  return (d0 * o > 0) != (-d1 * o > 0);
}

// Dihedral test with the second normal flipped when the pair is wound inconsistently
// (both triangles run along the edge in the same direction).
bool isCrease(const TriangleSoup& m, const Side& s0, const Side& s1, double cosLimit) {
  auto normal = [&](int t) {
    const Tri& f = m.triangles[t];
    return (m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]).normalized();
  };
  Vec3 n0 = normal(s0.tri), n1 = normal(s1.tri);
  if (s0.from == s1.from) n1 = -n1;
  return n0.dot(n1) < cosLimit;
}

std::vector<char> pickEdges(const TriangleSoup& m, const EdgeMap& map, const Camera& cam, const OutlineParams& p) {
  const int ne = static_cast<int>(map.edges.size());
  const double cosLimit = std::cos(p.creaseAngleDeg * kPi / 180.0);
  std::vector<char> pick(ne, 0);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < ne; ++k) {
    const Edge& e = map.edges[k];
    if (e.count != 2) {
      pick[k] = 1;  // boundary or non-manifold
      continue;
    }
    const Side& s0 = map.sides[e.first];
    const Side& s1 = map.sides[e.first + 1];
    pick[k] = isContour(m, e, s0, s1, cam) || (p.creases && isCrease(m, s0, s1, cosLimit));
  }
  return pick;
}

// A visible piece of an edge: drawing-space segment; vertex ids at ends that are
// mesh vertices (-1 where the piece ends at a visibility change or near clip).
struct Piece {
  int from = -1, to = -1;
  Vec2 p0, p1;
};

struct Sampler {
  const TriangleSoup& mesh;
  const EdgeMap& map;
  const Camera& cam;
  const DepthBuffer& depth;
  double tolerance, slackCap, step;

  bool visible(const Vec3& p, const Edge& e, double tol) const {
    const Vec3 q = cam.toDrawing(p);
    if (!cam.orthographic && !(q.z() >= cam.nearPlane)) return false;
    if (!(q.x() >= 0 && q.x() <= cam.width && q.y() >= 0 && q.y() <= cam.height)) return false;  // off the page
    const double ppu = depth.pixelsPerUnit();
    const double fi = std::floor(q.x() * ppu - 0.5), fj = std::floor(q.y() * ppu - 0.5);
    if (!std::isfinite(fi) || !std::isfinite(fj)) return false;
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) {
        const double i = fi + di, j = fj + dj;
        if (i < 0 || j < 0 || i >= depth.cols() || j >= depth.rows()) return true;  // nothing covers it
        const int t = depth.pixelTriangle(static_cast<int>(i), static_cast<int>(j));
        if (t < 0 || q.z() <= depth.pixelDepth(static_cast<int>(i), static_cast<int>(j)) + tol) return true;
        for (int s = e.first; s < e.first + e.count; ++s)
          if (map.sides[s].tri == t) return true;
      }
    return false;
  }

  // Parameter range of the edge in front of the near plane (perspective), or empty.
  bool frontRange(const Vec3& a, const Vec3& b, double& t0, double& t1) const {
    t0 = 0, t1 = 1;
    if (cam.orthographic) return true;
    const double da = (a - cam.eye).dot(cam.forward) - cam.nearPlane;
    const double db = (b - cam.eye).dot(cam.forward) - cam.nearPlane;
    if (da < 0 && db < 0) return false;
    if (da < 0) t0 = da / (da - db);
    if (db < 0) t1 = da / (da - db);
    return t1 > t0;
  }

  void sample(const Edge& e, std::vector<Piece>& out) const;
};

void Sampler::sample(const Edge& e, std::vector<Piece>& out) const {
  const Vec3& a = mesh.positions[e.a];
  const Vec3& b = mesh.positions[e.b];
  double t0, t1;
  if (!frontRange(a, b, t0, t1)) return;
  auto at = [&](double t) { return Vec3(a + t * (b - a)); };
  const Vec3 qa = cam.toDrawing(at(t0)), qb = cam.toDrawing(at(t1));
  const double len = (qb - qa).head<2>().norm();
  if (!std::isfinite(len)) return;
  const int n = static_cast<int>(std::clamp(std::ceil(len / step), 1.0, 100000.0));
  // Slope allowance: 1.5 pixels of the edge's own depth change.
  const double slope = len > 0 ? std::abs(qb.z() - qa.z()) / len : 0.0;
  const double tol = tolerance + std::min(slackCap, slope * 1.5 / depth.pixelsPerUnit());
  auto param = [&](int k) { return t0 + (t1 - t0) * k / n; };
  auto vis = [&](double t) { return visible(at(t), e, tol); };
  // Bisection between a visible parameter and a hidden one: returns the last visible.
  auto boundary = [&](double in, double outT) {
    for (int it = 0; it < 8; ++it) {
      const double mid = 0.5 * (in + outT);
      (vis(mid) ? in : outT) = mid;
    }
    return in;
  };
  auto emit = [&](double s, double t, bool startsAtVertex, bool endsAtVertex) {
    Piece p;
    p.from = startsAtVertex ? e.a : -1;
    p.to = endsAtVertex ? e.b : -1;
    p.p0 = cam.toDrawing(at(s)).head<2>();
    p.p1 = cam.toDrawing(at(t)).head<2>();
    if ((p.p1 - p.p0).norm() > 1e-9) out.push_back(p);
  };
  bool prev = vis(param(0));
  double runStart = param(0);
  bool runFromVertex = prev && t0 == 0.0;
  for (int k = 1; k <= n; ++k) {
    const bool cur = vis(param(k));
    if (cur && !prev) {
      runStart = boundary(param(k), param(k - 1));
      runFromVertex = false;
    } else if (!cur && prev) {
      emit(runStart, boundary(param(k - 1), param(k)), runFromVertex, false);
    }
    prev = cur;
  }
  if (prev) emit(runStart, param(n), runFromVertex, t1 == 1.0);
}

// Pairs the piece ends meeting at mesh vertices: end e = 2 * piece + side (side 0 at
// p0 / from, 1 at p1 / to). Two ends at a vertex always join; where three or more meet,
// the straightest pairs join (turn under 60 degrees), greedily, the rest stay ends.
std::vector<int> pairEnds(const std::vector<Piece>& pieces) {
  const int np = static_cast<int>(pieces.size());
  std::vector<std::pair<int, int>> at;  // (vertex, end)
  for (int k = 0; k < np; ++k) {
    if (pieces[k].from >= 0) at.push_back({pieces[k].from, 2 * k});
    if (pieces[k].to >= 0) at.push_back({pieces[k].to, 2 * k + 1});
  }
  std::sort(at.begin(), at.end());
  auto away = [&](int e) {  // unit direction leaving the vertex along the piece
    const Piece& p = pieces[e / 2];
    const Vec2 d = e % 2 == 0 ? Vec2(p.p1 - p.p0) : Vec2(p.p0 - p.p1);
    return Vec2(d.normalized());
  };
  std::vector<int> partner(2 * static_cast<size_t>(np), -1);
  for (size_t i = 0; i < at.size();) {
    size_t j = i;
    while (j < at.size() && at[j].first == at[i].first) ++j;
    if (j - i == 2) {
      partner[at[i].second] = at[i + 1].second;
      partner[at[i + 1].second] = at[i].second;
    } else if (j - i > 2) {
      std::vector<std::tuple<double, int, int>> pairs;
      for (size_t a = i; a < j; ++a)
        for (size_t b = a + 1; b < j; ++b)
          pairs.emplace_back(away(at[a].second).dot(away(at[b].second)), at[a].second, at[b].second);
      std::sort(pairs.begin(), pairs.end());
      for (const auto& [dot, ea, eb] : pairs)
        if (dot < -0.5 && partner[ea] < 0 && partner[eb] < 0) {
          partner[ea] = eb;
          partner[eb] = ea;
        }
    }
    i = j;
  }
  return partner;
}

// Chains pieces into polylines through paired ends: open chains first (from an
// unpaired end), then the closed loops.
std::vector<Stroke> chainPieces(const std::vector<Piece>& pieces) {
  const int np = static_cast<int>(pieces.size());
  const std::vector<int> partner = pairEnds(pieces);
  std::vector<char> used(np, 0);
  std::vector<Stroke> strokes;
  auto walk = [&](int entry) {  // entry: the end through which the chain enters its first piece
    Stroke s;
    s.points.push_back(entry % 2 == 0 ? pieces[entry / 2].p0 : pieces[entry / 2].p1);
    while (entry >= 0 && !used[entry / 2]) {
      const int k = entry / 2;
      used[k] = 1;
      s.points.push_back(entry % 2 == 0 ? pieces[k].p1 : pieces[k].p0);
      entry = partner[entry ^ 1];  // leave through the other end, enter the partner piece
    }
    strokes.push_back(std::move(s));
  };
  for (int e = 0; e < 2 * np; ++e)
    if (!used[e / 2] && partner[e] < 0) walk(e);
  for (int k = 0; k < np; ++k)
    if (!used[k]) walk(2 * k);
  return strokes;
}

}  // namespace

Layer drawOutline(const TriangleSoup& soup, const Camera& camera, const DepthBuffer& depth,
                  const OutlineParams& params) {
  if (!(params.sampleStep > 0) || !std::isfinite(params.sampleStep))
    throw Error(Error::Kind::Usage, "", "outline sample step must be positive");
  if (params.depthTolerance && !(*params.depthTolerance > 0))
    throw Error(Error::Kind::Usage, "", "outline depth tolerance must be positive");
  Layer layer = makeLayer(LayerRole::Outline, params.width);
  if (soup.triangles.empty()) return layer;

  // Weld, map edges, pick contour / boundary / non-manifold / crease edges
  const double diag = computeBounds(soup).diagonal();
  const WeldedMesh welded = weldForTopology(soup);
  const TriangleSoup& m = welded.mesh;
  const EdgeMap map = detail::buildEdgeMap(m, detail::usableTriangles(m));
  const std::vector<char> pick = pickEdges(m, map, camera, params);

  // Visible pieces of the picked edges (each edge writes its own slot)
  const double tol = params.depthTolerance ? *params.depthTolerance : 1e-3 * diag;
  const Sampler sampler{m, map, camera, depth, tol, 0.02 * diag, params.sampleStep};
  std::vector<int> picked;
  for (size_t k = 0; k < pick.size(); ++k)
    if (pick[k]) picked.push_back(static_cast<int>(k));
  const int np = static_cast<int>(picked.size());
  std::vector<std::vector<Piece>> perEdge(np);
#pragma omp parallel for schedule(dynamic, 64)
  for (int k = 0; k < np; ++k) sampler.sample(map.edges[picked[k]], perEdge[k]);
  std::vector<Piece> pieces;
  for (const auto& v : perEdge) pieces.insert(pieces.end(), v.begin(), v.end());

  // Chain pieces into long strokes
  layer.strokes = chainPieces(pieces);
  return layer;
}

}  // namespace hatch
