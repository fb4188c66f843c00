#include "mesh_suite.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "hatch/mesh/load.h"

namespace hatch::test {
namespace fs = std::filesystem;

namespace {

// Midpoint subdivision of every triangle, vertices pushed onto the sphere.
TriangleSoup subdivideOnSphere(const TriangleSoup& in, double radius, const Vec3& c,
                               const std::vector<bool>* refine = nullptr) {
  TriangleSoup out;
  out.positions = in.positions;
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    Vec3 p = 0.5 * (out.positions[a] + out.positions[b]);
    out.positions.push_back(c + radius * (p - c).normalized());
    mid[key] = static_cast<int>(out.positions.size()) - 1;
    return mid[key];
  };
  for (size_t t = 0; t < in.triangles.size(); ++t) {
    const Tri& f = in.triangles[t];
    if (refine && !(*refine)[t]) {
      out.triangles.push_back(f);
      continue;
    }
    int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
    out.triangles.push_back({f[0], ab, ca});
    out.triangles.push_back({ab, f[1], bc});
    out.triangles.push_back({ca, bc, f[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

TriangleSoup icosahedron(double radius, const Vec3& c) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  TriangleSoup s;
  for (auto& p : v) s.positions.push_back(c + radius * p.normalized());
  s.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  return s;
}

}  // namespace

TriangleSoup icosphere(int level, double radius, Vec3 center) {
  TriangleSoup s = icosahedron(radius, center);
  for (int k = 0; k < level; ++k) s = subdivideOnSphere(s, radius, center);
  return s;
}

TriangleSoup torus(double R, double r, int n, int m) {
  TriangleSoup s;
  for (int i = 0; i < n; ++i) {
    double u = 2 * M_PI * i / n;
    for (int j = 0; j < m; ++j) {
      double v = 2 * M_PI * j / m;
      s.positions.emplace_back((R + r * std::cos(v)) * std::cos(u), r * std::sin(v),
                               (R + r * std::cos(v)) * std::sin(u));
    }
  }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      s.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j)});
      s.triangles.push_back({id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
    }
  return s;
}

TriangleSoup flatPatch(int n) {
  TriangleSoup s;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) s.positions.emplace_back(-1.0 + 2.0 * j / n, -1.0 + 2.0 * i / n, 0.0);
  auto id = [&](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      s.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return s;
}

TriangleSoup unevenSphere(int baseLevel, int extra) {
  TriangleSoup s = icosphere(baseLevel);
  for (int k = 0; k < extra; ++k) {
    std::vector<bool> refine(s.triangles.size());
    for (size_t t = 0; t < s.triangles.size(); ++t) {
      const Tri& f = s.triangles[t];
      refine[t] = (s.positions[f[0]] + s.positions[f[1]] + s.positions[f[2]]).x() > 0;
    }
    s = subdivideOnSphere(s, 1.0, Vec3::Zero(), &refine);
  }
  return s;
}

TriangleSoup toSoup(const TriangleSoup& mesh) {
  TriangleSoup s;
  for (const Tri& f : mesh.triangles) {
    int base = static_cast<int>(s.positions.size());
    for (int k = 0; k < 3; ++k) s.positions.push_back(mesh.positions[f[k]]);
    s.triangles.push_back({base, base + 1, base + 2});
  }
  return s;
}

TriangleSoup nonManifold() {
  TriangleSoup s = icosphere(2);
  // Fin: a third face on the edge of triangle 0, sticking out of the sphere.
  const Tri f0 = s.triangles[0];
  Vec3 out = (s.positions[f0[0]] + s.positions[f0[1]]) * 0.9;
  s.positions.push_back(out);
  s.triangles.push_back({f0[0], f0[1], static_cast<int>(s.positions.size()) - 1});
  // Bow-tie: two triangles sharing only the top vertex of the sphere's first corner.
  int apex = f0[2];
  Vec3 a = s.positions[apex];
  Vec3 t1 = a.unitOrthogonal(), t2 = a.cross(t1).normalized();
  int base = static_cast<int>(s.positions.size());
  s.positions.push_back(a * 1.3 + 0.2 * t1);
  s.positions.push_back(a * 1.3 + 0.2 * t2);
  s.positions.push_back(a * 1.3 - 0.2 * t1);
  s.positions.push_back(a * 1.3 - 0.2 * t2);
  s.triangles.push_back({apex, base, base + 1});
  s.triangles.push_back({apex, base + 2, base + 3});
  // Flipped faces: every 17th triangle of the sphere.
  for (size_t t = 3; t < 320; t += 17) std::swap(s.triangles[t][1], s.triangles[t][2]);
  return s;
}

TriangleSoup merge(const TriangleSoup& a, const TriangleSoup& b) {
  TriangleSoup s = a;
  int base = static_cast<int>(a.positions.size());
  s.positions.insert(s.positions.end(), b.positions.begin(), b.positions.end());
  for (Tri f : b.triangles) s.triangles.push_back({f[0] + base, f[1] + base, f[2] + base});
  return s;
}

TriangleSoup twoSpheres() { return merge(icosphere(3, 1.0, Vec3(0, 0, 0)), icosphere(3, 0.6, Vec3(0.7, 0.3, 1.4))); }

std::string dataPath(const std::string& file) {
  fs::path p = fs::path(HATCH_DATA_DIR) / file;
  return fs::exists(p) ? p.string() : std::string();
}

std::string sharedDataPath(const std::string& file) {
  fs::path p = fs::path(HATCH_SHARED_DATA_DIR) / file;
  return fs::exists(p) ? p.string() : std::string();
}

TriangleSoup sphereOverPlane() {
  TriangleSoup plane = flatPatch(24);
  for (Vec3& p : plane.positions) p *= 3.0;
  return merge(icosphere(3, 1.0, Vec3(0, 0, 1.6)), plane);
}

std::string objText(const TriangleSoup& soup) {
  std::string text;
  char line[96];
  for (const Vec3& p : soup.positions) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    text += line;
  }
  for (const Tri& f : soup.triangles) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", f[0] + 1, f[1] + 1, f[2] + 1);
    text += line;
  }
  return text;
}

std::vector<NamedMesh> meshSuite() {
  std::vector<NamedMesh> suite = {
      {"icosphere", icosphere(3), true},
      {"torus", torus(), true},
      {"flat_patch", flatPatch(), true},
      {"uneven_sphere", unevenSphere(), false},
      {"soup_sphere", toSoup(icosphere(2)), false},
      {"non_manifold", nonManifold(), false},
      {"two_spheres", twoSpheres(), true},
  };
  // Shipped models (data/): every one the suite can find.
  for (const char* name : {"spot.obj", "torus.obj", "teapot.obj", "bitorus.off", "chair.off", "wuson_soup.ply"}) {
    std::string p = dataPath(name);
    if (p.empty()) continue;
    bool manifold = std::string(name) != "wuson_soup.ply" && std::string(name) != "teapot.obj";
    suite.push_back({name, loadMesh(p), manifold});
  }
  return suite;
}

std::string tempDir(const std::string& tag) {
  static std::mt19937_64 rng(std::random_device{}());
  fs::path p = fs::temp_directory_path() / ("hatch-test-" + tag + "-" + std::to_string(rng()));
  fs::create_directories(p);
  return p.string();
}

}  // namespace hatch::test
