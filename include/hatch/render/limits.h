#pragma once
// Jobs that cannot fit are refused before any memory is taken: a particle count whose
// arrays would not fit in this machine's memory, a page whose depth buffer would not.

#include <cstdint>

#include "hatch/render.h"

namespace hatch {

// Peak bytes a particle costs over a whole render (seeding candidates, the prepared
// set, the view's copy, the solver's state and neighbour lists, the fields):
// measured 964 B with `hatch spot.obj --steps 1` at 200k and 800k particles (peak RSS
// 357 and 936 MB), rounded up.
inline constexpr double kBytesPerParticle = 1024;

// Physical memory in bytes, or the cgroup's memory.max when that is lower; 0 if unknown.
std::uint64_t availableMemoryBytes();

// Throws Error(Usage) when params.seed.particles x kBytesPerParticle exceeds
// availableMemoryBytes(), or when the page at `depthPixelsPerUnit` needs a depth
// buffer of more than kMaxDepthBufferPixels (depth_buffer.h), naming the sizes.
void checkLimits(const RenderParams& params, double depthPixelsPerUnit);

}  // namespace hatch
