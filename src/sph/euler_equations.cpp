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

#include "pair_terms_api.h"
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

constexpr long kBlock = 128;  // particles per call of the pair loops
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

// Particle i's velocity in units of c and density in units of rho0 (all the XSPH pass
// needs besides the positions).
inline void scaleVelocity(const FluidState& s, long i, double c, double rho0, PairWorkspace& ws) {
  const long j = slotOf(ws, i);
  ws.vx[j] = static_cast<float>(s.velocity[i].x() / c);
  ws.vy[j] = static_cast<float>(s.velocity[i].y() / c);
  ws.vz[j] = static_cast<float>(s.velocity[i].z() / c);
  ws.rho[j] = static_cast<float>(s.density[i] / rho0);
}

// Every particle's, the padding at rest with rho = rho0.
void scaleVelocities(const FluidState& s, double c, double rho0, PairWorkspace& ws) {
  const long n = static_cast<long>(s.size()), slots = slotCount(ws, n);
  if (static_cast<long>(ws.rho.size()) != slots) {  // padding values set once: they never change
    for (detail::BigVector<float>* a : {&ws.vx, &ws.vy, &ws.vz}) a->assign(slots, 0.0f);
    ws.rho.assign(slots, 1.0f);
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) scaleVelocity(s, i, c, rho0, ws);
}

// Everything the pair loops read, scaled as pair_terms_api.h says; the padding is massless
// and sits on its block's origin.
void scaleSources(const FluidState& s, double h, double c, double rho0, PairWorkspace& ws) {
  const long n = static_cast<long>(s.size()), slots = slotCount(ws, n);
  if (static_cast<long>(ws.mass.size()) != slots) {  // padding values set once (positions: below)
    for (detail::BigVector<double>* a : {&ws.x, &ws.y, &ws.z}) a->assign(slots, 0.0);
    for (detail::BigVector<float>* a : {&ws.vol, &ws.mass, &ws.pr, &ws.nx, &ws.ny, &ws.nz}) a->assign(slots, 0.0f);
  }
  scaleVelocities(s, c, rho0, ws);
  const double invH = 1.0 / h, invH2 = invH * invH, c2 = c * c;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const long j = slotOf(ws, i);
    ws.x[j] = s.position[i].x(); ws.y[j] = s.position[i].y(); ws.z[j] = s.position[i].z();
    const double rho = s.density[i];
    ws.vol[j] = static_cast<float>(s.mass[i] / rho * invH2);
    ws.mass[j] = static_cast<float>(s.mass[i] / rho0 * invH2);  // > 0: zero marks the padding
    ws.pr[j] = static_cast<float>(rho0 * s.pressure[i] / (c2 * rho * rho));
    ws.nx[j] = static_cast<float>(s.normal[i].x());
    ws.ny[j] = static_cast<float>(s.normal[i].y());
    ws.nz[j] = static_cast<float>(s.normal[i].z());
  }
  // Block origins (the first slot, always a particle) and block-relative positions in h units.
  const long blocks = slots / kPairBlock;
  for (detail::BigVector<double>* a : {&ws.ox, &ws.oy, &ws.oz}) a->resize(blocks);
  for (detail::BigVector<float>* a : {&ws.px, &ws.py, &ws.pz}) a->resize(slots);
#pragma omp parallel for schedule(static)
  for (long b = 0; b < blocks; ++b) {
    const long j0 = b * kPairBlock;
    ws.ox[b] = ws.x[j0]; ws.oy[b] = ws.y[j0]; ws.oz[b] = ws.z[j0];
    for (long j = j0; j < j0 + kPairBlock; ++j) {
      if (ws.mass[j] == 0.0f) { ws.x[j] = ws.ox[b]; ws.y[j] = ws.oy[b]; ws.z[j] = ws.oz[b]; }  // padding
      ws.px[j] = static_cast<float>((ws.x[j] - ws.ox[b]) * invH);
      ws.py[j] = static_cast<float>((ws.y[j] - ws.oy[b]) * invH);
      ws.pz[j] = static_cast<float>((ws.z[j] - ws.oz[b]) * invH);
    }
  }
}

pairs::PairSources view(PairWorkspace& ws, const NeighbourList& nb, double h, bool weights) {
  return {ws.x.data(),  ws.y.data(),   ws.z.data(),    ws.ox.data(),   ws.oy.data(),  ws.oz.data(),
          ws.px.data(), ws.py.data(),  ws.pz.data(),   1.0 / h,        ws.vx.data(),  ws.vy.data(),
          ws.vz.data(), ws.vol.data(), ws.mass.data(), ws.pr.data(),   ws.rho.data(), ws.nx.data(),
          ws.ny.data(), ws.nz.data(),  nb.blockOffset.data(), nb.block.data(),
          ws.slotOf.empty() ? nullptr : ws.slotOf.data(), weights ? ws.weights.data() : nullptr};
}

int kernelCode(const Kernel& kernel) { return kernel.type() == KernelType::M5 ? pairs::kM5 : pairs::kLiu; }

}  // namespace

void eulerRates(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, const Vec3& gravity, double c,
                double rho0, std::vector<double>& drhoDt, std::vector<Vec3>& accel, PairWorkspace& ws,
                const pairs::PairLoops* copy) {
  const long n = static_cast<long>(s.size());
  const double h = kernel.h(), norm = kernel.normalisation();
  drhoDt.resize(n);
  accel.resize(n);
  ws.sums.resize(4 * n);
  if (n == 0) return;
  scaleSources(s, h, c, rho0, ws);
  // m_j W_ij kept for the XSPH pass, a float per lane of the blocks (~365 bytes a
  // particle), while they stay cache-sized; beyond, XSPH recomputes them (the same bits).
  const size_t kept = nb.block.size() * kPairBlock;
  ws.weightsReady = kept * sizeof(float) <= kKeptWeightsMax;
  ws.weights.resize(ws.weightsReady ? kept : 0);
  const pairs::PairSources src = view(ws, nb, h, ws.weightsReady);
  const pairs::PairLoops& loops = copy ? *copy : pairs::pairLoops();
  const long blocks = (n + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static)
  for (long b = 0; b < blocks; ++b)
    loops.rates(src, kernelCode(kernel), b * kBlock, std::min(n, (b + 1) * kBlock), ws.sums.data());
  const double divScale = c * norm * h, pressureScale = h * c * c * norm;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double* sum = ws.sums.data() + 4 * i;
    const Vec3& ni = s.normal[i];
    // sum_j (v_i - v_j) . P_i grad_i W_ij m_j / rho_j
    drhoDt[i] = s.density[i] * divScale * sum[0];  // eq. (3)
    Vec3 p = pressureScale * Vec3(sum[1], sum[2], sum[3]);  // eq. (5): sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W
    p -= p.dot(ni) * ni;  // in the tangent plane of particle i
    accel[i] = gravity - p;  // eq. (2)
  }
}

void eulerUpdate(FluidState& s, double dt, const std::vector<double>& drhoDt, const std::vector<Vec3>& accel,
                 double c, double rho0, bool forXsph, PairWorkspace& ws) {
  const long n = static_cast<long>(s.size());
  const bool scale = forXsph && static_cast<long>(ws.rho.size()) == slotCount(ws, n);  // eulerRates set it up
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    s.density[i] += dt * drhoDt[i];  // rho(t + dt) = rho(t) + dt drho/dt
    s.velocity[i] += dt * accel[i];  // eq. (6)
    if (scale) scaleVelocity(s, i, c, rho0, ws);
  }
  ws.velocitiesScaled = scale;
}

void xsphCorrection(FluidState& s, const NeighbourList& nb, const Kernel& kernel, double c, double rho0, double eps,
                    PairWorkspace& ws, const pairs::PairLoops* copy) {
  const long n = static_cast<long>(s.size());
  const bool scaled = ws.velocitiesScaled;
  ws.velocitiesScaled = false;
  if (eps == 0.0 || n == 0) return;
  ws.sums.resize(4 * n);
  const double h = kernel.h();
  if (!scaled) scaleVelocities(s, c, rho0, ws);
  const bool kept = ws.weightsReady && ws.weights.size() == nb.block.size() * kPairBlock;
  const pairs::PairSources src = view(ws, nb, h, kept);
  const pairs::PairLoops& loops = copy ? *copy : pairs::pairLoops();
  const long blocks = (n + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static)
  for (long b = 0; b < blocks; ++b)
    loops.xsph(src, kernelCode(kernel), b * kBlock, std::min(n, (b + 1) * kBlock), ws.sums.data());
  // v_i += eps sum_j 2 m_j / (rho_i + rho_j) (v_j - v_i) W_ij (Monaghan 1989; the paper's form is eps = 0.5).
  const double scale = eps * 2.0 * h * h * kernel.normalisation() * c;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double* sum = ws.sums.data() + 3 * i;
    s.velocity[i] += scale * Vec3(sum[0], sum[1], sum[2]);
  }
  ws.weightsReady = false;
}

}  // namespace hatch::detail
