// The outline layer: contour, boundary, non-manifold (and crease) edges of the welded
// mesh, hidden parts removed against the depth buffer, pieces chained into polylines.
#include "hatch/view/outline.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>

#include "edge_map.h"
#include "smooth_contour.h"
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
// (both triangles run along the edge in the same direction). normal: unit face normals.
bool isCrease(const std::vector<Vec3>& normal, const Side& s0, const Side& s1, double cosLimit) {
  const double same = s0.from == s1.from ? -1.0 : 1.0;
  return same * normal[s0.tri].dot(normal[s1.tri]) < cosLimit;
}

// Edges drawn as mesh edges: boundary and non-manifold edges always; contour edges
// (isContour) among the others, except smooth ones when the smooth contour is drawn
// (there the contour runs inside the faces); creases when asked.
std::vector<char> pickEdges(const TriangleSoup& m, const EdgeMap& map, const detail::SmoothParts& smooth,
                            const Camera& cam, const OutlineParams& p) {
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
    const bool contour = !(p.smoothContours && smooth.smooth[k]) && isContour(m, e, s0, s1, cam);
    pick[k] = contour || (p.creaseAngleDeg < 180 && isCrease(smooth.normal, s0, s1, cosLimit));
  }
  return pick;
}

// A visible piece of an edge or of a smooth-contour segment: drawing-space segment; at
// each end the key through which it chains (a mesh vertex id, or vertex count + the
// smooth edge the contour crosses there), -1 where it ends at a visibility change, the
// near clip or an edge where the smooth contour stops.
struct Piece {
  int from = -1, to = -1;
  Vec2 p0, p1;
  bool contour = false;  // a piece of the smooth contour (not of a mesh edge)
};

// The triangles a visibility sample may lie behind without being hidden: those of its
// own edge or neighbourhood. Sorted.
using SelfSet = std::vector<int>;

struct Sampler {
  const TriangleSoup& mesh;
  const EdgeMap& map;
  const Camera& cam;
  const DepthBuffer& depth;
  double tolerance, slackCap, step;

  bool visible(const Vec3& p, const SelfSet& self, double tol) const {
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
        if (std::binary_search(self.begin(), self.end(), t)) return true;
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

  // Visible pieces of the model-space segment a -> b, whose ends chain through keyA, keyB.
  void sample(const Vec3& a, const Vec3& b, int keyA, int keyB, const SelfSet& self, std::vector<Piece>& out) const;
};

void Sampler::sample(const Vec3& a, const Vec3& b, int keyA, int keyB, const SelfSet& self,
                     std::vector<Piece>& out) const {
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
  auto vis = [&](double t) { return visible(at(t), self, tol); };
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
    p.from = startsAtVertex ? keyA : -1;
    p.to = endsAtVertex ? keyB : -1;
    p.p0 = cam.toDrawing(at(s)).head<2>();
    p.p1 = cam.toDrawing(at(t)).head<2>();
    // A zero-length piece that links two others (the contour through a mesh vertex) stays.
    if ((p.p1 - p.p0).norm() > 1e-9 || (p.from >= 0 && p.to >= 0 && p.from != p.to)) out.push_back(p);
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

// The interpolated contour's vertices lie on mesh edges, which sit inside the smooth
// surface by a varying depth, so on coarse meshes the chain wobbles from side to side
// every segment or two by a few degrees. Two passes of the (1/4, 1/2, 1/4) filter remove
// that alternation; a vertex where the chain turns by more than kSmoothTurnDeg (a real
// corner: a cusp, the meeting with a boundary) stays where it is, and so do the ends of an
// open chain, and a point that the filter would move off the model's image (thin parts)
// keeps its place. Repeated points (the contour through a vertex where g = 0) are dropped first.
constexpr double kSmoothTurnDeg = 25.0;

template <class OnModel>
void smoothChain(std::vector<Vec2>& p, bool closed, const OnModel& onModel) {
  p.erase(std::unique(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return (a - b).norm() <= 1e-9; }),
          p.end());
  const size_t n = closed ? p.size() - 1 : p.size();  // closed: the last point repeats the first
  if (n < 3) return;
  const double cosLimit = std::cos(kSmoothTurnDeg * kPi / 180.0);
  std::vector<char> corner(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!closed && (i == 0 || i + 1 == n)) continue;
    const Vec2 u = (p[i] - p[(i + n - 1) % n]).normalized(), w = (p[(i + 1) % n] - p[i]).normalized();
    corner[i] = u.dot(w) < cosLimit;
  }
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<Vec2> q(p.begin(), p.begin() + n);
    for (size_t i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i)
      if (!corner[i]) {
        const Vec2 r = 0.25 * q[(i + n - 1) % n] + 0.5 * q[i] + 0.25 * q[(i + 1) % n];
        const Vec2 &a = p[(i + n - 1) % n], &b = q[(i + 1) % n];
        if (onModel(r) && onModel(0.5 * (a + r)) && onModel(0.5 * (r + b))) p[i] = r;
      }
    if (closed) p[n] = p[0];
  }
}

// Chains pieces into polylines through paired ends: open chains first (from an
// unpaired end), then the closed loops. Chains of smooth-contour pieces are smoothed.
template <class OnModel>
std::vector<Stroke> chainPieces(const std::vector<Piece>& pieces, const OnModel& onModel) {
  const int np = static_cast<int>(pieces.size());
  const std::vector<int> partner = pairEnds(pieces);
  std::vector<char> used(np, 0);
  std::vector<Stroke> strokes;
  auto walk = [&](int entry) {  // entry: the end through which the chain enters its first piece
    Stroke s;
    s.points.push_back(entry % 2 == 0 ? pieces[entry / 2].p0 : pieces[entry / 2].p1);
    bool contour = true, closed = false;
    while (entry >= 0 && !used[entry / 2]) {
      const int k = entry / 2;
      used[k] = 1;
      contour = contour && pieces[k].contour;
      s.points.push_back(entry % 2 == 0 ? pieces[k].p1 : pieces[k].p0);
      entry = partner[entry ^ 1];  // leave through the other end, enter the partner piece
      closed = entry >= 0 && used[entry / 2];
    }
    if (contour) smoothChain(s.points, closed, onModel);
    strokes.push_back(std::move(s));
  };
  for (int e = 0; e < 2 * np; ++e)
    if (!used[e / 2] && partner[e] < 0) walk(e);
  for (int k = 0; k < np; ++k)
    if (!used[k]) walk(2 * k);
  return strokes;
}

void validateOutlineParams(const OutlineParams& params) {
  if (!(params.sampleStep > 0) || !std::isfinite(params.sampleStep))
    throw Error(Error::Kind::Usage, "", "outline sample step must be positive");
  if (params.depthTolerance && !(*params.depthTolerance > 0))
    throw Error(Error::Kind::Usage, "", "outline depth tolerance must be positive");
  if (!(params.creaseAngleDeg >= 0 && params.creaseAngleDeg <= 180))
    throw Error(Error::Kind::Usage, "", "the crease angle must lie in [0, 180] degrees");
}

}  // namespace

struct OutlineTopology::Impl {
  explicit Impl(const TriangleSoup& soup)
      : empty(soup.triangles.empty()),
        diag(empty ? 0.0 : computeBounds(soup).diagonal()),
        welded(empty ? WeldedMesh{} : weldForTopology(soup)),
        map(detail::buildEdgeMap(welded.mesh, detail::usableTriangles(welded.mesh))),
        smooth(detail::smoothParts(welded.mesh, map)),
        normals(detail::contourNormals(welded.mesh, map, smooth)),
        rings(welded.mesh, map) {}
  bool empty;
  double diag;
  WeldedMesh welded;
  EdgeMap map;
  detail::SmoothParts smooth;
  detail::ContourNormals normals;
  detail::TriangleRings rings;  // refers to welded.mesh (Impl does not move)
};

OutlineTopology::OutlineTopology(const TriangleSoup& soup) : impl_(std::make_unique<Impl>(soup)) {}
OutlineTopology::~OutlineTopology() = default;
OutlineTopology::OutlineTopology(OutlineTopology&&) noexcept = default;
OutlineTopology& OutlineTopology::operator=(OutlineTopology&&) noexcept = default;

Layer drawOutline(const TriangleSoup& soup, const Camera& camera, const DepthBuffer& depth,
                  const OutlineParams& params) {
  validateOutlineParams(params);
  if (soup.triangles.empty()) return makeLayer(LayerRole::Outline, params.width);
  return drawOutline(OutlineTopology(soup), camera, depth, params);
}

Layer drawOutline(const OutlineTopology& topology, const Camera& camera, const DepthBuffer& depth,
                  const OutlineParams& params) {
  validateOutlineParams(params);
  Layer layer = makeLayer(LayerRole::Outline, params.width);
  const OutlineTopology::Impl& top = topology.impl();
  if (top.empty) return layer;

  // Pick boundary / non-manifold / contour / crease edges of the welded mesh
  const double diag = top.diag;
  const TriangleSoup& m = top.welded.mesh;
  const EdgeMap& map = top.map;
  const detail::SmoothParts& smooth = top.smooth;
  const std::vector<char> pick = pickEdges(m, map, smooth, camera, params);
  std::vector<int> picked;
  for (size_t k = 0; k < pick.size(); ++k)
    if (pick[k]) picked.push_back(static_cast<int>(k));
  std::vector<detail::ContourSegment> contour;
  if (params.smoothContours) contour = detail::smoothContour(m, top.normals, smooth, camera);

  // Visible pieces of the picked edges and contour segments (each writes its own slot)
  const double tol = params.depthTolerance ? *params.depthTolerance : 1e-3 * diag;
  const Sampler sampler{m, map, camera, depth, tol, 0.02 * diag, params.sampleStep};
  const detail::TriangleRings& rings = top.rings;
  const int ne = static_cast<int>(picked.size()), nc = static_cast<int>(contour.size());
  const int nv = static_cast<int>(m.positions.size());
  std::vector<std::vector<Piece>> perItem(static_cast<size_t>(ne) + nc);
#pragma omp parallel for schedule(dynamic, 64)
  for (int k = 0; k < ne + nc; ++k) {
    if (k < ne) {
      const Edge& e = map.edges[picked[k]];
      SelfSet self;
      for (int s = e.first; s < e.first + e.count; ++s) self.push_back(map.sides[s].tri);
      std::sort(self.begin(), self.end());
      sampler.sample(m.positions[e.a], m.positions[e.b], e.a, e.b, self, perItem[k]);
    } else {
      const detail::ContourSegment& c = contour[k - ne];
      auto key = [&](int edge) { return edge >= 0 ? nv + edge : -1; };
      sampler.sample(c.a, c.b, key(c.keyA), key(c.keyB), rings.twoRing(c.tri), perItem[k]);
      for (Piece& piece : perItem[k]) piece.contour = true;
    }
  }
  std::vector<Piece> pieces;
  for (const auto& v : perItem) pieces.insert(pieces.end(), v.begin(), v.end());

  // Chain pieces into long strokes
  auto onModel = [&](const Vec2& q) {  // one of the 2 x 2 depth pixels around q shows the model
    const double ppu = depth.pixelsPerUnit();
    const int i0 = static_cast<int>(std::floor(q.x() * ppu - 0.5)), j0 = static_cast<int>(std::floor(q.y() * ppu - 0.5));
    for (int j = j0; j <= j0 + 1; ++j)
      for (int i = i0; i <= i0 + 1; ++i)
        if (i >= 0 && j >= 0 && i < depth.cols() && j < depth.rows() && depth.pixelTriangle(i, j) >= 0) return true;
    return false;
  };
  layer.strokes = chainPieces(pieces, onModel);
  return layer;
}

}  // namespace hatch
