// Loop subdivision through OpenSubdiv Far (paper section 4, "Initialization": the
// input is the base mesh of a Loop subdivision; the refined vertices seed the particles).

#include <algorithm>
#include <memory>
#include <mutex>
#include <unordered_set>

#include <Eigen/Geometry>
#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include "hatch/core/error.h"
#include "hatch/mesh/weld.h"
#include "hatch/seed/seed.h"
#include "seed_internal.h"

namespace hatch {

namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

// A primvar for PrimvarRefinerReal<double>.
struct Point {
  Vec3 p;
  void Clear() { p.setZero(); }
  void AddWithWeight(const Point& src, double w) { p += w * src.p; }
};

// OpenSubdiv reports through printf by default; the library never prints. Failures
// still surface: TopologyRefinerFactory::Create returns null and we throw.
void silenceOpenSubdiv() {
  static std::once_flag once;
  std::call_once(once, [] {
    Far::SetErrorCallback([](Far::ErrorType, const char*) {});
    Far::SetWarningCallback([](const char*) {});
  });
}

long countEdges(const RefinedMesh& m) {
  std::unordered_set<long long> edges;
  edges.reserve(m.triangles.size() * 2);
  for (const Tri& f : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const long long a = std::min(f[k], f[(k + 1) % 3]), b = std::max(f[k], f[(k + 1) % 3]);
      edges.insert(a << 32 | b);
    }
  return static_cast<long>(edges.size());
}

}  // namespace

RefinedMesh loopControlMesh(const TriangleSoup& soup, double weldTolerance) {
  const Bounds bounds = computeBounds(soup);
  const WeldedMesh welded = weldVertices(soup, weldTolerance * bounds.diagonal());
  const TriangleSoup& w = welded.mesh;
  // Keep triangles with three distinct corners and non-zero area.
  std::vector<int> remap(w.positions.size(), -1);
  RefinedMesh out;
  for (const Tri& f : w.triangles) {
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) continue;
    const Vec3 n = (w.positions[f[1]] - w.positions[f[0]]).cross(w.positions[f[2]] - w.positions[f[0]]);
    if (!(n.squaredNorm() > 0.0)) continue;
    Tri g;
    for (int k = 0; k < 3; ++k) {
      int& r = remap[f[k]];
      if (r < 0) {
        r = static_cast<int>(out.positions.size());
        out.positions.push_back(w.positions[f[k]]);
      }
      g[k] = r;
    }
    out.triangles.push_back(g);
  }
  return out;
}

long loopVertexCount(const RefinedMesh& control, int levels) {
  long v = static_cast<long>(control.positions.size()), e = countEdges(control);
  long f = static_cast<long>(control.triangles.size());
  for (int l = 0; l < levels; ++l) {
    v += e;
    e = 2 * e + 3 * f;
    f *= 4;
    if (v > (1L << 40)) break;  // far beyond any cap; avoids overflow
  }
  return v;
}

namespace {

RefinedMesh refineControl(const RefinedMesh& control, int levels) {
  if (levels < 0) throw Error(Error::Kind::Usage, "", "Loop subdivision levels must be >= 0");
  if (control.triangles.empty()) throw Error(Error::Kind::Runtime, "", "Loop subdivision: no non-degenerate faces");
  if (levels == 0) return control;
  if (loopVertexCount(control, levels) > kMaxRefinedVertices)
    throw Error(Error::Kind::Usage, "", "Loop subdivision: " + std::to_string(levels) + " levels would exceed " +
                                            std::to_string(kMaxRefinedVertices) + " vertices");
  silenceOpenSubdiv();
  // Topology: one descriptor over the control triangles.
  const int nf = static_cast<int>(control.triangles.size());
  std::vector<int> vertsPerFace(nf, 3), indices(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) indices[3 * f + k] = control.triangles[f][k];
  Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(control.positions.size());
  desc.numFaces = nf;
  desc.numVertsPerFace = vertsPerFace.data();
  desc.vertIndicesPerFace = indices.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(desc, Factory::Options(Sdc::SCHEME_LOOP, sdc)));
  if (!refiner) throw Error(Error::Kind::Runtime, "", "Loop subdivision: OpenSubdiv rejected the topology");
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(levels));
  // Positions, level by level (two buffers).
  Far::PrimvarRefinerReal<double> primvar(*refiner);
  std::vector<Point> src(control.positions.size()), dst;
  for (size_t i = 0; i < src.size(); ++i) src[i].p = control.positions[i];
  for (int l = 1; l <= levels; ++l) {
    dst.assign(refiner->GetLevel(l).GetNumVertices(), Point{Vec3::Zero()});
    Point* s = src.data();
    Point* d = dst.data();
    primvar.Interpolate(l, s, d);
    std::swap(src, dst);
  }
  // Output: the last level's vertices and triangles.
  const Far::TopologyLevel& last = refiner->GetLevel(levels);
  RefinedMesh out;
  out.positions.resize(src.size());
  for (size_t i = 0; i < src.size(); ++i) out.positions[i] = src[i].p;
  out.triangles.resize(last.GetNumFaces());
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fv = last.GetFaceVertices(f);
    out.triangles[f] = {fv[0], fv[1], fv[2]};
  }
  return out;
}

}  // namespace

RefinedMesh loopRefine(const TriangleSoup& soup, int levels, double weldTolerance) {
  if (levels < 0) throw Error(Error::Kind::Usage, "", "Loop subdivision levels must be >= 0");
  return refineControl(loopControlMesh(soup, weldTolerance), levels);
}

RefinedMesh detail::loopRefineControl(const RefinedMesh& control, int levels) { return refineControl(control, levels); }

}  // namespace hatch
