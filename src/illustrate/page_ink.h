#pragma once
// The ink already on the page, seen from afar: a raster over the drawing of the strokes'
// coverage, blurred over the visible model only. The lines style reads it to let each
// family add what the lighter families actually drew short of the target tone, instead of
// what the tonal value map assumed they would (hatch_lines.cpp). Internal to illustrate.
// Coordinates are drawing units.

#include <vector>

#include "hatch/core/types.h"
#include "hatch/draw/drawing.h"
#include "hatch/view/depth_buffer.h"

namespace hatch::detail {

// The scale the page's ink is measured at, mm: the referee's tone blur, the smallest at
// which lines read as tone.
inline constexpr double kSeenBlurMm = 1.0;
// The raster's cell, mm: a few cells per blur sigma.
inline constexpr double kInkCellMm = 0.5;

class PageInk {
 public:
  // Cells of `cell` drawing units over width x height; `blur`: the Gaussian sigma the ink is
  // seen at. A cell belongs to the model where the depth buffer sees a triangle at its centre.
  PageInk(double width, double height, double cell, double blur, const DepthBuffer& depth);

  // Adds a stroke of `pen` width (or its own widths) to the family being drawn.
  void add(const Stroke& stroke, double pen);
  // Ends the family: its ink, blurred, joins the coverage the next families read, as
  // independent layers do (1 - c = prod (1 - c_j)).
  void settle();
  // Ends the family as a measure of its own: its coverage, blurred and not bounded, replaces
  // what at() reads (no layering).
  void settleAlone();
  // Drops the family being drawn (not settled).
  void discard();
  // Coverage of the settled families at xy (bilinear between cell centres); 0 off the model.
  double at(const Vec2& xy) const;

 private:
  struct Corners {  // the four cell centres around a point and their bilinear weights
    size_t cell[4];
    double weight[4];
  };
  Corners cornersOf(const Vec2& p) const;
  void splat(const Vec2& p, double area);
  std::vector<float> blurred(const std::vector<float>& in) const;
  std::vector<float> seenFamily();

  int cols_ = 1, rows_ = 1;
  double cell_ = 1.0, sigma_ = 1.0;  // sigma in cells
  std::vector<float> mask_, blurredMask_;
  std::vector<float> family_;    // ink area per cell of the family being drawn
  std::vector<float> coverage_;  // the settled families' coverage
};

}  // namespace hatch::detail
