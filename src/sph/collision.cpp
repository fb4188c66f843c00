// Particle-triangle collision (paper section 4, "Velocity field on surfaces"): the
// particle is put back on the surface at its exact closest point (which replaces
// the simplified Karabassi et al. [7] test of the paper) and its velocity keeps only
// the tangential component v_tan = v - (v.n_T) n_T of the triangle it touches.

#include <algorithm>

#include <omp.h>

#include "hatch/geometry/surface_tracker.h"
#include "geometry/triangle_index_access.h"
#include "sph_internal.h"

namespace hatch::detail {

namespace {
constexpr long kAhead = 8;  // particles (measured: 4 to 32 alike)
}

void collideRange(FluidState& s, SurfaceTracker& surface, long i0, long i1) {
  for (long i = i0; i < i1; ++i) {
    // The triangle a few particles on.
    if (i + kAhead < i1) detail::prefetchTriangle(surface.index(), s.triangle[i + kAhead]);
    const SurfacePoint hit = surface.closest(i, s.position[i], s.triangle[i]);  // last triangle as hint
    if (hit.triangle < 0) continue;  // empty surface: nothing to collide with
    s.position[i] = hit.position;
    s.triangle[i] = hit.triangle;
    if (hit.normal.squaredNorm() > 0.5) s.normal[i] = hit.normal;  // degenerate triangle: keep the previous normal
    const Vec3& ni = s.normal[i];
    s.velocity[i] -= s.velocity[i].dot(ni) * ni;
  }
}

void collide(FluidState& s, SurfaceTracker& surface) {
  const long n = static_cast<long>(s.size());
  s.normal.resize(n, Vec3::Zero());
  s.triangle.resize(n, -1);
  // The static schedule's split (as the passes before and after: each thread finds its
  // particles in its own cache), by hand so that the look-ahead stays in the thread's part.
#pragma omp parallel
  {
    const long threads = omp_get_num_threads(), t = omp_get_thread_num(), q = n / threads, r = n % threads;
    const long begin = t * q + std::min(t, r), end = begin + q + (t < r ? 1 : 0);
    collideRange(s, surface, begin, end);
  }
}

}  // namespace hatch::detail
