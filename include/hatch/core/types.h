#pragma once
// Basic value types shared by every stage. One scalar type: double.

#include <array>
#include <string>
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
struct MeshPart {
  std::string name;            // OBJ material or group name, or the face colour as "#rrggbb"
  bool hasColor = false;       // the file gives the part a colour (OBJ material Kd, PLY face colour)
  Vec3 color = Vec3::Zero();   // RGB in [0, 1]
};

struct TriangleSoup {
  std::vector<Vec3> positions;
  std::vector<Tri> triangles;
  // Optional (mesh/load.h, LoadParams::partsBy): each triangle's part, an index into
  // `parts`. Empty unless asked for; stages that make new soups do not carry them.
  std::vector<int> triangleParts;
  std::vector<MeshPart> parts;
};

// Axis-aligned bounding box of the vertices referenced by triangles.
struct Bounds {
  Vec3 lo = Vec3::Constant(0.0);
  Vec3 hi = Vec3::Constant(0.0);
  Vec3 center() const { return 0.5 * (lo + hi); }
  double diagonal() const { return (hi - lo).norm(); }
};

}  // namespace hatch
