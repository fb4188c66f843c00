#pragma once
// Tone levels (paper section 4, "Surface art style rules"):
//   d = -<d_view, n_T> / (|d_view| |n_T|)   (d_view from the eye toward the point)
//   highlight  d > theta1            no ink
//   midtone    theta2 <= d <= theta1 the direction field
//   shadow     d < theta2            direction + cross field
//   silhouette d < silhouetteBand    direction + cross field, thick strokes
// With IllustrationParams::light set, the highlight/midtone/shadow split uses the
// light cosine instead (d_light = -<l, n>, light travelling along l); the silhouette
// band and visibility always use the view.
//
// Two-sided surfaces (our choice, documented here): soups and non-manifold input
// have arbitrary winding, so the right-hand-rule normal n_T of a triangle may point
// into the model. Every normal is flipped toward the viewer before the tone is
// taken (orientTowardViewer), so every visible point has d >= 0. The paper's
// back-face culling (d < 0) is then done by the depth buffer: on a closed,
// consistently wound mesh a back face always lies behind a front face, so the two
// agree there, and on a soup a front face is never culled for its winding.
// All vectors are in model coordinates.

#include "hatch/core/types.h"
#include "hatch/illustrate/illustrate.h"
#include "hatch/view/camera.h"

namespace hatch {

enum class ToneLevel { Highlight = 0, Midtone = 1, Shadow = 2, Silhouette = 3 };
constexpr int kToneLevels = 4;
const char* toneLevelName(ToneLevel level);

struct Tone {
  double view = 0.0;   // d (view cosine) with the oriented normal, in [0, 1]
  double light = 0.0;  // the cosine that sets the tone: d, or d_light in [-1, 1] with a light
  ToneLevel level = ToneLevel::Highlight;
};

// n or -n, whichever faces the eye (viewDir: unit, from the eye toward the point).
// A zero normal stays zero.
Vec3 orientTowardViewer(const Vec3& normal, const Vec3& viewDir);

// The paper's d_i for a unit view direction and any non-zero normal (0 for a zero normal).
double viewCosine(const Vec3& viewDir, const Vec3& normal);

// Level from the two cosines (pure rule above; thresholds from params).
ToneLevel classifyTone(double viewCos, double lightCos, const IllustrationParams& params);

// Tone at model point p with normal n (any orientation; flipped toward the eye here).
Tone toneAt(const Vec3& p, const Vec3& normal, const Camera& camera, const IllustrationParams& params);

}  // namespace hatch
