#pragma once
// Plotter path optimisation: merge strokes that meet end to end, drop short
// fragments, order to shorten pen-up travel (greedy nearest endpoint, with reversal).
// All lengths are drawing units (draw/drawing.h). An empty layer stays empty.

#include "hatch/draw/drawing.h"

namespace hatch {

struct PathStats {
  size_t strokes = 0;
  double ink = 0;     // total polyline length, drawing units
  double travel = 0;  // pen-up distance: from (0,0) through the strokes in order, drawing units
};

struct PathParams {
  double mergeTolerance = 0.05;  // drawing units: endpoints closer than this are joined
  double minLength = 0.0;        // drawing units: shorter strokes are dropped
  bool order = true;
  int improvePasses = 2;         // 2-opt + Or-opt passes after the greedy order (0: greedy only)
};

// Count, ink and travel of the strokes in their current order (empty layer: all zero).
PathStats measurePaths(const Layer& layer);
// In place, in three steps:
//  1. merge: a stroke whose end lies within mergeTolerance of another's start or end
//     is joined to it (reversed when needed), repeatedly, so pieces of one polyline
//     rejoin; exactly coincident joint points are stored once. If any piece of a
//     chain has per-point widths, the merged stroke has widths for every point
//     (pieces without widths get the layer width). A gap within tolerance is
//     bridged by a straight segment (ink grows by at most mergeTolerance per joint);
//     a chain whose own ends meet within tolerance is closed exactly (a loop).
//  2. drop: strokes with fewer than two points or shorter than minLength go.
//  3. order (if params.order): greedy nearest endpoint from (0,0), strokes reversed
//     when their end is nearer, then `improvePasses` passes of 2-opt (segment
//     reversal) and Or-opt (moving runs of 1-3 strokes, possibly reversed), both
//     over the 6 nearest endpoints of each endpoint (kd-tree);
//     if the given order (after merging, improved the same way) travels less, it is kept;
//     then each closed stroke (first point == last) is rotated to start at the vertex
//     that makes the jumps into and out of it shortest.
// Deterministic: the result depends only on the input strokes and params.
// Throws Error(Runtime) (layer left unchanged) if a point is NaN or infinite.
void optimizePaths(Layer& layer, const PathParams& params);

}  // namespace hatch
