#pragma once
// Plot time and ink: how long a plotter takes to draw a layer, from the final,
// ordered strokes (docs/plotting.md has the model in full).
//
// The model, per layer, plotted as one run from home (0,0) and back:
//  - every stroke is one pen lowering and one lift (PlotterProfile::penLower/penLift,
//    XY motion paused), so `lifts` is the stroke count;
//  - pen-down along each polyline and pen-up straight between strokes, each from
//    rest to rest, with a trapezoidal speed profile: acceleration `a` up to the top
//    speed, cruise, deceleration `a` (a triangle when the move is too short to reach it);
//  - at an interior vertex the speed is at most the junction speed of GRBL's planner
//    (and AxiDraw's, "cornering"), v^2 = a delta sin(theta/2) / (1 - sin(theta/2)),
//    theta the angle between the reversed incoming and the outgoing direction
//    (straight on: no limit; 90 degree turn: v^2 = 2.41 a delta; reversal: 0), and
//    at most what the neighbouring segments can reach or brake from;
//  - points closer than PlotterProfile::resolution to the previous one are merged
//    (the machine cannot make that motion).

#include <cstddef>
#include <vector>

#include "hatch/draw/drawing.h"
#include "hatch/plot/plotter.h"

namespace hatch {

struct PlotTime {
  double seconds = 0;   // estimated plot time
  double drawnMm = 0;   // pen-down path length
  double travelMm = 0;  // pen-up path length, home -> strokes in order -> home
  size_t lifts = 0;     // pen lifts (one per stroke)
  PlotTime& operator+=(const PlotTime& o);
};

// Time of one straight move of `length` mm entered at speed v0 and left at v1
// (mm/s), top speed vmax, acceleration accel (mm/s^2). Requires |v1^2 - v0^2| <=
// 2 accel length and v0, v1 <= vmax (what polylineSeconds guarantees).
double moveSeconds(double length, double v0, double v1, double vmax, double accel);

// Pen-down time along `points` (mm), at rest at both ends (no lift/lower time).
double polylineSeconds(const std::vector<Vec2>& points, double vmax, double accel, double junctionDeviation,
                       double resolution);

// The layer's estimate; `mmPerUnit` converts drawing units to millimetres.
PlotTime estimatePlot(const Layer& layer, double mmPerUnit, const PlotterProfile& plotter);

}  // namespace hatch
