#pragma once
// Plotter path optimisation: merge strokes that meet end to end, drop short
// fragments, order to shorten pen-up travel (greedy nearest endpoint, with reversal).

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
};

PathStats measurePaths(const Layer& layer);
// Deterministic: the result depends only on the input strokes and params.
void optimizePaths(Layer& layer, const PathParams& params);

}  // namespace hatch
