#pragma once
// The provenance written into every drawing (SVG <desc>, PDF Subject): a function of
// the model's bytes and the drawing's parameters only, so that the same model and
// look give the same file bytes in any folder, at any thread count, on every run.

#include <cstdint>
#include <string>

#include "hatch/render.h"

namespace hatch {

// Every RenderParams field that can change the drawing, as "name=value" tokens in a
// fixed order, defaults included: numbers in their shortest round-trip form ("30",
// "0.35", "1e-06"), vectors "x,y,z", unset optionals "none", enums by name.
// Left out: threads, frames, title (they never change the drawing).
std::string canonicalParams(const RenderParams& params);

// "hatch VERSION; model NAME fnv1a64 HASH; PARAMS": NAME is the model's file name
// without its directory, HASH fnv1a64() of its bytes in hex, PARAMS canonicalParams.
std::string provenance(const std::string& modelFileName, std::uint64_t modelHash, const RenderParams& params);

// hatch's version ("0.1.0").
const char* hatchVersion();

}  // namespace hatch
