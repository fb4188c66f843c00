#pragma once
// Checks shared by the writers (internal to the output module).

#include <cmath>
#include <string>

#include "hatch/core/error.h"
#include "hatch/draw/drawing.h"

namespace hatch::detail {

// `text` as valid UTF-8 without the characters XML 1.0 forbids: invalid bytes become
// U+FFFD, C0 controls other than tab/LF/CR and U+FFFE/U+FFFF are dropped. Used for
// SVG text and PDF metadata (cairo rejects invalid UTF-8).
std::string toValidText(const std::string& text);

// Throws Error(Usage) unless the page size is finite and positive and the unit known.
inline void checkPage(const Drawing& drawing) {
  inchesPerUnit(drawing.unit);  // throws Error(Usage) for an unknown unit
  if (!(std::isfinite(drawing.width) && std::isfinite(drawing.height) && drawing.width > 0 && drawing.height > 0))
    throw Error(Error::Kind::Usage, "", "the page size must be positive (got " + std::to_string(drawing.width) +
                                            " x " + std::to_string(drawing.height) + " " + drawing.unit + ")");
}

// Throws Error(Runtime) if a point or width of the stroke is NaN or infinite (an
// upstream bug).
inline void checkStroke(const Stroke& stroke, const Layer& layer) {
  for (const Vec2& p : stroke.points)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw Error(Error::Kind::Runtime, "", "layer '" + layerLabel(layer) + "' has a non-finite stroke point");
  for (const double w : stroke.widths)
    if (!std::isfinite(w))
      throw Error(Error::Kind::Runtime, "", "layer '" + layerLabel(layer) + "' has a non-finite stroke width");
}

}  // namespace hatch::detail
