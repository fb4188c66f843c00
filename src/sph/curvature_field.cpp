// Baseline direction field from the mesh (what the paper argues against): the
// direction of maximum principal curvature, estimated per vertex on the welded mesh
// with Rusinkiewicz 2004, "Estimating curvatures and their derivatives on triangle
// meshes" (the trimesh2 estimator: a least-squares second fundamental form per face
// from the normal differences along its edges, rotated into each corner's frame and
// averaged with a third of the face area as weight), then interpolated at each
// particle from its triangle's corners with the corner directions sign-aligned.
//
// Needs a manifold, consistently oriented mesh: on non-manifold input (fins,
// flipped faces) vertex normals partly cancel and the directions there are poor; where
// a vertex normal vanishes the field is zero.

#include <cmath>

#include <Eigen/Dense>

#include "hatch/core/error.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/mesh/weld.h"
#include "hatch/sph/solver.h"

namespace hatch {

namespace {

struct VertexFrame {
  Vec3 n = Vec3::Zero(), u = Vec3::Zero(), v = Vec3::Zero();
  double ku = 0, kuv = 0, kv = 0, weight = 0;  // second fundamental form in (u, v)
};

Vec3 anyPerpendicular(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  return (a - a.dot(n) * n).normalized();
}

// trimesh2 rotate_coord_sys: turn the frame (u, v) so that its normal becomes `nn`.
void rotateFrame(const Vec3& u, const Vec3& v, const Vec3& nn, Vec3& ru, Vec3& rv) {
  const Vec3 n = u.cross(v);
  const double ndot = n.dot(nn);
  if (ndot <= -1.0) { ru = -u; rv = -v; return; }
  const Vec3 perp = nn - ndot * n, dperp = (n + nn) / (1.0 + ndot);
  ru = u - dperp * perp.dot(u);
  rv = v - dperp * perp.dot(v);
}

std::vector<VertexFrame> vertexFrames(const TriangleSoup& mesh) {
  std::vector<VertexFrame> f(mesh.positions.size());
  for (const Tri& t : mesh.triangles) {  // area-weighted normals (|cross| = 2 area)
    const Vec3 c = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (int k = 0; k < 3; ++k) f[t[k]].n += c;
  }
  for (VertexFrame& v : f) {
    if (v.n.norm() <= 0.0) { v.n.setZero(); continue; }
    v.n.normalize();
    v.u = anyPerpendicular(v.n);
    v.v = v.n.cross(v.u);
  }
  return f;
}

// Least-squares second fundamental form of one face in its frame (t, b), then
// accumulated into the corners' frames (Rusinkiewicz 2004, section 3).
void accumulateFace(const TriangleSoup& mesh, const Tri& t, std::vector<VertexFrame>& f) {
  const Vec3 p[3] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
  const Vec3 e[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};
  const Vec3 cross = e[2].cross(-e[1]);
  const double area = 0.5 * cross.norm();
  if (!(area > 0.0) || e[0].norm() <= 0.0) return;
  const Vec3 nf = cross.normalized(), tu = e[0].normalized(), tv = nf.cross(tu);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const Vec3 dn = f[t[(k + 2) % 3]].n - f[t[(k + 1) % 3]].n;  // along e[k]: from corner k+1 to k+2
    const double u = e[k].dot(tu), v = e[k].dot(tv), du = dn.dot(tu), dv = dn.dot(tv);
    A(0, 0) += u * u; A(0, 1) += u * v; A(1, 1) += u * u + v * v; A(1, 2) += u * v; A(2, 2) += v * v;
    rhs += Eigen::Vector3d(du * u, du * v + dv * u, dv * v);
  }
  A(1, 0) = A(0, 1); A(2, 1) = A(1, 2);
  const Eigen::Vector3d II = A.ldlt().solve(rhs);  // (e, f, g)
  if (!II.allFinite()) return;
  for (int k = 0; k < 3; ++k) {
    VertexFrame& vf = f[t[k]];
    if (vf.n.squaredNorm() == 0.0) continue;
    Vec3 ru, rv;
    rotateFrame(vf.u, vf.v, nf, ru, rv);
    const double u1 = ru.dot(tu), v1 = ru.dot(tv), u2 = rv.dot(tu), v2 = rv.dot(tv);
    const double w = area / 3.0;
    vf.ku += w * (u1 * u1 * II[0] + 2 * u1 * v1 * II[1] + v1 * v1 * II[2]);
    vf.kuv += w * (u1 * u2 * II[0] + (u1 * v2 + u2 * v1) * II[1] + v1 * v2 * II[2]);
    vf.kv += w * (u2 * u2 * II[0] + 2 * u2 * v2 * II[1] + v2 * v2 * II[2]);
    vf.weight += w;
  }
}

// Unit direction of the larger principal curvature at each vertex (zero if undefined).
std::vector<Vec3> maxCurvatureDirections(const TriangleSoup& mesh) {
  std::vector<VertexFrame> f = vertexFrames(mesh);
  for (const Tri& t : mesh.triangles) accumulateFace(mesh, t, f);
  std::vector<Vec3> dir(f.size(), Vec3::Zero());
  for (size_t i = 0; i < f.size(); ++i) {
    const VertexFrame& v = f[i];
    if (v.weight <= 0.0) continue;
    Eigen::Matrix2d k;
    k << v.ku / v.weight, v.kuv / v.weight, v.kuv / v.weight, v.kv / v.weight;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(k);  // eigenvalues ascending
    const Eigen::Vector2d d = eig.eigenvectors().col(1);
    dir[i] = (d[0] * v.u + d[1] * v.v).normalized();
  }
  return dir;
}

}  // namespace

void computeCurvatureField(ParticleSet& particles, const TriangleSoup& soup) {
  const long n = static_cast<long>(particles.size());
  if (particles.triangle.size() != particles.position.size() || particles.normal.size() != particles.position.size())
    throw Error(Error::Kind::Usage, "", "computeCurvatureField: particles need a triangle and a normal each");
  const WeldedMesh welded = weldForTopology(soup);
  const TriangleSoup& mesh = welded.mesh;
  const std::vector<Vec3> dir = maxCurvatureDirections(mesh);
  particles.velocity.assign(n, Vec3::Zero());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const int ti = particles.triangle[i];
    if (ti < 0 || ti >= static_cast<int>(mesh.triangles.size())) continue;
    const Tri& t = mesh.triangles[ti];
    Vec3 bary;
    closestPointOnTriangle(particles.position[i], mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]],
                           &bary);
    // Directions are lines: align the corners' signs with the first non-zero one.
    Vec3 ref = Vec3::Zero(), sum = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      Vec3 d = dir[t[k]];
      if (ref.squaredNorm() == 0.0) ref = d;
      if (d.dot(ref) < 0.0) d = -d;
      sum += bary[k] * d;
    }
    const Vec3& nT = particles.normal[i];
    sum -= sum.dot(nT) * nT;
    if (sum.norm() > 1e-12) particles.velocity[i] = sum.normalized();
  }
}

}  // namespace hatch
