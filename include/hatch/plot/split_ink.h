#pragma once
// Ink budgets (--split-ink): a pen that holds a known length of ink (50 m for some
// fineliners, 10 m for markers) is refilled between consecutive parts of its layer.

#include <string>

#include "hatch/draw/drawing.h"

namespace hatch {

// Each layer drawing more than `maxInk` (drawing units, > 0) becomes consecutive
// layers, in plotting order, each drawing at most `maxInk`: strokes are kept whole
// and in order where they fit; a stroke longer than `maxInk` on its own is cut
// inside (at the point where the budget runs out), so the bound always holds.
// The parts keep the pen number and width; their names say the order in letters,
// "hatch (A of C)", "hatch (B of C)", ..., never in digits: vpype makes a layer's
// number from every digit of its label ("2 hatch (1/3)" would be its layer 213, and
// "(10/12)" would sort before "(2/12)"), AxiDraw from the leading number only, so
// with letters both read the pen number and nothing else. Layers within the budget
// are unchanged.
// Throws Error(Usage) if maxInk is not positive and finite.
void splitInk(Drawing& drawing, double maxInk);

// "50m", "10m", "500mm", "2.5m" -> millimetres; throws Error(Usage) naming
// --split-ink on anything else (no unit, a non-positive length).
// The letters of part `index` (0-based): A, B, ..., Z, AA, AB, ... (bijective base 26).
std::string partLetters(size_t index);

double parseInkLength(const std::string& text);

}  // namespace hatch
