#pragma once
// The test mesh suite: small generated fixtures (closed, with boundary,
// non-manifold, soup, uneven) and the shipped models. Every stage's tests run over
// all of it (geometry-central style).

#include <string>
#include <vector>

#include "hatch/core/types.h"

namespace hatch::test {

// Unit icosphere (radius 1, centre 0), `level` midpoint subdivisions (level 0: 20 faces).
TriangleSoup icosphere(int level, double radius = 1.0, Vec3 center = Vec3::Zero());
// Torus around the y axis: major radius R, minor r, n x m quads split in two.
TriangleSoup torus(double R = 1.0, double r = 0.35, int n = 48, int m = 24);
// Flat square [-1,1]^2 in the z = 0 plane, n x n quads split in two, normal +z.
TriangleSoup flatPatch(int n = 16);
// Sphere whose x > 0 half is refined `extra` more times than the other half
// (a deliberately uneven triangulation; still a closed surface, possibly with T-junctions).
TriangleSoup unevenSphere(int baseLevel = 2, int extra = 2);
// The same triangles with every triangle's vertices duplicated: nothing welded.
TriangleSoup toSoup(const TriangleSoup& mesh);
// Icosphere with a fin (an edge shared by 3 faces), a bow-tie vertex (two cones
// touching at a point) and a few flipped faces.
TriangleSoup nonManifold();
// Two spheres, the front one hiding part of the back one when seen along -z from +z.
TriangleSoup twoSpheres();
// Concatenation of two soups.
TriangleSoup merge(const TriangleSoup& a, const TriangleSoup& b);
// The cast-shadow scene: a sphere (icosphere level 3, radius 1) centred 1.6 above the
// square [-3, 3]^2 of the z = 0 plane (flatPatch(24) scaled by 3, normal +z). Lit from
// above (light along -z), its shadow is the disc x^2 + y^2 < 1 of the plane.
TriangleSoup sphereOverPlane();
// The soup as OBJ text (v and f lines), for tests that run the binary on a generated scene.
std::string objText(const TriangleSoup& soup);

struct NamedMesh {
  std::string name;
  TriangleSoup soup;
  bool manifold;  // welded, closed or with boundary, no non-manifold edges
};
// The generated fixtures plus the models in data/ (loaded with hatch::loadMesh).
std::vector<NamedMesh> meshSuite();
// Path of a shipped model in data/, or of a model in ../shared/data/ ("" if absent).
std::string dataPath(const std::string& file);
std::string sharedDataPath(const std::string& file);

// A fresh empty temporary directory for a test (removed by the OS's tmp cleaning).
std::string tempDir(const std::string& tag);

}  // namespace hatch::test
