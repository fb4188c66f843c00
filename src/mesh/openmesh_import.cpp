// OpenMesh import into a plain polygon soup.
//
// OpenMesh's own TriMesh importer re-adds a face on a complex edge or vertex with
// fresh vertices, and `add_face` on the mesh loses it (../shared/DEPENDENCIES.md):
// this importer implements BaseImporter directly and only records what the
// reader hands over, vertex positions and faces as lists of the file's indices,
// so no face is lost or detached.

#include <sstream>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "hatch/core/error.h"
#include "scan.h"

namespace hatch::detail {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;
using OpenMesh::Vec3uc;
using OpenMesh::Vec4f;
using OpenMesh::Vec4uc;
using Status = OpenMesh::Attributes::StatusInfo;

class SoupImporter final : public OpenMesh::IO::BaseImporter {
 public:
  explicit SoupImporter(RawMesh& out) : out_(out) {}

  VertexHandle add_vertex(const Vec3f& p) override { return addVertex(Vec3(p[0], p[1], p[2])); }
  VertexHandle add_vertex(const Vec3d& p) override { return addVertex(Vec3(p[0], p[1], p[2])); }
  VertexHandle add_vertex() override { return addVertex(Vec3::Zero()); }
  void set_point(VertexHandle v, const Vec3f& p) override {
    if (v.idx() >= 0 && static_cast<size_t>(v.idx()) < out_.positions.size())
      out_.positions[v.idx()] = Vec3(p[0], p[1], p[2]);
  }
  FaceHandle add_face(const VHandles& vs) override {
    std::vector<int> face;
    face.reserve(vs.size());
    for (VertexHandle v : vs) face.push_back(v.idx());
    out_.faces.push_back(std::move(face));
    return FaceHandle(static_cast<int>(out_.faces.size()) - 1);
  }
  size_t n_vertices() const override { return out_.positions.size(); }
  size_t n_faces() const override { return out_.faces.size(); }
  size_t n_edges() const override { return 0; }

  // Everything else (normals, colours, texture coordinates, halfedges, status) is not kept.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const Status&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const Status&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const Status&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const Status&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  VertexHandle addVertex(const Vec3& p) {
    out_.positions.push_back(p);
    return VertexHandle(static_cast<int>(out_.positions.size()) - 1);
  }
  RawMesh& out_;
};

const char* extensionOf(MeshFormat format) {
  switch (format) {
    case MeshFormat::Obj: return "obj";
    case MeshFormat::Ply: return "ply";
    case MeshFormat::Stl: return "stl";
    case MeshFormat::Off: return "off";
  }
  return "";
}

}  // namespace

RawMesh readWithOpenMesh(const std::string& path, const std::string& bytes, MeshFormat format, bool binary) {
  // OpenMesh's streams are process-wide; disabling them is idempotent.
  omerr().disable();
  omlog().disable();
  omout().disable();
  RawMesh mesh;
  SoupImporter importer(mesh);
  OpenMesh::IO::Options options;
  if (binary && format == MeshFormat::Stl) options += OpenMesh::IO::Options::Binary;
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  if (!OpenMesh::IO::IOManager().read(in, extensionOf(format), importer, options))
    throw Error(Error::Kind::Input, path,
                std::string("OpenMesh's ") + extensionOf(format) + " reader rejected the file");
  return mesh;
}

}  // namespace hatch::detail
