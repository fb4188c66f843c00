// Fields (paper section 4, "Constructing cross field") and tone rules.
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hatch/illustrate/cross_field.h"
#include "hatch/illustrate/tone.h"
#include "support/mesh_suite.h"
#include "scene.h"

namespace hatch::test {
namespace {

// Random points on the surface (fixed seed), snapped with the index.
std::vector<SurfacePoint> surfacePoints(const TriangleSoup& soup, const TriangleIndex& index, int n) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<size_t> tri(0, soup.triangles.size() - 1);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<SurfacePoint> out;
  for (int k = 0; k < n; ++k) {
    const Tri& f = soup.triangles[tri(rng)];
    double a = uni(rng), b = uni(rng);
    if (a + b > 1) { a = 1 - a; b = 1 - b; }
    const Vec3 p = soup.positions[f[0]] + a * (soup.positions[f[1]] - soup.positions[f[0]]) +
                   b * (soup.positions[f[2]] - soup.positions[f[0]]);
    out.push_back(index.closest(p));
  }
  return out;
}

TEST(CrossField, PerpendicularAndTangentOverTheSuite) {
  for (const NamedMesh& m : meshSuite()) {
    SCOPED_TRACE(m.name);
    const TriangleIndex index(m.soup);
    const ParticleSet ps = sampleParticles(m.soup, index, 3000, Vec3(0.3, -0.2, -1.0).normalized());
    ASSERT_GT(ps.size(), 100u);
    for (NormalSource src : {NormalSource::Triangle, NormalSource::Sph}) {
      ParticleSet withSph = ps;
      std::mt19937_64 rng(3);
      std::normal_distribution<double> noise(0.0, 0.3);
      if (src == NormalSource::Sph)  // stand-in for eq. (7): noisy normals of either sign
        for (size_t i = 0; i < ps.size(); ++i)
          withSph.sphNormal.push_back((i % 2 ? -1.0 : 1.0) * (ps.normal[i] + Vec3(noise(rng), noise(rng), noise(rng))));
      const CrossField field(withSph, index, src);
      double worst = 0.0;
      int defined = 0;
      auto check = [&](const FieldFrame& f) {
        if (f.coherence <= 0.0) return;
        ++defined;
        const double perpendicular = src == NormalSource::Triangle ? std::abs(f.direction.dot(f.cross)) : 0.0;
        worst = std::max({worst, std::abs(f.direction.dot(f.normal)), std::abs(f.cross.dot(f.normal)),
                          perpendicular, std::abs(f.direction.norm() - 1.0), std::abs(f.cross.norm() - 1.0)});
      };
      for (size_t i = 0; i < ps.size(); ++i) check(field.fieldAtParticle(i));
      for (const SurfacePoint& sp : surfacePoints(m.soup, index, 2000)) check(field.fieldAt(sp.position, sp.triangle));
      EXPECT_LT(worst, 1e-9);
      EXPECT_GT(defined, static_cast<int>(ps.size()));  // nearly everything defined for a generic gravity
    }
  }
}

TEST(CrossField, InterpolationFollowsProjectedGravityOnASphere) {
  const TriangleSoup soup = icosphere(4);
  const TriangleIndex index(soup);
  const Vec3 g = Vec3(0.2, -1.0, 0.4).normalized();
  const CrossField field(sampleParticles(soup, index, 6000, g), index, NormalSource::Triangle);
  double sum = 0.0;
  int n = 0;
  for (const SurfacePoint& sp : surfacePoints(soup, index, 3000)) {
    const Vec3 nrm = index.normal(sp.triangle);
    const Vec3 want = g - g.dot(nrm) * nrm;
    if (want.norm() < 0.3) continue;  // near the two singular points of the field
    const FieldFrame f = field.fieldAt(sp.position, sp.triangle);
    sum += std::acos(std::min(1.0, std::abs(f.direction.dot(want.normalized())))) * 180.0 / M_PI;
    ++n;
  }
  const double mean = sum / n;
  std::printf("[ field ] mean angle to projected gravity: %.3f deg over %d points\n", mean, n);
  EXPECT_LT(mean, 3.0);
}

TEST(CrossField, UnorientedFieldDoesNotCancel) {
  const TriangleSoup soup = torus();
  const TriangleIndex index(soup);
  const ParticleSet ps = sampleParticles(soup, index, 4000, Vec3(0, 0, -1));
  ParticleSet flipped = ps;
  for (size_t i = 0; i < flipped.size(); i += 2) flipped.velocity[i] = -flipped.velocity[i];
  const CrossField a(ps, index, NormalSource::Triangle), b(flipped, index, NormalSource::Triangle);
  double worst = 0.0, minCoherence = 1.0;
  for (const SurfacePoint& sp : surfacePoints(soup, index, 2000)) {
    const FieldFrame fa = a.fieldAt(sp.position, sp.triangle), fb = b.fieldAt(sp.position, sp.triangle);
    if (fa.coherence <= 0.5) continue;
    worst = std::max(worst, 1.0 - std::abs(fa.direction.dot(fb.direction)));
    minCoherence = std::min(minCoherence, fb.coherence);
  }
  EXPECT_LT(worst, 1e-12);      // a sign-blind average: flipping half the vectors changes nothing
  EXPECT_GT(minCoherence, 0.5);  // and nothing cancels
}

TEST(Tone, LevelsFollowThePaperRules) {
  IllustrationParams p;  // theta2 0.45, band 0.12
  p.theta1 = 0.8;
  EXPECT_EQ(classifyTone(0.95, 0.95, p), ToneLevel::Highlight);
  EXPECT_EQ(classifyTone(0.8, 0.8, p), ToneLevel::Midtone);  // theta2 <= d <= theta1
  EXPECT_EQ(classifyTone(0.45, 0.45, p), ToneLevel::Midtone);
  EXPECT_EQ(classifyTone(0.44, 0.44, p), ToneLevel::Shadow);
  EXPECT_EQ(classifyTone(0.13, 0.13, p), ToneLevel::Shadow);
  EXPECT_EQ(classifyTone(0.11, 0.11, p), ToneLevel::Silhouette);
  EXPECT_EQ(classifyTone(0.9, -0.5, p), ToneLevel::Shadow);      // lit from behind: shadow
  EXPECT_EQ(classifyTone(0.05, 0.99, p), ToneLevel::Silhouette);  // the band is a view property
  // Two-sided: a normal facing away is turned toward the eye.
  const Vec3 view(0, 0, -1);
  EXPECT_EQ(orientTowardViewer(Vec3(0, 0, -1), view), Vec3(0, 0, 1));
  EXPECT_EQ(orientTowardViewer(Vec3(0, 0.6, 0.8), view), Vec3(0, 0.6, 0.8));
  EXPECT_NEAR(viewCosine(view, Vec3(0, 0.6, 0.8)), 0.8, 1e-15);
}

TEST(Tone, LightSetsTheToneAndTheViewTheBand) {
  const TriangleSoup soup = icosphere(2);
  const Camera cam = makeCamera(soup, CameraParams{}, 800, 800);
  IllustrationParams p;
  const Vec3 pt = cam.eye + 0.5 * (Vec3::Zero() - cam.eye);  // a point between the eye and the centre
  const Vec3 n = -cam.viewDirection(pt);                     // faces the eye
  const Tone head = toneAt(pt, n, cam, p);
  EXPECT_NEAR(head.view, 1.0, 1e-12);
  EXPECT_EQ(head.level, ToneLevel::Highlight);
  p.light = n.unitOrthogonal();  // grazing light
  const Tone side = toneAt(pt, -n, cam, p);  // winding flipped: same tone
  EXPECT_NEAR(side.view, 1.0, 1e-12);
  EXPECT_NEAR(side.light, 0.0, 1e-12);
  EXPECT_EQ(side.level, ToneLevel::Shadow);
}

}  // namespace
}  // namespace hatch::test
