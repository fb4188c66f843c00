// Camera: framing, conventions, --eye vs --view, JSON round trip, degenerate setups.
#include "hatch/view/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "hatch/core/error.h"
#include "support/mesh_suite.h"
#include "view_fixtures.h"

namespace hatch {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A vertex (0, 1, 0) on the unit sphere seen from +Z (az = el = 0), orthographic:
// scale = (shorter - 2 margin) / 2 per model unit, so it lands at the top centre inset by the margin.
TEST(Camera, OrthoKnownPointLandsOnKnownPixel) {
  TriangleSoup s = test::icosphere(2);
  Camera cam = makeCamera(s, test::viewParams(0, 0, true, 10.0), 200, 100);
  Vec3 top = cam.toDrawing(Vec3(0, 1, 0));
  EXPECT_NEAR(top.x(), 100.0, 1e-9);
  EXPECT_NEAR(top.y(), 10.0, 1e-9);
  Vec3 right = cam.toDrawing(Vec3(1, 0, 0));
  EXPECT_NEAR(right.x(), 140.0, 1e-9);
  EXPECT_NEAR(right.y(), 50.0, 1e-9);
  // Depth grows away from the eye, by exactly the distance along the axis.
  EXPECT_NEAR(cam.toDrawing(Vec3(0, 0, -1)).z() - cam.toDrawing(Vec3(0, 0, 1)).z(), 2.0, 1e-12);
  EXPECT_NEAR(cam.forward.z(), -1.0, 1e-12);
}

// Perspective from +Z: the sphere's tangent point at the top lands on the margin.
TEST(Camera, PerspectiveSilhouetteTouchesTheMargin) {
  TriangleSoup s = test::icosphere(2);
  CameraParams p = test::viewParams(0, 0, false, 5.0);
  p.fovDeg = 30;
  Camera cam = makeCamera(s, p, 100, 100);
  const double D = cam.eye.z();
  EXPECT_NEAR(cam.eye.x(), 0, 1e-12);
  EXPECT_NEAR(D, 1.0 / std::sin(std::atan(std::tan(15 * kPi / 180) * 0.9)), 1e-9);
  Vec3 tangent(0, std::sqrt(1 - 1 / (D * D)), 1 / D);
  Vec3 q = cam.toDrawing(tangent);
  EXPECT_NEAR(q.x(), 50.0, 1e-9);
  EXPECT_NEAR(q.y(), 5.0, 1e-9);
  EXPECT_NEAR(q.z(), D - 1 / D, 1e-9);
  // The centre lands on the page centre at depth D.
  Vec3 c = cam.toDrawing(Vec3::Zero());
  EXPECT_NEAR(c.x(), 50.0, 1e-9);
  EXPECT_NEAR(c.y(), 50.0, 1e-9);
  EXPECT_NEAR(c.z(), D, 1e-9);
}

TEST(Camera, FramesTheBoundingBoxCentreAndFarthestVertex) {
  // Off-origin box; one far vertex decides R.
  TriangleSoup s;
  s.positions = {{2, 3, 4}, {4, 3, 4}, {2, 7, 4}, {100, 100, 100}};  // last is unreferenced
  s.triangles = {{0, 1, 2}};
  Camera cam = makeCamera(s, test::viewParams(0, 0, true, 0.0), 100, 100);
  Vec3 c = cam.toDrawing(Vec3(3, 5, 4));
  EXPECT_NEAR(c.x(), 50, 1e-9);
  EXPECT_NEAR(c.y(), 50, 1e-9);
  // R = |(2,3,4) - (3,5,4)| = sqrt(5): that vertex is at distance 50 px from the centre.
  Vec3 q = cam.toDrawing(Vec3(2, 3, 4));
  EXPECT_NEAR(std::hypot(q.x() - 50, q.y() - 50), 50.0, 1e-9);
}

// The bounding sphere (hence every vertex) projects inside the page minus the margin,
// and fills it along the shorter side, for views, aspect ratios and both projections.
TEST(Camera, BoundingSphereFitsWithinTheMargin) {
  TriangleSoup s = test::icosphere(4, 2.0, Vec3(1, -2, 3));
  const double sizes[][2] = {{200, 100}, {100, 200}, {100, 100}, {210, 297}};
  const double views[][2] = {{0, 0}, {30, 20}, {135, -40}, {-70, 89}, {10, 90}};
  for (bool ortho : {false, true})
    for (auto& sz : sizes)
      for (auto& v : views) {
        Camera cam = makeCamera(s, test::viewParams(v[0], v[1], ortho), sz[0], sz[1]);
        const double m = 0.05 * std::min(sz[0], sz[1]);
        double reach = 0;  // largest distance from the page centre
        for (const Vec3& p : s.positions) {
          Vec3 q = cam.toDrawing(p);
          EXPECT_GE(q.x(), m - 1e-9);
          EXPECT_LE(q.x(), sz[0] - m + 1e-9);
          EXPECT_GE(q.y(), m - 1e-9);
          EXPECT_LE(q.y(), sz[1] - m + 1e-9);
          reach = std::max(reach, std::hypot(q.x() - sz[0] / 2, q.y() - sz[1] / 2));
          EXPECT_GT(q.z(), cam.nearPlane);
          EXPECT_LT(q.z(), cam.farPlane);
        }
        EXPECT_GT(reach, 0.995 * (std::min(sz[0], sz[1]) / 2 - m)) << ortho << " " << v[0] << "," << v[1];
      }
}

// Every model of the suite lies inside the margin box for a few views.
TEST(Camera, SuiteModelsFitThePage) {
  for (const auto& m : test::meshSuite())
    for (bool ortho : {false, true}) {
      Camera cam = makeCamera(m.soup, test::viewParams(30, 20, ortho), 297, 210);
      for (const Tri& t : m.soup.triangles)
        for (int k : t) {
          Vec3 q = cam.toDrawing(m.soup.positions[k]);
          ASSERT_TRUE(q.x() >= 10.5 - 1e-9 && q.x() <= 286.5 + 1e-9 && q.y() >= 10.5 - 1e-9 && q.y() <= 199.5 + 1e-9)
              << m.name << " vertex " << k << " at " << q.transpose();
        }
    }
}

// An explicit target is drawn at the page centre, and the whole model still fits.
TEST(Camera, TargetIsAtThePageCentre) {
  TriangleSoup s = test::torus();
  for (bool ortho : {false, true}) {
    CameraParams p = test::viewParams(40, 25, ortho);
    p.target = Vec3(0.8, 0.1, -0.3);
    Camera cam = makeCamera(s, p, 200, 150);
    Vec3 t = cam.toDrawing(*p.target);
    EXPECT_NEAR(t.x(), 100, 1e-9);
    EXPECT_NEAR(t.y(), 75, 1e-9);
    for (const Vec3& v : s.positions) {
      Vec3 q = cam.toDrawing(v);
      EXPECT_TRUE(q.x() >= 7.5 && q.x() <= 192.5 && q.y() >= 7.5 && q.y() <= 142.5) << q.transpose();
    }
  }
}

void expectSameMatrices(const Camera& a, const Camera& b, double tol) {
  EXPECT_LT((a.view - b.view).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((a.projection - b.projection).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((a.eye - b.eye).norm(), tol);
  EXPECT_NEAR(a.nearPlane, b.nearPlane, tol);
  EXPECT_NEAR(a.farPlane, b.farPlane, tol);
}

// --eye at the position --view chose gives the same camera (gluLookAt with the model's up).
TEST(Camera, EyeReproducesView) {
  TriangleSoup s = test::torus();
  const double views[][2] = {{30, 20}, {-120, 45}, {200, -60}, {0, 0}};
  for (char up : {'y', 'z'})
    for (bool ortho : {false, true})
      for (auto& v : views) {
        Camera a = makeCamera(s, test::viewParams(v[0], v[1], ortho, -1, up), 300, 200);
        CameraParams p = test::viewParams(0, 0, ortho, -1, up);
        p.eye = a.eye;
        Camera b = makeCamera(s, p, 300, 200);
        expectSameMatrices(a, b, 1e-9);
      }
}

TEST(Camera, EyeDirectionFollowsTheDocumentedAngles) {
  TriangleSoup s = test::icosphere(1);
  const double az = 40, el = 25, a = az * kPi / 180, e = el * kPi / 180;
  Camera y = makeCamera(s, test::viewParams(az, el, false, -1, 'y'), 100, 100);
  Vec3 dy(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e));
  EXPECT_LT((y.eye.normalized() - dy).norm(), 1e-12);
  Camera z = makeCamera(s, test::viewParams(az, el, false, -1, 'z'), 100, 100);
  Vec3 dz(std::sin(a) * std::cos(e), -std::cos(a) * std::cos(e), std::sin(e));
  EXPECT_LT((z.eye.normalized() - dz).norm(), 1e-12);
  // Up on the page is the model's up axis: a point above the centre is drawn higher.
  EXPECT_LT(y.toDrawing(Vec3(0, 0.5, 0)).y(), y.toDrawing(Vec3::Zero()).y());
  EXPECT_LT(z.toDrawing(Vec3(0, 0, 0.5)).y(), z.toDrawing(Vec3::Zero()).y());
  // az = 0, el = 0 for z-up looks along +Y (front view).
  Camera front = makeCamera(s, test::viewParams(0, 0, false, -1, 'z'), 100, 100);
  EXPECT_LT((front.forward - Vec3::UnitY()).norm(), 1e-12);
}

// A y-up model rotated to z-up (x, y, z) -> (x, -z, y) draws identically with the same angles.
TEST(Camera, ZUpIsTheRotatedYUpConvention) {
  TriangleSoup yup = test::torus(1.0, 0.3, 24, 12), zup = yup;
  for (Vec3& p : zup.positions) p = Vec3(p.x(), -p.z(), p.y());
  for (bool ortho : {false, true}) {
    Camera a = makeCamera(yup, test::viewParams(55, 30, ortho, -1, 'y'), 160, 120);
    Camera b = makeCamera(zup, test::viewParams(55, 30, ortho, -1, 'z'), 160, 120);
    for (size_t k = 0; k < yup.positions.size(); ++k)
      EXPECT_LT((a.toDrawing(yup.positions[k]) - b.toDrawing(zup.positions[k])).norm(), 1e-9);
  }
}

// Looking straight down works (stable fallback up vector) and is continuous with el -> 90.
TEST(Camera, StraightDownIsStable) {
  TriangleSoup s = test::icosphere(2);
  for (char up : {'y', 'z'})
    for (double el : {90.0, -90.0}) {
      Camera top = makeCamera(s, test::viewParams(0, el, false, -1, up), 100, 100);
      Camera near = makeCamera(s, test::viewParams(0, el - 1e-7 * (el > 0 ? 1 : -1), false, -1, up), 100, 100);
      expectSameMatrices(top, near, 1e-6);
      // An explicit eye on the up axis uses the same fallback.
      CameraParams p = test::viewParams(0, 0, false, -1, up);
      p.eye = top.eye;
      Camera e = makeCamera(s, p, 100, 100);
      expectSameMatrices(top, e, 1e-9);
      EXPECT_TRUE(top.view.allFinite());
    }
}

TEST(Camera, FromDrawingInvertsToDrawing) {
  TriangleSoup s = test::torus();
  for (bool ortho : {false, true}) {
    Camera cam = makeCamera(s, test::viewParams(-30, 35, ortho), 210, 297);
    for (size_t k = 0; k < s.positions.size(); k += 7) {
      Vec3 q = cam.toDrawing(s.positions[k]);
      EXPECT_LT((cam.fromDrawing(q.x(), q.y(), q.z()) - s.positions[k]).norm(), 1e-9);
      Vec3 d = cam.viewDirection(s.positions[k]);
      EXPECT_NEAR(d.norm(), 1.0, 1e-12);
      EXPECT_GT(d.dot(cam.forward), 0.9);
    }
  }
}

// Minimal JSON reading for the test: the numbers after "key": (array or scalar).
std::vector<double> jsonNumbers(const std::string& json, const std::string& key) {
  size_t at = json.find("\"" + key + "\"");
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return {};
  at = json.find(':', at) + 1;
  std::vector<double> out;
  const bool array = json.find_first_not_of(' ', at) == json.find('[', at);
  if (array) at = json.find('[', at) + 1;
  while (true) {
    char* end = nullptr;
    out.push_back(std::strtod(json.c_str() + at, &end));
    at = static_cast<size_t>(end - json.c_str());
    if (!array || json[at] == ']') break;
    at = json.find(',', at) + 1;
  }
  return out;
}

TEST(Camera, JsonParsesBackAndReproducesToDrawing) {
  TriangleSoup s = test::torus();
  for (bool ortho : {false, true}) {
    Camera cam = makeCamera(s, test::viewParams(70, -15, ortho), 297, 210);
    std::string json = cameraJson(cam);
    EXPECT_NE(json.find(ortho ? "\"orthographic\": true" : "\"orthographic\": false"), std::string::npos);
    auto view = jsonNumbers(json, "view"), proj = jsonNumbers(json, "projection");
    ASSERT_EQ(view.size(), 16u);
    ASSERT_EQ(proj.size(), 16u);
    const double w = jsonNumbers(json, "width")[0], h = jsonNumbers(json, "height")[0];
    EXPECT_EQ(w, 297.0);
    EXPECT_EQ(h, 210.0);
    Mat4 V, P;
    for (int k = 0; k < 16; ++k) {
      V(k / 4, k % 4) = view[k];
      P(k / 4, k % 4) = proj[k];
    }
    EXPECT_EQ(V, cam.view);  // %.17g round-trips exactly
    EXPECT_EQ(P, cam.projection);
    for (size_t k = 0; k < s.positions.size(); k += 5) {
      Eigen::Vector4d clip = P * (V * s.positions[k].homogeneous());
      double x = (clip.x() / clip.w() + 1) * 0.5 * w, y = (1 - clip.y() / clip.w()) * 0.5 * h;
      Vec3 q = cam.toDrawing(s.positions[k]);
      EXPECT_NEAR(x, q.x(), 1e-9);
      EXPECT_NEAR(y, q.y(), 1e-9);
      EXPECT_GT(clip.z() / clip.w(), -1.0);  // inside the near/far range
      EXPECT_LT(clip.z() / clip.w(), 1.0);
    }
  }
}

void expectUsage(const TriangleSoup& s, const CameraParams& p, double w, double h) {
  try {
    makeCamera(s, p, w, h);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage) << e.what();
  }
}

TEST(Camera, DegenerateSetupsThrowUsage) {
  TriangleSoup s = test::icosphere(1);
  CameraParams p;
  expectUsage(s, p, 0, 100);
  expectUsage(s, p, 100, -1);
  expectUsage(s, p, NAN, 100);
  p.fovDeg = 0;
  expectUsage(s, p, 100, 100);
  p.fovDeg = 180;
  expectUsage(s, p, 100, 100);
  p = CameraParams{};
  p.eye = Vec3(0.5, 0, 0);
  p.target = Vec3(0.5, 0, 0);
  expectUsage(s, p, 100, 100);
  p = CameraParams{};
  p.up = 'x';
  expectUsage(s, p, 100, 100);
  p = CameraParams{};
  p.margin = 50;
  expectUsage(s, p, 100, 100);
  p = CameraParams{};
  p.azimuthDeg = NAN;
  expectUsage(s, p, 100, 100);
}

TEST(Camera, EmptyAndPointSoupsFrameTheUnitSphere) {
  TriangleSoup empty;
  Camera cam = makeCamera(empty, test::viewParams(0, 0, true, 0.0), 100, 100);
  EXPECT_NEAR(cam.toDrawing(Vec3(0, 1, 0)).y(), 0.0, 1e-9);
  TriangleSoup point;
  point.positions = {{3, 3, 3}};
  point.triangles = {{0, 0, 0}};
  Camera pc = makeCamera(point, test::viewParams(0, 0, true, 0.0), 100, 100);
  EXPECT_NEAR(pc.toDrawing(Vec3(3, 4, 3)).y(), 0.0, 1e-9);
}

}  // namespace
}  // namespace hatch
