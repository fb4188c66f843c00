// Tone levels: paper section 4, "Surface art style rules" (d_i and thresholds theta1, theta2).
#include "hatch/illustrate/tone.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace hatch {

const char* toneLevelName(ToneLevel level) {
  switch (level) {
    case ToneLevel::Highlight: return "highlight";
    case ToneLevel::Midtone: return "midtone";
    case ToneLevel::Shadow: return "shadow";
    case ToneLevel::Silhouette: return "silhouette";
  }
  return "?";
}

Vec3 orientTowardViewer(const Vec3& normal, const Vec3& viewDir) {
  return normal.dot(viewDir) > 0.0 ? Vec3(-normal) : normal;
}

double viewCosine(const Vec3& viewDir, const Vec3& normal) {
  const double len = viewDir.norm() * normal.norm();
  if (!(len > 0.0)) return 0.0;
  return std::clamp(-viewDir.dot(normal) / len, -1.0, 1.0);  // paper: d_i
}

ToneLevel classifyTone(double viewCos, double lightCos, const IllustrationParams& params) {
  if (viewCos < params.silhouetteBand) return ToneLevel::Silhouette;
  if (lightCos > params.theta1) return ToneLevel::Highlight;
  if (lightCos >= params.theta2) return ToneLevel::Midtone;
  return ToneLevel::Shadow;
}

Tone toneAt(const Vec3& p, const Vec3& normal, const Camera& camera, const IllustrationParams& params) {
  const Vec3 view = camera.viewDirection(p);
  const Vec3 n = orientTowardViewer(normal, view);
  Tone t;
  t.view = viewCosine(view, n);
  t.light = params.light ? viewCosine(params.light->normalized(), n) : t.view;
  t.level = classifyTone(t.view, t.light, params);
  return t;
}

}  // namespace hatch
