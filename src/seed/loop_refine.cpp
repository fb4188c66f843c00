// Loop subdivision through OpenSubdiv Far (paper section 4, "Initialization": the
// input is the base mesh of a Loop subdivision; the refined vertices seed the particles).

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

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

// Distinct undirected edges: the triangle sides bucketed by their lower vertex (counting
// sort), then the distinct upper vertices counted per bucket (a few entries each).
long countEdges(const RefinedMesh& m) {
  const size_t nv = m.positions.size();
  std::vector<int> start(nv + 2, 0);
  for (const Tri& f : m.triangles)
    for (int k = 0; k < 3; ++k) ++start[std::min(f[k], f[(k + 1) % 3]) + 2];
  for (size_t v = 2; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<int> upper(start.back());
  for (const Tri& f : m.triangles)
    for (int k = 0; k < 3; ++k) upper[start[std::min(f[k], f[(k + 1) % 3]) + 1]++] = std::max(f[k], f[(k + 1) % 3]);
  long edges = 0;
  for (size_t v = 0; v < nv; ++v) {
    const auto lo = upper.begin() + start[v], hi = upper.begin() + start[v + 1];
    std::sort(lo, hi);
    edges += std::unique(lo, hi) - lo;
  }
  return edges;
}

}  // namespace

RefinedMesh loopControlMesh(const TriangleSoup& soup) {
  const WeldedMesh welded = weldForTopology(soup);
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

// True if OpenSubdiv's next Loop step from `level` applies only the smooth masks: a
// closed 2-manifold with no sharpness (every edge with two faces, every vertex
// smooth), so every child vertex is smooth too.
bool smoothClosed(const Far::TopologyLevel& level) {
  bool ok = true;
#pragma omp parallel for schedule(static) reduction(&& : ok) if(level.GetNumEdges() >= detail::kMinParallel)
  for (int e = 0; e < level.GetNumEdges(); ++e)
    ok = ok && level.GetEdgeFaces(e).size() == 2 && !level.IsEdgeNonManifold(e) && !level.IsEdgeBoundary(e) &&
         level.GetEdgeSharpness(e) == 0.0f;
#pragma omp parallel for schedule(static) reduction(&& : ok) if(level.GetNumVertices() >= detail::kMinParallel)
  for (int v = 0; v < level.GetNumVertices(); ++v)
    ok = ok && level.GetVertexRule(v) == Sdc::Crease::RULE_SMOOTH && !level.IsVertexNonManifold(v) &&
         !level.IsVertexBoundary(v) && level.GetVertexSharpness(v) == 0.0f;
  return ok;
}

// One Loop step from a smoothClosed level, as OpenSubdiv's RefineUniform + 
// PrimvarRefinerReal<double>::Interpolate would do it, bit for bit: the same child
// numbering (vertex children first, then edge children; child faces 4f..4f+3), the
// same masks (Sdc::Scheme<SCHEME_LOOP>::assignSmoothMaskFor{Edge,Vertex}) applied in
// the same order (interpFromEdges, interpFromVerts). Every child writes only its own
// slot, in parallel; OpenSubdiv would build the whole last level's topology for this.
RefinedMesh loopStepSmooth(const Far::TopologyLevel& level, const std::vector<Point>& src) {
  const int nv = level.GetNumVertices(), ne = level.GetNumEdges(), nf = level.GetNumFaces();
  RefinedMesh out;
  out.positions.resize(static_cast<size_t>(nv) + ne);
#pragma omp parallel for schedule(static) if(ne >= detail::kMinParallel)
  for (int e = 0; e < ne; ++e) {
    const Far::ConstIndexArray ev = level.GetEdgeVertices(e), ef = level.GetEdgeFaces(e);
    Point p;
    p.Clear();
    p.AddWithWeight(src[ev[0]], double(0.375f));
    p.AddWithWeight(src[ev[1]], double(0.375f));
    for (int i = 0; i < ef.size(); ++i) {
      const Far::ConstIndexArray fe = level.GetFaceEdges(ef[i]), fv = level.GetFaceVertices(ef[i]);
      int eInFace = 0;
      while (fe[eInFace] != e) ++eInFace;
      int vInFace = eInFace + 2;
      if (vInFace >= fv.size()) vInFace -= fv.size();
      p.AddWithWeight(src[fv[vInFace]], double(0.125f));
    }
    out.positions[static_cast<size_t>(nv) + e] = p.p;
  }
#pragma omp parallel for schedule(static) if(nv >= detail::kMinParallel)
  for (int v = 0; v < nv; ++v) {
    const Far::ConstIndexArray ve = level.GetVertexEdges(v);
    const int valence = level.GetVertexFaces(v).size();
    double eWeight = double(0.0625f), vWeight = double(0.625f);
    if (valence != 6) {  // literally assignSmoothMaskForVertex
      const double dValence = double(valence);
      const double invValence = 1.0f / dValence;
      const double cosTheta = std::cos(M_PI * 2.0f * invValence);
      const double beta = 0.25f * cosTheta + 0.375f;
      eWeight = double((0.625f - (beta * beta)) * invValence);
      vWeight = double(1.0f - (eWeight * dValence));
    }
    Point p;
    p.Clear();
    for (int i = 0; i < ve.size(); ++i) {
      const Far::ConstIndexArray ev = level.GetEdgeVertices(ve[i]);
      p.AddWithWeight(src[ev[0] == v ? ev[1] : ev[0]], eWeight);
    }
    p.AddWithWeight(src[v], vWeight);
    out.positions[v] = p.p;
  }
  out.triangles.resize(4 * static_cast<size_t>(nf));
#pragma omp parallel for schedule(static) if(nf >= detail::kMinParallel)
  for (int f = 0; f < nf; ++f) {
    const Far::ConstIndexArray fv = level.GetFaceVertices(f), fe = level.GetFaceEdges(f);
    const int c0 = fv[0], c1 = fv[1], c2 = fv[2], e0 = nv + fe[0], e1 = nv + fe[1], e2 = nv + fe[2];
    out.triangles[4 * size_t(f) + 0] = {c0, e0, e2};
    out.triangles[4 * size_t(f) + 1] = {e0, c1, e1};
    out.triangles[4 * size_t(f) + 2] = {e2, e1, c2};
    out.triangles[4 * size_t(f) + 3] = {e1, e2, e0};
  }
  return out;
}

// OpenSubdiv's refiner over the control topology (SCHEME_LOOP, boundary
// VTX_BOUNDARY_EDGE_AND_CORNER).
std::unique_ptr<Far::TopologyRefiner> makeRefiner(const RefinedMesh& control) {
  silenceOpenSubdiv();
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
  return refiner;
}

// OpenSubdiv's uniform refinement to `levels` (full topology in the last level if
// asked), positions interpolated level by level (two buffers).
std::vector<Point> refineWithOpenSubdiv(Far::TopologyRefiner& refiner, const RefinedMesh& control, int levels,
                                        bool fullTopologyInLastLevel) {
  std::vector<Point> src(control.positions.size()), dst;
  for (size_t i = 0; i < src.size(); ++i) src[i].p = control.positions[i];
  if (levels == 0) return src;
  Far::TopologyRefiner::UniformOptions options(levels);
  options.fullTopologyInLastLevel = fullTopologyInLastLevel;
  refiner.RefineUniform(options);
  Far::PrimvarRefinerReal<double> primvar(refiner);
  for (int l = 1; l <= levels; ++l) {
    dst.assign(refiner.GetLevel(l).GetNumVertices(), Point{Vec3::Zero()});
    Point* s = src.data();
    Point* d = dst.data();
    primvar.Interpolate(l, s, d);
    std::swap(src, dst);
  }
  return src;
}

RefinedMesh refineControl(const RefinedMesh& control, int levels, bool openSubdivOnly) {
  if (levels < 0) throw Error(Error::Kind::Usage, "", "Loop subdivision levels must be >= 0");
  if (control.triangles.empty()) throw Error(Error::Kind::Runtime, "", "Loop subdivision: no non-degenerate faces");
  if (levels == 0) return control;
  if (loopVertexCount(control, levels) > kMaxRefinedVertices)
    throw Error(Error::Kind::Usage, "", "Loop subdivision: " + std::to_string(levels) + " levels would exceed " +
                                            std::to_string(kMaxRefinedVertices) + " vertices");
  // The last level (3/4 of the work) by hand when only smooth masks apply there. A base
  // level with a boundary, a non-manifold edge or vertex keeps it at every level, so such
  // a mesh goes to OpenSubdiv at once, with the same refiner (both ways give the same
  // mesh, bit for bit; this only saves refining it twice).
  std::unique_ptr<Far::TopologyRefiner> refiner = makeRefiner(control);
  if (!openSubdivOnly && smoothClosed(refiner->GetLevel(0))) {
    const std::vector<Point> src = refineWithOpenSubdiv(*refiner, control, levels - 1, true);
    const Far::TopologyLevel& parent = refiner->GetLevel(levels - 1);
    if (smoothClosed(parent)) return loopStepSmooth(parent, src);
    refiner = makeRefiner(control);
  }
  std::vector<Point> src = refineWithOpenSubdiv(*refiner, control, levels, false);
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

RefinedMesh loopRefine(const TriangleSoup& soup, int levels) {
  if (levels < 0) throw Error(Error::Kind::Usage, "", "Loop subdivision levels must be >= 0");
  return refineControl(loopControlMesh(soup), levels, false);
}

RefinedMesh detail::loopRefineControl(const RefinedMesh& control, int levels, bool openSubdivOnly) {
  return refineControl(control, levels, openSubdivOnly);
}

}  // namespace hatch
