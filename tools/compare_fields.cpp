// compare_fields: how the SPH direction field differs from two baseline fields:
// for each model, the mean angle between the SPH field and the projected
// gravity / principal curvature fields, and each field's smoothness (mean angle
// between neighbouring particles' directions). Directions are line fields: angles
// are taken modulo 180 degrees, in [0, 90].
//
// Usage: compare_fields [--particles N] [--steps S] model...   (prints a Markdown table)

#include <nanoflann.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/point_cloud.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/mesh/load.h"
#include "hatch/seed/seed.h"
#include "hatch/sph/solver.h"
#include "hatch/view/camera.h"

namespace {

using hatch::Vec3;

// Angle between two directions as lines, degrees in [0, 90]; -1 if either is ~zero.
double lineAngle(const Vec3& a, const Vec3& b) {
  double na = a.norm(), nb = b.norm();
  if (na < 1e-12 || nb < 1e-12) return -1;
  double c = std::min(1.0, std::abs(a.dot(b)) / (na * nb));
  return std::acos(c) * 180.0 / M_PI;
}

double meanAngle(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double sum = 0;
  long n = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    double t = lineAngle(a[i], b[i]);
    if (t >= 0) sum += t, ++n;
  }
  return n ? sum / n : NAN;
}

using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, hatch::detail::PointCloud>, hatch::detail::PointCloud, 3>;

// Mean line angle between each particle's direction and its 6 nearest neighbours'.
double smoothness(const std::vector<Vec3>& pos, const std::vector<Vec3>& dir) {
  hatch::detail::PointCloud cloud{pos};
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  double sum = 0;
  long n = 0;
  for (size_t i = 0; i < pos.size(); ++i) {
    unsigned idx[7];
    double d2[7];
    size_t found = tree.knnSearch(pos[i].data(), 7, idx, d2);
    for (size_t k = 0; k < found; ++k) {
      if (idx[k] == i) continue;
      double t = lineAngle(dir[i], dir[idx[k]]);
      if (t >= 0) sum += t, ++n;
    }
  }
  return n ? sum / n : NAN;
}

void compare(const std::string& path, const hatch::SeedParams& seed, const hatch::SphParams& base) {
  hatch::TriangleSoup soup = hatch::loadMesh(path);
  hatch::TriangleIndex surface(soup);
  hatch::Camera camera = hatch::makeCamera(soup, hatch::CameraParams{}, 800, 800);
  hatch::ParticleSet seeded = hatch::seedParticles(soup, surface, seed);
  hatch::SphParams sph = base;
  sph.gravityDirection = camera.forward;
  hatch::SphSolver solver(seeded, surface, sph);
  solver.run();
  const hatch::ParticleSet& fluid = solver.particles();
  hatch::ParticleSet projected = fluid, curvature = fluid;
  hatch::computeProjectedGravityField(projected, sph.gravityDirection);
  bool haveCurvature = true;
  try {
    hatch::computeCurvatureField(curvature, soup);
  } catch (const std::exception&) {
    haveCurvature = false;
  }
  auto cell = [&](double v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return haveCurvature ? std::string(buf) : std::string("-");
  };
  std::printf("| %s | %zu | %.1f | %s | %.1f | %.1f | %s |%s\n", std::filesystem::path(path).filename().c_str(),
              fluid.size(), meanAngle(fluid.velocity, projected.velocity),
              cell(meanAngle(fluid.velocity, curvature.velocity)).c_str(), smoothness(fluid.position, fluid.velocity),
              smoothness(projected.position, projected.velocity),
              cell(smoothness(curvature.position, curvature.velocity)).c_str(),
              solver.report().sloshing ? " (sloshing)" : "");
}

}  // namespace

int main(int argc, char** argv) {
  hatch::SeedParams seed;
  hatch::SphParams sph;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--particles") && i + 1 < argc) seed.particles = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) sph.steps = std::atoi(argv[++i]);
    else models.push_back(argv[i]);
  }
  std::printf(
      "| model | particles | SPH vs projected (deg) | SPH vs curvature (deg) | smoothness SPH | smoothness projected | "
      "smoothness curvature |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& m : models) {
    try {
      compare(m, seed, sph);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "compare_fields: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
