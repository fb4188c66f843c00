#pragma once
// The illustration (paper section 4, "Constructing cross field" and "Surface art
// style rules", and past it): direction and cross fields, tone levels, visibility
// against the depth buffer, strokes, in drawing coordinates.

#include <optional>

#include "hatch/core/json.h"
#include "hatch/core/types.h"
#include "hatch/draw/drawing.h"
#include "hatch/core/particles.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {

class TriangleIndex;

enum class StrokeStyle { Paper, Lines };
enum class NormalSource { Triangle, Sph };

struct IllustrationParams {
  // Tone (paper: d_i = -<d_view, n_T>, thresholds theta1 > theta2)
  double theta1 = 0.8;            // d > theta1: highlight, no ink
  double theta2 = 0.45;           // theta2 <= d < theta1: midtone (direction field)
  double silhouetteBand = 0.12;   // 0 < d < band: silhouette (paper: both fields, thick; lines: thick contour lines)
  std::optional<Vec3> light;      // light direction (model coords, toward the scene); none: along the view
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
  double spacing = 1.2;           // d_sep in midtones; shadows are denser (and cross-hatched)
  bool continuousTone = true;     // d_sep follows the tone: 1 / d_sep linear in the tone cosine from
                                  // 1.5 x spacing at theta1 to 0.55 x spacing at theta2 and 0.45 x at 0,
                                  // cross lines from crossSpacing at theta2 to 0.6 x at 0 (hatch_lines.h)
                                  // (false, --tone levels: the paper's steps, spacing then spacing / 2)
  double minLength = 3.0;         // no line shorter than this: shorter ones leave fragments between
                                  // converging lines (lower coherence, same tone); 5 costs small
                                  // features their tone
  double crossSpacing = 1.2;      // d_sep of the cross-field lines (shadows and silhouettes)
};

struct Illustration {
  Layer hatch, cross, silhouette;
  Json stats = Json::object();    // counts the stage wants in --stats
};

// Throws Error(Usage) unless 0 < theta2 < theta1 <= 1, 0 <= silhouetteBand < 1, the light
// (if set) is non-zero, every length is positive (minLength >= 0) and silhouettePasses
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

}  // namespace hatch
