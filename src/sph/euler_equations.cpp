// SPH Euler equations of a weakly compressible inviscid fluid (paper section 3.1):
// continuity (3), Morris et al. 1997 equation of state (4) and the symmetric
// pressure acceleration (5) plus gravity (2). Gathered per particle: each particle
// sums over its own neighbour list and writes only its own slot.
//
// Speed: the pair terms are computed in single precision by the loops of pair_terms.h
// (8-wide vectors with AVX2 or AVX-512VL), on quantities scaled to order 1; the sums come back in
// double and get their dimensional factors and the tangent-plane projection here.

#include <algorithm>
#include <cmath>

#include "sph_internal.h"

namespace hatch::detail {

void equationOfState(FluidState& s, double soundSpeed, double rho0) {
  const long n = static_cast<long>(s.size());
  const double c2 = soundSpeed * soundSpeed;
  s.pressure.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) s.pressure[i] = pressureOf(s.density[i], c2, rho0);
}

namespace {

namespace pairs = detail::pairs;

// Largest m_j W_ij store kept from the rates pass for XSPH (~365k particles at the default
// skin): keeping it makes a force pass 15% faster at 100k and 10% at 300k particles, but 5%
// slower at 1M (scripts/bench.sh).
constexpr size_t kKeptWeightsMax = size_t(128) << 20;
static_assert(kPairBlock == pairs::kBlockWidth, "one block width for the lists and the pair loops");

// Slot of particle i (pairSlots), and the number of slots in whole blocks.
long slotOf(const PairWorkspace& ws, long i) { return ws.slotOf.empty() ? i : ws.slotOf[i]; }
long slotCount(const PairWorkspace& ws, long n) {
  const long used = n == 0 ? 0 : slotOf(ws, n - 1) + 1;
  return (used + kPairBlock - 1) / kPairBlock * kPairBlock;
}

// Particle i's velocity in units of c and density in units of rho0, at its slot j of the
// four arrays: (vx, vy, vz, rho) at time t for the rates pass, (ux, uy, uz, urho) after the
// Euler update for the XSPH pass (two sets, so that no pass writes what another thread's reads).
inline void scaleVelocity(const FluidState& s, long i, long j, double c, double rho0, float* vx, float* vy,
                          float* vz, float* rho) {
  vx[j] = static_cast<float>(s.velocity[i].x() / c);
  vy[j] = static_cast<float>(s.velocity[i].y() / c);
  vz[j] = static_cast<float>(s.velocity[i].z() / c);
  rho[j] = static_cast<float>(s.density[i] / rho0);
}
inline void scaleForXsph(const FluidState& s, long i, double c, double rho0, PairWorkspace& ws) {
  scaleVelocity(s, i, slotOf(ws, i), c, rho0, ws.ux.data(), ws.uy.data(), ws.uz.data(), ws.urho.data());
}

// Array sizes and the padding's values (set once: they never change): the padding is massless
// at rest with rho = rho0; firstOf[b]: block b's first particle (slotOf ascends), firstOf[blocks] = n.
void sizeWorkspace(long n, PairWorkspace& ws) {
  const long slots = slotCount(ws, n), blocks = slots / kPairBlock;
  if (static_cast<long>(ws.mass.size()) == slots && static_cast<long>(ws.firstOf.size()) == blocks + 1 &&
      ws.firstOf.back() == n)
    return;
  for (detail::BigVector<double>* a : {&ws.x, &ws.y, &ws.z}) a->assign(slots, 0.0);
  for (detail::BigVector<float>* a : {&ws.vol, &ws.mass, &ws.pr, &ws.nx, &ws.ny, &ws.nz, &ws.vx, &ws.vy, &ws.vz,
                                      &ws.ux, &ws.uy, &ws.uz, &ws.px, &ws.py, &ws.pz})
    a->assign(slots, 0.0f);
  ws.rho.assign(slots, 1.0f);
  ws.urho.assign(slots, 1.0f);
  for (detail::BigVector<double>* a : {&ws.ox, &ws.oy, &ws.oz}) a->assign(blocks, 0.0);
  ws.firstOf.assign(blocks + 1, n);
  for (long i = n - 1; i >= 0; --i) ws.firstOf[slotOf(ws, i) / kPairBlock] = i;
}

pairs::PairSources view(PairWorkspace& ws, const NeighbourList& nb, double h, bool weights, bool updated) {
  const float *vx = updated ? ws.ux.data() : ws.vx.data(), *vy = updated ? ws.uy.data() : ws.vy.data(),
              *vz = updated ? ws.uz.data() : ws.vz.data(), *rho = updated ? ws.urho.data() : ws.rho.data();
  return {ws.x.data(),  ws.y.data(),  ws.z.data(),   ws.ox.data(),   ws.oy.data(), ws.oz.data(),
          ws.px.data(), ws.py.data(), ws.pz.data(),  1.0 / h,        vx,           vy,
          vz,           ws.vol.data(), ws.mass.data(), ws.pr.data(), rho,          ws.nx.data(),
          ws.ny.data(), ws.nz.data(), nb.blockOffset.data(), nb.block.data(),
          ws.slotOf.empty() ? nullptr : ws.slotOf.data(), weights ? ws.weights.data() : nullptr};
}

int kernelCode(const Kernel& kernel) { return kernel.type() == KernelType::M5 ? pairs::kM5 : pairs::kLiu; }

}  // namespace

PairPass preparePairs(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, double c, double rho0,
                      PairWorkspace& ws, const pairs::PairLoops* copy) {
  const long n = static_cast<long>(s.size());
  sizeWorkspace(n, ws);
  ws.sums.resize(4 * n);
  // m_j W_ij kept for the XSPH pass, a float per lane of the blocks (~365 bytes a
  // particle), while they stay cache-sized; beyond, XSPH recomputes them (the same bits).
  const size_t kept = nb.block.size() * kPairBlock;
  ws.weightsReady = kept * sizeof(float) <= kKeptWeightsMax;
  ws.weights.resize(ws.weightsReady ? kept : 0);
  const double h = kernel.h(), norm = kernel.normalisation();
  PairPass p;
  p.rates = view(ws, nb, h, ws.weightsReady, false);
  p.xsph = view(ws, nb, h, ws.weightsReady, true);
  p.loops = copy ? copy : &pairs::pairLoops();
  p.kernel = kernelCode(kernel);
  p.h = h; p.c = c; p.rho0 = rho0;
  p.divScale = c * norm * h;
  p.pressureScale = h * c * c * norm;
  p.xsphScale = 2.0 * h * h * norm * c;
  p.blocks = static_cast<long>(ws.firstOf.size()) - 1;
  return p;
}

// Everything the pair loops read for the particles of pair block b, scaled as pair_terms_api.h
// says, then the block's origin (its first slot, always a particle) and its slots' positions
// relative to it in h units; the padding sits on the origin.
void scaleBlock(const FluidState& s, const PairPass& p, PairWorkspace& ws, long b) {
  const double invH = 1.0 / p.h, invH2 = invH * invH, c2 = p.c * p.c, rho0 = p.rho0;
  for (long i = ws.firstOf[b]; i < ws.firstOf[b + 1]; ++i) {
    const long j = slotOf(ws, i);
    ws.x[j] = s.position[i].x(); ws.y[j] = s.position[i].y(); ws.z[j] = s.position[i].z();
    const double rho = s.density[i];
    ws.vol[j] = static_cast<float>(s.mass[i] / rho * invH2);
    ws.mass[j] = static_cast<float>(s.mass[i] / rho0 * invH2);  // > 0: zero marks the padding
    ws.pr[j] = static_cast<float>(rho0 * s.pressure[i] / (c2 * rho * rho));
    ws.nx[j] = static_cast<float>(s.normal[i].x());
    ws.ny[j] = static_cast<float>(s.normal[i].y());
    ws.nz[j] = static_cast<float>(s.normal[i].z());
    scaleVelocity(s, i, j, p.c, rho0, ws.vx.data(), ws.vy.data(), ws.vz.data(), ws.rho.data());
  }
  const long j0 = b * kPairBlock;
  ws.ox[b] = ws.x[j0]; ws.oy[b] = ws.y[j0]; ws.oz[b] = ws.z[j0];
  for (long j = j0; j < j0 + kPairBlock; ++j) {
    if (ws.mass[j] == 0.0f) { ws.x[j] = ws.ox[b]; ws.y[j] = ws.oy[b]; ws.z[j] = ws.oz[b]; }  // padding
    ws.px[j] = static_cast<float>((ws.x[j] - ws.ox[b]) * invH);
    ws.py[j] = static_cast<float>((ws.y[j] - ws.oy[b]) * invH);
    ws.pz[j] = static_cast<float>((ws.z[j] - ws.oz[b]) * invH);
  }
}

void ratesRange(const FluidState& s, const PairPass& p, const Vec3& gravity, long i0, long i1,
                std::vector<double>& drhoDt, std::vector<Vec3>& accel, PairWorkspace& ws) {
  p.loops->rates(p.rates, p.kernel, i0, i1, ws.sums.data());
  for (long i = i0; i < i1; ++i) {
    const double* sum = ws.sums.data() + 4 * i;
    const Vec3& ni = s.normal[i];
    // sum_j (v_i - v_j) . P_i grad_i W_ij m_j / rho_j
    drhoDt[i] = s.density[i] * p.divScale * sum[0];  // eq. (3)
    Vec3 a = p.pressureScale * Vec3(sum[1], sum[2], sum[3]);  // eq. (5): sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W
    a -= a.dot(ni) * ni;  // in the tangent plane of particle i
    accel[i] = gravity - a;  // eq. (2)
  }
}

void updateRange(FluidState& s, double dt, const std::vector<double>& drhoDt, const std::vector<Vec3>& accel,
                 double c, double rho0, PairWorkspace* forXsph, long i0, long i1) {
  for (long i = i0; i < i1; ++i) {
    s.density[i] += dt * drhoDt[i];  // rho(t + dt) = rho(t) + dt drho/dt
    s.velocity[i] += dt * accel[i];  // eq. (6)
    if (forXsph) scaleForXsph(s, i, c, rho0, *forXsph);
  }
}

void xsphRange(FluidState& s, const PairPass& p, double eps, long i0, long i1, PairWorkspace& ws) {
  if (eps == 0.0) return;
  const pairs::PairSources& src = p.xsph;
  p.loops->xsph(src, p.kernel, i0, i1, ws.sums.data());
  // v_i += eps sum_j 2 m_j / (rho_i + rho_j) (v_j - v_i) W_ij (Monaghan 1989; the paper's form is eps = 0.5).
  const double scale = eps * p.xsphScale;
  for (long i = i0; i < i1; ++i) {
    const double* sum = ws.sums.data() + 3 * i;
    s.velocity[i] += scale * Vec3(sum[0], sum[1], sum[2]);
  }
}

void eulerRates(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, const Vec3& gravity, double c,
                double rho0, std::vector<double>& drhoDt, std::vector<Vec3>& accel, PairWorkspace& ws,
                const pairs::PairLoops* copy) {
  const long n = static_cast<long>(s.size());
  drhoDt.resize(n);
  accel.resize(n);
  ws.sums.resize(4 * n);
  if (n == 0) return;
  const PairPass p = preparePairs(s, nb, kernel, c, rho0, ws, copy);
  const long chunks = (n + kPassChunk - 1) / kPassChunk;
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (long b = 0; b < p.blocks; ++b) scaleBlock(s, p, ws, b);
#pragma omp for schedule(static)
    for (long k = 0; k < chunks; ++k)
      ratesRange(s, p, gravity, k * kPassChunk, std::min(n, (k + 1) * kPassChunk), drhoDt, accel, ws);
  }
}

void eulerUpdate(FluidState& s, double dt, const std::vector<double>& drhoDt, const std::vector<Vec3>& accel,
                 double c, double rho0, bool forXsph, PairWorkspace& ws) {
  const long n = static_cast<long>(s.size());
  const bool scale = forXsph && static_cast<long>(ws.urho.size()) == slotCount(ws, n);  // eulerRates set it up
#pragma omp parallel for schedule(static)
  for (long k = 0; k < (n + kPassChunk - 1) / kPassChunk; ++k)
    updateRange(s, dt, drhoDt, accel, c, rho0, scale ? &ws : nullptr, k * kPassChunk,
                std::min(n, (k + 1) * kPassChunk));
  ws.velocitiesScaled = scale;
}

void xsphCorrection(FluidState& s, const NeighbourList& nb, const Kernel& kernel, double c, double rho0, double eps,
                    PairWorkspace& ws, const pairs::PairLoops* copy) {
  const long n = static_cast<long>(s.size());
  const bool scaled = ws.velocitiesScaled;
  ws.velocitiesScaled = false;
  if (eps == 0.0 || n == 0) return;
  const bool kept = ws.weightsReady && ws.weights.size() == nb.block.size() * kPairBlock;
  sizeWorkspace(n, ws);
  ws.sums.resize(4 * n);
  PairPass p;
  p.xsph = view(ws, nb, kernel.h(), kept, true);
  p.loops = copy ? copy : &pairs::pairLoops();
  p.kernel = kernelCode(kernel);
  p.xsphScale = 2.0 * kernel.h() * kernel.h() * kernel.normalisation() * c;
  const long chunks = (n + kPassChunk - 1) / kPassChunk;
#pragma omp parallel
  {
    if (!scaled) {
#pragma omp for schedule(static)
      for (long i = 0; i < n; ++i) scaleForXsph(s, i, c, rho0, ws);
    }
#pragma omp for schedule(static)
    for (long k = 0; k < chunks; ++k) xsphRange(s, p, eps, k * kPassChunk, std::min(n, (k + 1) * kPassChunk), ws);
  }
  ws.weightsReady = false;
}

}  // namespace hatch::detail
