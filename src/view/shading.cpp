// Lambertian reference shading on the depth buffer's pixels. With the headlight (zero
// light direction) the darkness is 1 - d_i, d_i = -<d_view, n_T> / (|d_view| |n_T|) the
// paper's view-dependent tone value (section 4, "Surface art style rules"; the paper
// puts the light along d_view), with n_T turned toward the viewer.
#include "hatch/view/shading.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace hatch {

double ToneImage::atDrawing(double x, double y) const {
  const double i = std::floor(x * pixelsPerUnit), j = std::floor(y * pixelsPerUnit);
  if (!(i >= 0 && j >= 0 && i < cols && j < rows)) return -1.0;
  return at(static_cast<int>(i), static_cast<int>(j));
}

ToneImage computeLambertTone(const TriangleSoup& soup, const Camera& camera, const DepthBuffer& depth,
                             const Vec3& lightDirection) {
  ToneImage img;
  img.cols = depth.cols();
  img.rows = depth.rows();
  img.pixelsPerUnit = depth.pixelsPerUnit();
  img.value.assign(static_cast<size_t>(img.cols) * img.rows, -1.0);
  const bool headlight = lightDirection.squaredNorm() == 0.0;
  const Vec3 toLight = headlight ? Vec3::Zero() : Vec3(-lightDirection.normalized());
  const double ppu = img.pixelsPerUnit;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < img.rows; ++j) {
    for (int i = 0; i < img.cols; ++i) {
      const int t = depth.pixelTriangle(i, j);
      if (t < 0) continue;
      // Surface point at the pixel centre, and the direction toward the eye from it.
      const Vec3 p = camera.fromDrawing((i + 0.5) / ppu, (j + 0.5) / ppu, depth.pixelDepth(i, j));
      const Vec3 toEye = -camera.viewDirection(p);
      const Tri& f = soup.triangles[t];
      Vec3 n = (soup.positions[f[1]] - soup.positions[f[0]]).cross(soup.positions[f[2]] - soup.positions[f[0]]);
      const double len = n.norm();
      double lit = 1.0;
      if (len > 0) {
        n /= len;
        if (n.dot(toEye) < 0) n = -n;
        lit = std::max(0.0, n.dot(headlight ? toEye : toLight));
      }
      img.value[static_cast<size_t>(j) * img.cols + i] = 1.0 - std::min(1.0, lit);
    }
  }
  return img;
}

}  // namespace hatch
