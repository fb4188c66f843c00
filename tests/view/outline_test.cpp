// Outline layer: silhouettes at the right place, hidden parts removed, soups and
// non-manifold input, creases, chaining, the whole mesh suite.
#include "hatch/view/outline.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <bit>
#include <cmath>

#include <Eigen/Geometry>

#include "hatch/core/error.h"
#include "support/mesh_suite.h"
#include "view_fixtures.h"

namespace hatch {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Rendered {
  Camera cam;
  DepthBuffer depth;
  Layer layer;
};

Rendered render(const TriangleSoup& s, const CameraParams& p, double w, double h, double ppu = 2.0,
                OutlineParams op = {}) {
  Camera cam = makeCamera(s, p, w, h);
  DepthBuffer d(s, cam, ppu);
  Layer l = drawOutline(s, cam, d, op);
  return {cam, std::move(d), std::move(l)};
}

// Points every `step` drawing units along every stroke (vertices included).
std::vector<Vec2> samples(const Layer& layer, double step = 0.25) {
  std::vector<Vec2> out;
  for (const Stroke& s : layer.strokes)
    for (size_t k = 0; k + 1 < s.points.size(); ++k) {
      const Vec2 a = s.points[k], b = s.points[k + 1];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
      for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (double(i) / n));
    }
  return out;
}

double inkLength(const Layer& layer) {
  double len = 0;
  for (const Stroke& s : layer.strokes)
    for (size_t k = 0; k + 1 < s.points.size(); ++k) len += (s.points[k + 1] - s.points[k]).norm();
  return len;
}

// Total projected length of every edge of the soup (what drawing every edge would cost).
double allEdgesLength(const TriangleSoup& s, const Camera& cam) {
  double len = 0;
  for (const Tri& t : s.triangles)
    for (int k = 0; k < 3; ++k)
      len += (cam.toDrawing(s.positions[t[k]]) - cam.toDrawing(s.positions[t[(k + 1) % 3]])).head<2>().norm();
  return 0.5 * len;
}

// Ortho sphere: one closed stroke, every point at radius R (within a pixel) of the
// centre's projection, all around.
TEST(Outline, OrthoSphereIsOneClosedCircle) {
  TriangleSoup s = test::icosphere(4);
  Rendered r = render(s, test::viewParams(25, 35, true, 10.0), 200, 200);
  ASSERT_EQ(r.layer.strokes.size(), 1u);
  EXPECT_EQ(r.layer.role, LayerRole::Outline);
  const Stroke& st = r.layer.strokes[0];
  EXPECT_LT((st.points.front() - st.points.back()).norm(), 1e-9);
  const Vec2 c = r.cam.toDrawing(Vec3::Zero()).head<2>();
  const double R = 90.0;  // (200 - 2*10) / 2
  std::vector<int> bins(72, 0);
  for (const Vec2& p : samples(r.layer)) {
    EXPECT_NEAR((p - c).norm(), R, 0.5);  // one pixel at 2 px per unit
    bins[static_cast<int>((std::atan2(p.y() - c.y(), p.x() - c.x()) + kPi) / (2 * kPi) * 72) % 72]++;
  }
  for (int b : bins) EXPECT_GT(b, 0);
  EXPECT_NEAR(inkLength(r.layer) / (2 * kPi * R), 1.0, 0.01);
}

// Perspective sphere: the silhouette circle has radius (shorter side / 2 - margin).
TEST(Outline, PerspectiveSphereSilhouette) {
  TriangleSoup s = test::icosphere(4, 0.7, Vec3(0.1, 0.2, 0.3));
  Rendered r = render(s, test::viewParams(-40, 15, false, 8.0), 160, 120);
  const Vec2 c(80, 60);
  for (const Vec2& p : samples(r.layer)) EXPECT_NEAR((p - c).norm(), 52.0, 0.5);
  EXPECT_NEAR(inkLength(r.layer) / (2 * kPi * 52.0), 1.0, 0.01);
}

// A soup (nothing welded) and a sphere with flipped faces give the sphere's silhouette,
// not every edge.
TEST(Outline, SoupsAndFlippedFacesGiveTheSilhouette) {
  TriangleSoup mesh = test::icosphere(3);
  TriangleSoup flipped = mesh;
  for (size_t t = 0; t < flipped.triangles.size(); t += 3) std::swap(flipped.triangles[t][1], flipped.triangles[t][2]);
  const CameraParams p = test::viewParams(30, 20, false);
  Rendered a = render(mesh, p, 100, 100), b = render(test::toSoup(mesh), p, 100, 100), c = render(flipped, p, 100, 100);
  const double len = inkLength(a.layer);
  EXPECT_GT(len, 0.95 * 2 * kPi * 45.0);
  EXPECT_LT(len, 1.2 * 2 * kPi * 45.0);
  EXPECT_NEAR(inkLength(b.layer), len, 1e-9 * len);
  EXPECT_NEAR(inkLength(c.layer), len, 1e-9 * len);
  EXPECT_LT(len, 0.05 * allEdgesLength(mesh, a.cam));
  EXPECT_EQ(b.layer.strokes.size(), a.layer.strokes.size());
}

// Two spheres from +Z: the outline lies on the two silhouette circles, the back
// circle's arc inside the front disc is hidden and the rest of it is drawn.
TEST(Outline, TwoSpheresHiddenArcRemoved) {
  TriangleSoup s = test::twoSpheres();
  Rendered r = render(s, test::viewParams(0, 0, true, 0.0), 200, 200, 2.0);
  // Ortho from +Z: drawing = centre + k (x, -y); k from the framing.
  const Vec3 o = r.cam.toDrawing(Vec3::Zero()), ex = r.cam.toDrawing(Vec3::UnitX());
  const double k = ex.x() - o.x();
  const Vec2 back(o.x(), o.y()), front = r.cam.toDrawing(Vec3(0.7, 0.3, 1.4)).head<2>();
  const double rb = k, rf = 0.6 * k, px = 0.5;
  const auto pts = samples(r.layer);
  for (const Vec2& p : pts) {
    const double db = std::abs((p - back).norm() - rb), df = std::abs((p - front).norm() - rf);
    EXPECT_LT(std::min(db, df), 2 * px) << p.transpose();
    if (db < 2 * px) {
      EXPECT_GT((p - front).norm(), rf - 2 * px) << "hidden back arc drawn at " << p.transpose();
    }
  }
  // The exposed back arc is drawn: every exposed angle has an outline point nearby.
  int exposed = 0;
  for (int a = 0; a < 360; ++a) {
    const Vec2 q = back + rb * Vec2(std::cos(a * kPi / 180), std::sin(a * kPi / 180));
    if ((q - front).norm() < rf + 3 * px) continue;
    double best = 1e9;
    for (const Vec2& p : pts) best = std::min(best, (p - q).norm());
    EXPECT_LT(best, 2 * px) << "angle " << a;
    ++exposed;
  }
  EXPECT_GT(exposed, 200);
  EXPECT_LT(exposed, 355);
}

// Flat patch seen from the front: only its square boundary, one closed stroke.
TEST(Outline, FlatPatchBoundary) {
  TriangleSoup s = test::flatPatch(16);
  Rendered r = render(s, test::viewParams(0, 0, true, 10.0), 100, 100);
  // The square [-1,1]^2 maps to [10 + 40(1 - 1/sqrt2), ...]: R = sqrt 2 fills 40 units.
  const double half = 40.0 / std::sqrt(2.0);
  for (const Vec2& p : samples(r.layer)) {
    const double dx = std::abs(p.x() - 50), dy = std::abs(p.y() - 50);
    EXPECT_NEAR(std::max(dx, dy), half, 1e-6);
  }
  EXPECT_NEAR(inkLength(r.layer), 8 * half, 1e-6);
  EXPECT_EQ(r.layer.strokes.size(), 1u);
}

// Repeated triangles (same vertices, any winding, after welding) count once: a patch
// stored three times, once reversed, still shows only its boundary.
TEST(Outline, RepeatedTrianglesCountOnce) {
  TriangleSoup one = test::flatPatch(8);
  TriangleSoup thrice = test::merge(test::merge(one, test::reversed(one)), one);
  const CameraParams p = test::viewParams(20, 30, false);
  Rendered a = render(one, p, 100, 100), b = render(thrice, p, 100, 100);
  EXPECT_GT(inkLength(a.layer), 100.0);
  EXPECT_NEAR(inkLength(b.layer), inkLength(a.layer), 1e-6 * inkLength(a.layer));
}

// Creases: a cube seen from a corner shows its hexagonal silhouette, plus the three
// edges at the front corner when creases are on (the default).
TEST(Outline, CubeCreases) {
  TriangleSoup s = test::unitCube();
  const CameraParams p = test::viewParams(45, 35.264, true, 10.0);
  OutlineParams none;
  none.creaseAngleDeg = 180;
  Rendered plain = render(s, p, 100, 100, 2.0, none);
  OutlineParams op;
  Rendered creased = render(s, p, 100, 100, 2.0, op);
  const Camera& cam = plain.cam;
  auto len2 = [&](int a, int b) {
    return (cam.toDrawing(s.positions[a]) - cam.toDrawing(s.positions[b])).head<2>().norm();
  };
  // Eye toward +x +y +z: front corner 7 = (1,1,1), hexagon 1-3-2-6-4-5.
  const double hexagon = len2(1, 3) + len2(3, 2) + len2(2, 6) + len2(6, 4) + len2(4, 5) + len2(5, 1);
  const double spokes = len2(7, 3) + len2(7, 6) + len2(7, 5);
  EXPECT_NEAR(inkLength(plain.layer), hexagon, 1e-3 * hexagon);
  ASSERT_EQ(plain.layer.strokes.size(), 1u);  // chained through every corner, closed
  EXPECT_EQ(plain.layer.strokes[0].points.size(), 7u);
  EXPECT_LT((plain.layer.strokes[0].points.front() - plain.layer.strokes[0].points.back()).norm(), 1e-9);
  // The three hidden back edges may show up to 1.5 pixels where they leave the
  // silhouette (the documented footprint of the visibility test): 3 x 1.5 px at 2 px/unit.
  EXPECT_GT(inkLength(creased.layer), hexagon + spokes - 1e-3 * hexagon);
  EXPECT_LT(inkLength(creased.layer), hexagon + spokes + 3 * 1.5 * 0.5);
}

// A box (2 x 1 x 0.6, 12 crease edges) from several perspective views: the outline is the
// crease edges that a front-facing side touches (9 from a corner view, 7 from an edge
// view, the rest hidden), each drawn whole; with --creases 180 only the silhouette.
TEST(Outline, BoxCreasesVisibleOnesDrawn) {
  TriangleSoup s = test::unitCube();
  for (Vec3& v : s.positions) v = v.cwiseProduct(Vec3(2.0, 1.0, 0.6));
  for (const auto& [az, el] : {std::pair{30.0, 25.0}, {-60.0, 40.0}, {150.0, -20.0}, {0.0, 30.0}}) {
    const CameraParams p = test::viewParams(az, el, false);
    Rendered r = render(s, p, 200, 200, 4.0);
    OutlineParams none;
    none.creaseAngleDeg = 180;
    Rendered plain = render(s, p, 200, 200, 4.0, none);
    // An edge is visible when one of its two sides faces the eye (a convex box).
    auto faces = [&](int t) {
      const Tri& f = s.triangles[t];
      const Vec3 n = (s.positions[f[1]] - s.positions[f[0]]).cross(s.positions[f[2]] - s.positions[f[0]]);
      return n.dot(r.cam.eye - s.positions[f[0]]) > 0;
    };
    double visible = 0, silhouette = 0;
    int drawn = 0;
    for (int a = 0; a < 8; ++a)
      for (int b = a + 1; b < 8; ++b) {
        if (std::popcount(static_cast<unsigned>(a ^ b)) != 1) continue;  // the 12 box edges
        int front = 0, sides = 0;
        for (int t = 0; t < 12; ++t) {
          const Tri& f = s.triangles[t];
          const bool hasA = f[0] == a || f[1] == a || f[2] == a, hasB = f[0] == b || f[1] == b || f[2] == b;
          if (hasA && hasB) ++sides, front += faces(t);
        }
        if (sides != 2 || front == 0) continue;  // a face diagonal, or hidden
        const double len = (r.cam.toDrawing(s.positions[a]) - r.cam.toDrawing(s.positions[b])).head<2>().norm();
        visible += len;
        if (front == 1) silhouette += len;
        ++drawn;
      }
    EXPECT_GE(drawn, 7) << az << "," << el;
    EXPECT_NEAR(inkLength(r.layer), visible, 0.01 * visible + 3 * 1.5 * 0.25) << az << "," << el;
    EXPECT_NEAR(inkLength(plain.layer), silhouette, 0.01 * silhouette + 3 * 1.5 * 0.25) << az << "," << el;
  }
}

// A smooth surface has no crease: the default outline of spheres and a torus is the one
// without creases.
TEST(Outline, SmoothSurfacesHaveNoCreases) {
  OutlineParams none;
  none.creaseAngleDeg = 180;
  for (const TriangleSoup& s : {test::icosphere(3), test::offsetRingSphere(12, 24), test::torus()}) {
    const CameraParams p = test::viewParams(30, 20, false);
    Rendered a = render(s, p, 100, 100), b = render(s, p, 100, 100, 2.0, none);
    ASSERT_EQ(a.layer.strokes.size(), b.layer.strokes.size());
    for (size_t k = 0; k < a.layer.strokes.size(); ++k) EXPECT_EQ(a.layer.strokes[k].points, b.layer.strokes[k].points);
  }
}

// Fixtures with fins, bow-ties and flipped faces: no crash, a silhouette, not every edge.
TEST(Outline, NonManifoldFixture) {
  TriangleSoup s = test::nonManifold();
  for (bool ortho : {false, true}) {
    Rendered r = render(s, test::viewParams(30, 20, ortho), 100, 100);
    const double len = inkLength(r.layer);
    EXPECT_GT(len, 0.9 * 2 * kPi * 45.0 * 0.75);  // the sphere is at least 3/4 of the frame
    EXPECT_LT(len, 0.1 * allEdgesLength(s, r.cam));
  }
}

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// True when q lies within `px` of the projection of a triangle thinner than two pixels
// (a sliver or an edge-on face: real geometry that covers no pixel centre).
bool onSliver(const TriangleSoup& s, const Camera& cam, const Vec2& q, double px) {
  for (const Tri& t : s.triangles) {
    Vec2 v[3];
    for (int k = 0; k < 3; ++k) v[k] = cam.toDrawing(s.positions[t[k]]).head<2>();
    const double area2 = std::abs((v[1] - v[0]).x() * (v[2] - v[0]).y() - (v[1] - v[0]).y() * (v[2] - v[0]).x());
    const double longest = std::max({(v[1] - v[0]).norm(), (v[2] - v[1]).norm(), (v[0] - v[2]).norm()});
    if (longest == 0 || area2 / longest >= 2 * px) continue;
    for (int k = 0; k < 3; ++k)
      if (segmentDistance(q, v[k], v[(k + 1) % 3]) <= px) return true;
  }
  return false;
}

// Total absolute turning of every stroke, in turns (a closed stroke counts its closing
// corner too): a circle drawn once turns once, a zigzag around it far more.
double totalTurns(const Layer& layer) {
  double turning = 0;
  for (const Stroke& s : layer.strokes) {
    std::vector<Vec2> p;
    for (const Vec2& q : s.points)
      if (p.empty() || (q - p.back()).norm() > 1e-9) p.push_back(q);
    const bool closed = p.size() > 3 && (p.front() - p.back()).norm() < 1e-6;
    if (closed) p.pop_back();
    const size_t n = p.size();
    for (size_t k = closed ? 0 : 1; k < (closed ? n : n - 1) && n >= 3; ++k) {
      const Vec2 u = p[k] - p[(k + n - 1) % n], w = p[(k + 1) % n] - p[k];
      turning += std::abs(std::atan2(u.x() * w.y() - u.y() * w.x(), u.dot(w)));
    }
  }
  return turning / (2 * kPi);
}

// Smooth contours (Hertzmann & Zorin 2000): the outline of a coarse sphere whose rings are
// offset turns about once, as a circle does; along the mesh edges it zigzags (about 4 turns).
TEST(Outline, CoarseSphereContourTurnsOnce) {
  const TriangleSoup s = test::offsetRingSphere(12, 24);
  for (bool ortho : {false, true})
    for (double el : {20.0, 0.0, 55.0}) {
      const CameraParams p = test::viewParams(30, el, ortho);
      Rendered smooth = render(s, p, 200, 200, 4.0);
      OutlineParams edges;
      edges.smoothContours = false;
      Rendered zigzag = render(s, p, 200, 200, 4.0, edges);
      const double turns = totalTurns(smooth.layer), before = totalTurns(zigzag.layer);
      EXPECT_GE(turns, 0.9) << "ortho " << ortho << " el " << el;
      EXPECT_LE(turns, 1.3) << "ortho " << ortho << " el " << el;
      EXPECT_GT(before, turns + 0.4) << "ortho " << ortho << " el " << el;
      // All of it, in one or two strokes.
      // The whole circle: as long as a circle of the points' mean distance from the centre.
      const Vec2 centre = smooth.cam.toDrawing(Vec3::Zero()).head<2>();
      double radius = 0;
      size_t count = 0;
      for (const Stroke& st : smooth.layer.strokes)
        for (const Vec2& q : st.points) radius += (q - centre).norm(), ++count;
      radius /= std::max<size_t>(count, 1);
      const double length = inkLength(smooth.layer), edgeLength = inkLength(zigzag.layer);
      EXPECT_GT(length, 0.97 * 2 * kPi * radius);
      EXPECT_LE(smooth.layer.strokes.size(), 2u) << "ortho " << ortho << " el " << el;
      std::printf("coarse sphere ortho %d el %.0f: %.2f turns (edges %.2f), %zu strokes, length %.1f (edges %.1f)\n",
                  ortho, el, turns, before, smooth.layer.strokes.size(), length, edgeLength);
    }
}

// Every outline sample lies within a pixel of a covered pixel (or on a sub-pixel sliver), inside the page, over
// the whole suite and both projections; outlines are deterministic across thread counts.
TEST(Outline, WholeSuite) {
  for (const auto& m : test::meshSuite())
    for (bool ortho : {false, true}) {
      const CameraParams p = test::viewParams(ortho ? 120 : 30, ortho ? -10 : 20, ortho);
      Rendered r = render(m.soup, p, 210, 297, 2.0);
      ASSERT_FALSE(r.layer.strokes.empty()) << m.name;
      const double len = inkLength(r.layer);
      EXPECT_LT(len, 0.35 * allEdgesLength(m.soup, r.cam)) << m.name;
      int far = 0;
      for (const Vec2& q : samples(r.layer, 0.5)) {
        ASSERT_TRUE(q.allFinite()) << m.name;
        bool near = false;
        const int i0 = static_cast<int>(std::floor(q.x() * 2)), j0 = static_cast<int>(std::floor(q.y() * 2));
        for (int j = j0 - 1; j <= j0 + 1; ++j)
          for (int i = i0 - 1; i <= i0 + 1; ++i)
            near |= i >= 0 && j >= 0 && i < r.depth.cols() && j < r.depth.rows() && r.depth.pixelTriangle(i, j) >= 0;
        far += !near && !onSliver(m.soup, r.cam, q, 0.5);
      }
      EXPECT_EQ(far, 0) << m.name << (ortho ? " ortho" : " perspective");
      for (const Stroke& s : r.layer.strokes) EXPECT_GE(s.points.size(), 2u) << m.name;
      const int saved = omp_get_max_threads();
      omp_set_num_threads(1);
      Layer one = drawOutline(m.soup, r.cam, r.depth, {});
      omp_set_num_threads(saved);
      ASSERT_EQ(one.strokes.size(), r.layer.strokes.size()) << m.name;
      for (size_t k = 0; k < one.strokes.size(); ++k) ASSERT_EQ(one.strokes[k].points, r.layer.strokes[k].points);
    }
}

// Chaining: the torus outline comes in a few long strokes, not one per edge.
TEST(Outline, PiecesAreChainedIntoLongStrokes) {
  TriangleSoup s = test::torus(1.0, 0.35, 96, 48);
  Rendered r = render(s, test::viewParams(0, 30, false), 200, 150);
  size_t segments = 0;
  for (const Stroke& st : r.layer.strokes) segments += st.points.size() - 1;
  EXPECT_GT(segments, 100u);
  EXPECT_LT(r.layer.strokes.size() * 8, segments);
}

// An eye inside the torus hole: edges behind the eye are dropped, edges crossing the
// near plane or the page border are cut there; what is drawn lies on the page, over the model.
TEST(Outline, EyeInsideTheModelIsClippedToNearPlaneAndPage) {
  TriangleSoup s = test::torus(1.0, 0.35, 64, 32);
  CameraParams p;
  p.eye = Vec3(0, 0.05, 0);
  p.target = Vec3(1, 0, 0.2);
  p.fovDeg = 90;
  Rendered r = render(s, p, 120, 90, 2.0);
  ASSERT_FALSE(r.layer.strokes.empty());
  for (const Vec2& q : samples(r.layer, 0.5)) {
    ASSERT_TRUE(q.x() >= 0 && q.x() <= 120 && q.y() >= 0 && q.y() <= 90) << q.transpose();
    bool near = false;
    const int i0 = static_cast<int>(std::floor(q.x() * 2)), j0 = static_cast<int>(std::floor(q.y() * 2));
    for (int j = j0 - 1; j <= j0 + 1; ++j)
      for (int i = i0 - 1; i <= i0 + 1; ++i)
        near |= i >= 0 && j >= 0 && i < r.depth.cols() && j < r.depth.rows() && r.depth.pixelTriangle(i, j) >= 0;
    EXPECT_TRUE(near) << q.transpose();
  }
}

TEST(Outline, EmptyAndBadParams) {
  TriangleSoup empty;
  Camera cam = makeCamera(empty, CameraParams{}, 100, 100);
  DepthBuffer d(empty, cam, 1.0);
  EXPECT_TRUE(drawOutline(empty, cam, d, {}).strokes.empty());
  OutlineParams bad;
  bad.sampleStep = 0;
  EXPECT_THROW(drawOutline(empty, cam, d, bad), Error);
  for (double deg : {-1.0, 181.0, std::nan("")}) {
    OutlineParams crease;
    crease.creaseAngleDeg = deg;
    EXPECT_THROW(drawOutline(empty, cam, d, crease), Error) << deg;
  }
}

}  // namespace
}  // namespace hatch
