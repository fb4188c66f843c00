#pragma once
// Basic value types shared by every stage. One scalar type: double.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), unitOrthogonal()

namespace hatch {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat4 = Eigen::Matrix4d;
using Tri = std::array<int, 3>;

// A triangle soup: the only mesh representation that crosses stage boundaries.
// Positions are in model coordinates, exactly as in the input file.
// Triangles index into `positions`; nothing is assumed about connectivity:
// vertices may be unwelded, edges may be shared by 3+ triangles, winding may be
// inconsistent. Stages that need connectivity build it themselves (mesh/weld.h).
struct TriangleSoup {
  std::vector<Vec3> positions;
  std::vector<Tri> triangles;
};

// Axis-aligned bounding box of the vertices referenced by triangles.
struct Bounds {
  Vec3 lo = Vec3::Constant(0.0);
  Vec3 hi = Vec3::Constant(0.0);
  Vec3 center() const { return 0.5 * (lo + hi); }
  double diagonal() const { return (hi - lo).norm(); }
};

}  // namespace hatch
