// Kernel properties: normalisation in 1D/2D/3D, derivative and gradient against
// finite differences, compact support, continuity of the M5 pieces.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "sph/pair_terms_api.h"  // module internals: the pair loops
#include "sph/sph_internal.h"
#include "hatch/core/error.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/sph/kernel.h"
#include "sph_fixtures.h"
#include "support/mesh_suite.h"

using namespace hatch;
using namespace hatch::detail;  // white-box tests of the SPH internals
namespace pairs = hatch::detail::pairs;

namespace {

// Composite Simpson of the radial integral of W over all of R^dim.
double integrate(const Kernel& k) {
  const int m = 20000;
  const double b = k.support(), dr = b / m;
  auto f = [&](double r) {
    const double w = k.value(r);
    if (k.dimension() == 1) return 2.0 * w;
    if (k.dimension() == 2) return 2.0 * std::numbers::pi * r * w;
    return 4.0 * std::numbers::pi * r * r * w;
  };
  double sum = f(0.0) + f(b);
  for (int i = 1; i < m; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * dr);
  return sum * dr / 3.0;
}

const KernelType kTypes[] = {KernelType::M5, KernelType::Liu};

}  // namespace

TEST(Kernel, IntegratesToOneInEveryDimension) {
  for (KernelType type : kTypes)
    for (int dim = 1; dim <= 3; ++dim)
      for (double h : {0.01, 0.7, 3.0}) {
        const Kernel k(type, h, dim);
        EXPECT_NEAR(integrate(k), 1.0, 1e-9) << "type " << int(type) << " dim " << dim << " h " << h;
      }
}

TEST(Kernel, SupportRadius) {
  EXPECT_DOUBLE_EQ(Kernel(KernelType::M5, 0.4).support(), 1.0);
  EXPECT_DOUBLE_EQ(Kernel(KernelType::Liu, 0.4).support(), 0.8);
  for (KernelType type : kTypes) {
    const Kernel k(type, 0.4);
    EXPECT_EQ(k.value(k.support()), 0.0);
    EXPECT_EQ(k.value(1.5 * k.support()), 0.0);
    EXPECT_EQ(k.derivative(k.support() * 1.01), 0.0);
    EXPECT_GT(k.value(0.0), 0.0);
    // Close to the edge the value goes smoothly to 0 (M5 as (2.5-q)^4, Liu as (2-R)^2).
    EXPECT_LT(std::abs(k.value(0.999 * k.support())), 1e-5 * k.value(0.0));
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifference) {
  for (KernelType type : kTypes)
    for (int dim = 1; dim <= 3; ++dim) {
      const Kernel k(type, 0.8, dim);
      double scale = 0.0;
      for (int i = 0; i <= 1000; ++i) scale = std::max(scale, std::abs(k.derivative(i * k.support() / 1000)));
      for (int i = 1; i < 400; ++i) {
        const double r = i * k.support() / 400.0, e = 1e-6;
        const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
        EXPECT_NEAR(k.derivative(r), fd, 1e-6 * scale) << "r " << r;
      }
    }
}

TEST(Kernel, GradientMatchesNumericalGradient) {
  for (KernelType type : kTypes) {
    const Kernel k(type, 0.5, 2);
    const Vec3 samples[] = {{0.1, 0.2, -0.05}, {-0.6, 0.3, 0.2}, {0.01, -0.02, 0.9}, {0.7, 0.2, 0.1}};
    for (const Vec3& x : samples) {
      Vec3 fd;
      for (int d = 0; d < 3; ++d) {
        Vec3 e = Vec3::Zero();
        e[d] = 1e-6;
        fd[d] = (k.value((x + e).norm()) - k.value((x - e).norm())) / 2e-6;
      }
      EXPECT_LT((k.gradient(x) - fd).norm(), 1e-6 * std::max(1.0, fd.norm()));
      // Antisymmetric: grad_i W(x_ij) = -grad_j W(x_ji).
      EXPECT_LT((k.gradient(x) + k.gradient(-x)).norm(), 1e-15);
    }
    EXPECT_EQ(k.gradient(Vec3::Zero()).norm(), 0.0);
  }
}

TEST(Kernel, M5IsContinuousAcrossItsPieces) {
  const Kernel k(KernelType::M5, 1.0, 2);
  for (double b : {0.5, 1.5, 2.5}) {
    EXPECT_NEAR(k.value(b - 1e-9), k.value(b + 1e-9), 1e-8);
    EXPECT_NEAR(k.derivative(b - 1e-9), k.derivative(b + 1e-9), 1e-7);
  }
  // Monotone decreasing on the support.
  for (int i = 1; i <= 250; ++i) EXPECT_LE(k.derivative(i * 0.01), 0.0);
}

TEST(Kernel, RejectsInvalidArguments) {
  EXPECT_THROW(Kernel(KernelType::M5, 0.0), Error);
  EXPECT_THROW(Kernel(KernelType::M5, -1.0), Error);
  EXPECT_THROW(Kernel(KernelType::Liu, 1.0, 4), Error);
  try {
    Kernel(KernelType::M5, std::nan(""));
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage);
  }
}

// The single-precision pair loops (src/sph/pair_terms.h) against a plain double-precision
// evaluation of eqs. (3), (5) and XSPH with Kernel, on a sphere with a random tangential
// flow and densities 1% off rest; and the AVX2 copy against the generic one, bit for bit.
namespace {

struct PairCase {
  FluidState s;
  NeighbourList nb;
  Kernel kernel{KernelType::M5, 1.0};
};

PairCase pairCase(KernelType type, double scale, double apart = 0.0) {
  TriangleSoup sphere = test::icosphere(4, scale, Vec3(3 * scale, -2 * scale, scale));
  if (apart > 0.0) {  // a second sphere `apart` radii away: the curve order jumps between them
    const TriangleSoup other = test::icosphere(4, scale, Vec3((3 + apart) * scale, -2 * scale, scale));
    const int base = static_cast<int>(sphere.positions.size());
    sphere.positions.insert(sphere.positions.end(), other.positions.begin(), other.positions.end());
    for (const Tri& t : other.triangles) sphere.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  const TriangleIndex surface(sphere);
  const ParticleSet p = test::vertexParticles(sphere, surface);
  PairCase c;
  c.kernel = Kernel(type, 1.3 * p.spacing);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<int> order = hilbertOrder(p.position);
  for (int k : order) {
    c.s.position.push_back(p.position[k]);
    c.s.normal.push_back(p.normal[k]);
    c.s.mass.push_back(p.mass[k]);
    const Vec3 v = scale * Vec3(u(rng), u(rng), u(rng));
    c.s.velocity.push_back(v - v.dot(p.normal[k]) * p.normal[k]);
    c.s.density.push_back(1.0 + 0.01 * u(rng));
  }
  equationOfState(c.s, 10.0 * scale, 1.0);
  c.nb = findNeighbours(c.s.position, c.kernel.support() + 0.25 * c.kernel.h());
  return c;
}

// Eqs. (3), (5) + gravity, then XSPH, in double, pair by pair.
void referenceStep(const PairCase& c, std::vector<double>& drho, std::vector<Vec3>& accel, std::vector<Vec3>& xsph) {
  const FluidState& s = c.s;
  const size_t n = s.size();
  drho.assign(n, 0.0); accel.assign(n, Vec3::Zero()); xsph.assign(n, Vec3::Zero());
  for (size_t i = 0; i < n; ++i) {
    const Vec3& ni = s.normal[i];
    for (long k = c.nb.offset[i]; k < c.nb.offset[i + 1]; ++k) {
      const int j = c.nb.index[k];
      Vec3 g = c.kernel.gradient(s.position[i] - s.position[j]);
      g -= g.dot(ni) * ni;
      drho[i] += s.density[i] * s.mass[j] / s.density[j] * (s.velocity[i] - s.velocity[j]).dot(g);
      accel[i] -= s.mass[j] *
                  (s.pressure[i] / (s.density[i] * s.density[i]) + s.pressure[j] / (s.density[j] * s.density[j])) * g;
      xsph[i] += 2.0 * s.mass[j] / (s.density[i] + s.density[j]) *
                 c.kernel.value((s.position[i] - s.position[j]).norm()) * (s.velocity[j] - s.velocity[i]);
    }
  }
}

double rms(const std::vector<double>& a) {
  double s = 0;
  for (double x : a) s += x * x;
  return std::sqrt(s / a.size());
}
double rms(const std::vector<Vec3>& a) {
  double s = 0;
  for (const Vec3& x : a) s += x.squaredNorm();
  return std::sqrt(s / a.size());
}

// One evaluation of eqs. (3), (5) and XSPH through the pair loops against referenceStep:
// the largest error of each field relative to its RMS. `ws` keeps the pair workspace.
struct PairErrors {
  double drho, accel, xsph;
};
PairErrors pairErrors(PairCase& c, double sound, PairWorkspace& ws) {
  std::vector<double> drho, refDrho;
  std::vector<Vec3> accel, refAccel, refXsph;
  referenceStep(c, refDrho, refAccel, refXsph);
  eulerRates(c.s, c.nb, c.kernel, Vec3::Zero(), sound, 1.0, drho, accel, ws);
  const std::vector<Vec3> v0 = c.s.velocity;
  xsphCorrection(c.s, c.nb, c.kernel, sound, 1.0, 1.0, ws);
  double eDrho = 0, eAccel = 0, eXsph = 0;
  for (size_t i = 0; i < c.s.size(); ++i) {
    eDrho = std::max(eDrho, std::abs(drho[i] - refDrho[i]));
    eAccel = std::max(eAccel, (accel[i] - refAccel[i]).norm());
    eXsph = std::max(eXsph, (c.s.velocity[i] - v0[i] - refXsph[i]).norm());
  }
  return {eDrho / rms(refDrho), eAccel / rms(refAccel), eXsph / rms(refXsph)};
}

}  // namespace

TEST(PairLoops, AgreeWithDoublePrecisionAtAnyScale) {
  for (KernelType type : {KernelType::M5, KernelType::Liu})
    for (double scale : {1e-6, 1.0, 1e6}) {  // the single-precision terms are scale-free
      PairCase c = pairCase(type, scale);
      PairWorkspace ws;
      const PairErrors e = pairErrors(c, 10.0 * scale, ws);
      std::printf("[ info ] %s scale %g: max error / rms: drho/dt %.2g, accel %.2g, xsph %.2g\n",
                  type == KernelType::M5 ? "M5" : "Liu", scale, e.drho, e.accel, e.xsph);
      // Largest error relative to the field's RMS: float rounding of ~40 terms.
      EXPECT_LT(e.drho, 1e-5) << "scale " << scale;
      EXPECT_LT(e.accel, 1e-5) << "scale " << scale;
      EXPECT_LT(e.xsph, 1e-5) << "scale " << scale;
    }
}

// Where the curve order jumps between two distant parts inside one block, the block-relative
// offsets lose precision in proportion to the block's span (pair_terms.h): the error stays
// within 1e-5 + 1e-7 x (the widest block's span in h) of the RMS.
TEST(PairLoops, PrecisionFollowsTheBlockSpanAcrossDistantParts) {
  for (double apart : {50.0, 5000.0}) {
    PairCase c = pairCase(KernelType::M5, 1.0, apart);
    PairWorkspace ws;
    const PairErrors e = pairErrors(c, 10.0, ws);
    double span = 0;  // the widest block, in h
    for (size_t j = 0; j < ws.px.size(); ++j)
      span = std::max({span, std::abs(double(ws.px[j])), std::abs(double(ws.py[j])), std::abs(double(ws.pz[j]))});
    std::printf(
        "[ info ] two spheres %g radii apart, widest block %.0f h: max error / rms: drho/dt %.2g, accel %.2g, xsph "
        "%.2g\n",
        apart, span, e.drho, e.accel, e.xsph);
    const double bound = 1e-5 + 1e-7 * span;
    EXPECT_GT(span, 100.0) << "no block spans the two spheres: the case tests nothing";
    EXPECT_LT(e.drho, bound);
    EXPECT_LT(e.accel, bound);
    EXPECT_LT(e.xsph, bound);
  }
}

// The solver's layout (pairSlots: a new, padded block where the curve order jumps) keeps
// every block within 4 h of its first particle, and with it the full precision across
// distant parts.
TEST(PairLoops, CompactSlotsKeepThePrecisionAcrossDistantParts) {
  for (double apart : {50.0, 5000.0}) {
    PairCase c = pairCase(KernelType::M5, 1.0, apart);
    const double h = c.kernel.h();
    PairWorkspace ws;
    ws.slotOf = pairSlots(c.s.position, 4.0 * h);
    for (size_t i = 1; i < ws.slotOf.size(); ++i) ASSERT_GT(ws.slotOf[i], ws.slotOf[i - 1]);
    for (size_t i = 0; i < ws.slotOf.size(); ++i) {  // within 4 h of the block's first particle
      size_t first = i;
      while (first > 0 && ws.slotOf[first - 1] / kPairBlock == ws.slotOf[i] / kPairBlock) --first;
      ASSERT_EQ(ws.slotOf[first] % kPairBlock, 0) << "a block starts with padding";
      ASSERT_LE((c.s.position[i] - c.s.position[first]).cwiseAbs().maxCoeff(), 4.0 * h);
    }
    c.nb = findNeighbours(c.s.position, c.kernel.support() + 0.25 * h, ws.slotOf);
    const PairErrors e = pairErrors(c, 10.0, ws);
    const double slots = static_cast<double>(ws.x.size()) / c.s.size();
    std::printf(
        "[ info ] two spheres %g radii apart, %.3f slots per particle: max error / rms: drho/dt %.2g, accel %.2g, xsph "
        "%.2g\n",
        apart, slots, e.drho, e.accel, e.xsph);
    EXPECT_LT(e.drho, 1e-5);
    EXPECT_LT(e.accel, 1e-5);
    EXPECT_LT(e.xsph, 1e-5);
  }
}

// Every instruction-set copy of the pair loops gives the generic copy's bits.
TEST(PairLoops, EveryCopyGivesTheGenericBits) {
  int tested = 0;
  for (const pairs::PairLoops* copy : {pairs::avx2PairLoops(), pairs::avx512PairLoops()}) {
    if (!copy) continue;  // not built, or not on this processor
    ++tested;
    for (KernelType type : {KernelType::M5, KernelType::Liu}) {
      PairCase a = pairCase(type, 1.0), b = pairCase(type, 1.0);
      std::vector<double> drhoA, drhoB;
      std::vector<Vec3> accelA, accelB;
      PairWorkspace wa, wb;
      eulerRates(a.s, a.nb, a.kernel, Vec3(0, 0, -1), 10.0, 1.0, drhoA, accelA, wa, &pairs::genericPairLoops());
      eulerRates(b.s, b.nb, b.kernel, Vec3(0, 0, -1), 10.0, 1.0, drhoB, accelB, wb, copy);
      xsphCorrection(a.s, a.nb, a.kernel, 10.0, 1.0, 0.5, wa, &pairs::genericPairLoops());
      xsphCorrection(b.s, b.nb, b.kernel, 10.0, 1.0, 0.5, wb, copy);
      ASSERT_EQ(drhoA, drhoB);
      for (size_t i = 0; i < a.s.size(); ++i) {
        ASSERT_EQ(accelA[i], accelB[i]) << i;
        ASSERT_EQ(a.s.velocity[i], b.s.velocity[i]) << i;
      }
    }
  }
  if (tested == 0) GTEST_SKIP() << "no AVX2 or AVX-512 copy, or neither on this processor";
}

// The explicit Euler update hands the XSPH pass its scaled velocities and densities: the
// same bits as when the XSPH pass scales them itself.
TEST(PairLoops, XsphAfterEulerUpdateGivesTheSelfScaledBits) {
  for (KernelType type : {KernelType::M5, KernelType::Liu}) {
    PairCase a = pairCase(type, 1.0), b = pairCase(type, 1.0);
    std::vector<double> drhoA, drhoB;
    std::vector<Vec3> accelA, accelB;
    PairWorkspace wa, wb;
    const double dt = 1e-3;
    eulerRates(a.s, a.nb, a.kernel, Vec3(0, 0, -1), 10.0, 1.0, drhoA, accelA, wa);
    eulerRates(b.s, b.nb, b.kernel, Vec3(0, 0, -1), 10.0, 1.0, drhoB, accelB, wb);
    eulerUpdate(a.s, dt, drhoA, accelA, 10.0, 1.0, true, wa);  // scales on the way
    eulerUpdate(b.s, dt, drhoB, accelB, 10.0, 1.0, false, wb);  // leaves it to xsphCorrection
    ASSERT_TRUE(wa.velocitiesScaled);
    ASSERT_FALSE(wb.velocitiesScaled);
    xsphCorrection(a.s, a.nb, a.kernel, 10.0, 1.0, 0.5, wa);
    xsphCorrection(b.s, b.nb, b.kernel, 10.0, 1.0, 0.5, wb);
    EXPECT_FALSE(wa.velocitiesScaled);
    for (size_t i = 0; i < a.s.size(); ++i) {
      ASSERT_EQ(a.s.velocity[i], b.s.velocity[i]) << i;
      ASSERT_EQ(a.s.density[i], b.s.density[i]) << i;
    }
  }
}

// The XSPH pass takes m_j W_ij as eulerRates kept them, or recomputes them when they are not
// kept: the same bits either way, with every copy of the pair loops.
TEST(PairLoops, XsphFromKeptWeightsGivesTheRecomputedBits) {
  std::vector<const pairs::PairLoops*> copies{&pairs::genericPairLoops()};
  for (const pairs::PairLoops* copy : {pairs::avx2PairLoops(), pairs::avx512PairLoops()})
    if (copy) copies.push_back(copy);
  for (const pairs::PairLoops* copy : copies)
    for (KernelType type : {KernelType::M5, KernelType::Liu}) {
      PairCase a = pairCase(type, 1.0), b = pairCase(type, 1.0);
      std::vector<double> drho;
      std::vector<Vec3> accel;
      PairWorkspace wa, wb;
      eulerRates(a.s, a.nb, a.kernel, Vec3(0, 0, -1), 10.0, 1.0, drho, accel, wa, copy);
      eulerRates(b.s, b.nb, b.kernel, Vec3(0, 0, -1), 10.0, 1.0, drho, accel, wb, copy);
      ASSERT_TRUE(wa.weightsReady);
      wb.weightsReady = false;  // recompute W
      const std::vector<Vec3> v0 = a.s.velocity;
      xsphCorrection(a.s, a.nb, a.kernel, 10.0, 1.0, 0.5, wa, copy);
      xsphCorrection(b.s, b.nb, b.kernel, 10.0, 1.0, 0.5, wb, copy);
      long moved = 0;
      for (size_t i = 0; i < a.s.size(); ++i) {
        ASSERT_EQ(a.s.velocity[i], b.s.velocity[i]) << i;
        moved += a.s.velocity[i] != v0[i];
      }
      EXPECT_GT(moved, static_cast<long>(a.s.size()) / 2) << "XSPH changed too few velocities to test anything";
    }
}
