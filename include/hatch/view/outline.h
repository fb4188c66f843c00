#pragma once
// The outline layer: visible contour (silhouette) and boundary edges of the welded
// mesh, with hidden parts removed against the depth buffer.
//
// Steps: weld the soup (mesh/weld.h, tolerance 1e-6 of the bounding-box diagonal;
// degenerate and duplicate triangles are ignored), map every edge to its incident
// triangles, and pick
//   * the smooth contour (smoothContours, default; src/view/smooth_contour.h): the zero
//     set of n . (p - eye) with vertex normals interpolated inside the faces (Hertzmann &
//     Zorin 2000), one segment per triangle, on the smooth part of the mesh (edges shared
//     by two consistently wound triangles whose normals are less than 60 degrees apart);
//   * contour edges, on every other edge shared by two triangles (all of them without
//     smoothContours): two incident triangles that lie on the same side of the plane
//     through the edge and the eye (orthographic: the plane through the edge along the
//     viewing axis). For a consistently wound pair this is exactly "one front-, one
//     back-facing" (sign of dot(normal, eye - centroid)); as it uses each triangle's
//     own position relative to the shared edge, it needs no consistent winding, so
//     soups with flipped faces get their true silhouette and not every edge. An
//     edge-on triangle counts as back-facing (taking the second triangle with the
//     winding consistent with the first), so silhouettes of axis-aligned views stay closed;
//   * boundary edges (one incident triangle) and non-manifold edges (3 or more);
//   * creases: edges shared by two triangles whose dihedral angle (between the normals,
//     made consistent across the edge) exceeds creaseAngleDeg (180: none), where visible.
// Each picked edge and contour segment is sampled every `sampleStep` drawing units on the
// page; a sample is visible when one of the (up to) 2x2 depth-buffer pixels around its
// projection is background, belongs to a triangle incident to the edge (for a contour
// segment: within two rings of its triangle, the surface that hides an interpolated
// contour from itself where it runs on back faces), or is not nearer than the
// sample minus the tolerance (depthTolerance plus a slope allowance of 1.5 pixels of
// the edge's own depth change, capped at 2% of the diagonal); samples off the page or
// (perspective) nearer than the near plane are not visible, so the layer is clipped to
// the page. Visibility changes are located by bisection. Visible pieces are chained into
// polylines through welded vertices and through the points where the smooth contour
// crosses an edge: where two pieces meet they always join; where three or more meet, the
// straightest pairs join (turning by less than 60 degrees).
// Output: drawing coordinates; empty soup -> empty layer. Deterministic for any
// thread count.

#include <memory>
#include <optional>

#include "hatch/draw/drawing.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {

struct OutlineParams {
  double width = 0.5;          // pen width, drawing units... set by the CLI from the page
  double sampleStep = 0.5;     // visibility test every this many drawing units along an edge
  std::optional<double> depthTolerance;  // model units, > 0; none: 1e-3 of the bounding-box diagonal
  bool smoothContours = true;  // contours inside the faces from vertex normals (Hertzmann & Zorin 2000);
                               // false: every contour along mesh edges
  double creaseAngleDeg = 60;  // degrees between the two face normals above which an edge is drawn as a
                               // crease (CAD features); 180: no creases. 60 is also where the smooth
                               // contour stops averaging normals, so it ends on the drawn creases
                               // (README, "Creases")
};

// The steps above that do not depend on the view (weld, edge map, smooth parts, vertex
// normals, triangle rings), done once per model and shared by its views (render.h's
// PreparedModel). Keeps a welded copy of the soup. Read-only once built: views may use
// it from several threads.
class OutlineTopology {
 public:
  explicit OutlineTopology(const TriangleSoup& soup);
  ~OutlineTopology();
  OutlineTopology(OutlineTopology&&) noexcept;
  OutlineTopology& operator=(OutlineTopology&&) noexcept;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The smooth contour and the contour edges of the welded mesh, plus boundary edges
// (and non-manifold edges), clipped to their visible parts.
// `depth` must have been built from the same soup and camera (triangle indices are
// the soup's). Throws Error(Usage) on a non-positive sampleStep or depthTolerance, or a crease
// angle outside [0, 180].
Layer drawOutline(const TriangleSoup& soup, const Camera& camera, const DepthBuffer& depth,
                  const OutlineParams& params);
// The same from the soup's topology, built once (`depth` from the same soup).
Layer drawOutline(const OutlineTopology& topology, const Camera& camera, const DepthBuffer& depth,
                  const OutlineParams& params);

}  // namespace hatch
