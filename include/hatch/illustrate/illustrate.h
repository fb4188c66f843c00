#pragma once
// The illustration (paper section 4, "Constructing cross field" and "Surface art
// style rules", and past it): direction and cross fields, tone levels, visibility
// against the depth buffer, strokes, in drawing coordinates.

#include <optional>

#include "hatch/core/json.h"
#include "hatch/core/types.h"
#include "hatch/draw/drawing.h"
#include "hatch/core/particles.h"
#include "hatch/illustrate/tone_map.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {

class TriangleIndex;
class CastShadow;

enum class StrokeStyle { Paper, Lines };
enum class NormalSource { Triangle, Sph };

struct IllustrationParams {
  // Tone (paper: d_i = -<d_view, n_T>, thresholds theta1 > theta2)
  double theta1 = 0.85;           // d > theta1: highlight, no ink (the brightest 32 degrees around the light)
  double theta2 = 0.45;           // theta2 <= d < theta1: midtone (direction field)
  double silhouetteBand = 0.12;   // 0 < d < band: silhouette (paper: both fields, thick; lines: thick contour lines)
  std::optional<Vec3> light;      // light direction (model coords, toward the scene); none: along the view
  bool shadows = false;           // cast shadows from `light` (cast_shadow.h); needs a light
  NormalSource normals = NormalSource::Triangle;  // b = v_tan x n: n_T or eq. (7); tone always uses n_T.
                                  // Only the paper style can show it: a curve traced on the surface
                                  // follows b projected to the tangent plane, which is +-v_tan x n_T
                                  // whatever n (b is perpendicular to v_tan)
  StrokeStyle style = StrokeStyle::Lines;
  // Every length below is in millimetres on the paper; illustrate() multiplies by
  // `unitsPerMm` (drawing units per millimetre, set by render() from the page).
  double unitsPerMm = 1.0;
  double penWidth = 0.35;         // hatch and cross pens
  double silhouetteWidth = 0.8;   // the thick strokes (PDF/PNG real width)
  int silhouettePasses = 3;       // SVG: parallel offset passes for the thick strokes
  // Paper style
  double segmentLength = 2.0;
  // Lines style
  double spacing = 1.2;           // the built-in maps' midtone: tone pen / spacing (tone_map.h)
  double minLength = 3.0;         // no line shorter than this: shorter ones leave fragments between
                                  // converging lines (lower coherence, same tone); 5 costs small
                                  // features their tone
  double crossSpacing = 1.2;      // the paper map's shadow: cross lines at this spacing (tone_map.h)
  // The tonal value map both styles draw (tone_map.h); none: "smooth", built from
  // theta1, theta2, penWidth, spacing and crossSpacing (toneMapFor).
  std::optional<ToneMap> toneMap;
  int targetToneCols = 0;         // > 0: Illustration::target gets the target tone, this many columns
};

// The map params draw: params.toneMap, or the style's built-in default.
ToneMap toneMapFor(const IllustrationParams& params);

// The tone the drawing aims at, per pixel (row-major, row 0 at the top, over the
// camera's drawing area): the tonal value map's target ink coverage (0 paper, 1 full
// ink) at the visible surface's tone cosine, 0 where no surface is seen.
struct TargetTone {
  int cols = 0, rows = 0;
  std::vector<float> tone;
};

struct Illustration {
  Layer hatch, cross, silhouette;
  TargetTone target;               // empty unless params.targetToneCols > 0
  Json stats = Json::object();    // counts the stage wants in --stats
};

// Throws Error(Usage) unless 0 < theta2 < theta1 <= 1, 0 <= silhouetteBand < 1, the light
// (if set) is non-zero, shadows come with a light (along the view the light reaches
// every point the eye sees, so nothing could be shadowed), every length is positive (minLength >= 0) and silhouettePasses
// >= 1. render() calls it before any work, illustrate() again.
void validateIllustrationParams(const IllustrationParams& params);

// The whole stage: fields (cross_field.h), tone (tone.h), visibility (stroke_visibility.h)
// and strokes in the chosen style (paper_strokes.h or hatch_lines.h), in drawing
// coordinates (Camera::toDrawing x, y). Layers: hatch (pen 2, direction field),
// cross (pen 3, cross field), silhouette (pen 4, thick strokes: both fields in the
// paper style, lines along the contour in the lines style).
// Empty particle sets or soups give empty layers. Throws Error(Usage) on invalid
// params (validateIllustrationParams). Bit-identical output for any OpenMP thread count.
Illustration illustrate(const TriangleSoup& soup, const TriangleIndex& surface, const ParticleSet& particles,
                        const Camera& camera, const DepthBuffer& depth, const IllustrationParams& params);
// The same with the cast shadows of params.shadows read from `shadows` (made from the
// same soup and params.light; render() builds it as a stage of its own). Without it
// (nullptr) and with params.shadows, illustrate() builds one.
Illustration illustrate(const TriangleSoup& soup, const TriangleIndex& surface, const ParticleSet& particles,
                        const Camera& camera, const DepthBuffer& depth, const IllustrationParams& params,
                        const CastShadow* shadows);

}  // namespace hatch
