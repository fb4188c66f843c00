// Every bad input gives Error(Input) naming the file, the cause and, where known,
// the line (text formats) or byte offset (binary formats).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "hatch/core/error.h"
#include "hatch/mesh/load.h"
#include "mesh_files.h"
#include "support/mesh_suite.h"

namespace hatch::test {
namespace {

namespace fs = std::filesystem;

constexpr long kAnyLine = -1;
constexpr std::int64_t kAnyOffset = -2;

// Loads `path` and checks the Error: kind Input, the file named, `cause` in the message.
void expectInputError(const std::string& path, const std::string& cause, long line = 0, std::int64_t offset = -1) {
  try {
    loadMesh(path);
    ADD_FAILURE() << path << ": loaded, expected an error containing '" << cause << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Input) << e.what();
    EXPECT_EQ(e.file(), path);
    const std::string what = e.what();
    EXPECT_NE(what.find(fs::path(path).filename().string()), std::string::npos) << what;
    EXPECT_NE(what.find(cause), std::string::npos) << "expected '" << cause << "' in: " << what;
    if (line != kAnyLine) {
      EXPECT_EQ(e.line(), line) << what;
    }
    if (offset != kAnyOffset) {
      EXPECT_EQ(e.offset(), offset) << what;
    }
  }
}

class LoadErrors : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& bytes) {
    std::string path = (fs::path(dir_) / name).string();
    writeText(path, bytes);
    return path;
  }
  std::string dir_ = tempDir("mesh-errors");
  TriangleSoup sphere_ = icosphere(1);  // 42 vertices, 80 faces
};

TEST_F(LoadErrors, FileMissingDirectoryUnreadable) {
  expectInputError(dir_ + "/nothing.obj", "file not found");
  fs::create_directories(dir_ + "/folder.obj");
  expectInputError(dir_ + "/folder.obj", "is a directory");
  fs::create_directories(dir_ + "/folder");
  expectInputError(dir_ + "/folder", "is a directory");
  expectInputError("/dev/null", "not a regular file");
  const std::string locked = write("locked.obj", objText(sphere_.positions, polygonsOf(sphere_)));
  fs::permissions(locked, fs::perms::none);
  if (access(locked.c_str(), R_OK) == 0) GTEST_SKIP() << "running with permission to read anything (root)";
  expectInputError(locked, "cannot be read (Permission denied)");
}

TEST_F(LoadErrors, UnknownFormat) {
  expectInputError(write("model.xyz", "v 0 0 0\n"), "unknown format '.xyz'");
  expectInputError(write("model", "v 0 0 0\n"), "unknown format (no file extension");
  // Content that does not match the extension.
  expectInputError(write("obj_text.ply", objText(sphere_.positions, polygonsOf(sphere_))), "not a PLY file", 1);
  expectInputError(write("obj_text.off", objText(sphere_.positions, polygonsOf(sphere_))), "not an OFF file", 1);
  expectInputError(write("binary.obj", stlBinaryBytes(sphere_)), "not a text OBJ file", 0,
                   81);  // byte 80 is the count, 80 = 'P'
  expectInputError(write("text.stl", "hello, this is not a mesh\n"), "truncated binary STL", 0, kAnyOffset);
  expectInputError(write("empty.obj", ""), "empty file");
  expectInputError(write("four.off", "4OFF\n1 1 0\n0 0 0 0\n1 0\n"), "unsupported OFF variant", 1);
}

TEST_F(LoadErrors, ObjParseErrorsNameTheLine) {
  expectInputError(write("nan_word.obj", "v 0 0 0\nv 1 0 0\nv 0 abc 0\nf 1 2 3\n"), "vertex 2: 'abc' is not a number",
                   3);
  expectInputError(write("short.obj", "v 0 0 0\nv 1 0\nf 1 2 3\n"), "vertex 1: expected 3 coordinates, found 2", 2);
  expectInputError(write("badref.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x3\n"),
                   "face 0: 'x3' is not a vertex reference", 4);
  expectInputError(write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "vertex index 0", 4);
}

TEST_F(LoadErrors, NonFiniteCoordinatesNameTheVertex) {
  expectInputError(write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n"), "vertex 2 has a NaN coordinate (nan)",
                   3);
  expectInputError(write("inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n"),
                   "vertex 1 has an infinite coordinate", 4);
  expectInputError(write("huge.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                         "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 1e300\n0 1 0\n3 0 1 2\n"),
                   "vertex 1 has an out-of-float-range coordinate (1e300)", 11);
  expectInputError(write("nan.stl",
                         "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex NaN 0 0\nvertex 0 1 0\n"
                         "endloop\nendfacet\nendsolid s\n"),
                   "vertex 1 has a NaN coordinate (NaN)", 5);
  // Binary: the byte offset of the coordinate.
  std::vector<Vec3> v = sphere_.positions;
  v[5].y() = std::numeric_limits<double>::quiet_NaN();
  const std::string ply = plyBinaryBytes(v, polygonsOf(sphere_));
  const std::int64_t header = static_cast<std::int64_t>(ply.find("end_header\n") + 11);
  expectInputError(write("nan_bin.ply", ply), "vertex 5 has a NaN coordinate", 0, header + 5 * 24 + 8);
  TriangleSoup s = toSoup(sphere_);  // unshared corners
  s.positions[s.triangles[7][2]].z() = std::numeric_limits<double>::infinity();
  expectInputError(write("inf_bin.stl", stlBinaryBytes(s)), "triangle 7 has an infinite coordinate", 0,
                   84 + 7 * 50 + 12 + 2 * 12 + 8);
}

TEST_F(LoadErrors, FaceIndexOutOfRange) {
  const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expectInputError(write("range.obj", v3 + "f 1 2 3\nf 1 2 9\n"), "face 1: vertex index 9 out of range (3 vertices)",
                   5);
  expectInputError(write("range_rel.obj", v3 + "f -1 -2 -4\n"), "face 0: vertex index -4 out of range (3 vertices)", 4);
  // A forward reference to a vertex defined later is valid OBJ.
  EXPECT_EQ(loadMesh(write("forward.obj", "v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n")).triangles.size(), 1u);
  expectInputError(write("range.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n"),
                   "face 1: vertex index 3 out of range (3 vertices)", 7);
  expectInputError(write("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), "vertex index -1 out of range",
                   6);
  Polygons f = polygonsOf(sphere_);
  f[10][1] = 42;
  expectInputError(write("range_ascii.ply", plyAsciiText(sphere_.positions, f)),
                   "face 10: vertex index 42 out of range (42 vertices)", 10 + 42 + 11);
  const std::string bin = plyBinaryBytes(sphere_.positions, f);
  const std::int64_t faces = static_cast<std::int64_t>(bin.find("end_header\n") + 11 + 42 * 24);
  expectInputError(write("range_bin.ply", bin), "face 10: vertex index 42 out of range", 0, faces + 10 * 13 + 1 + 4);
}

TEST_F(LoadErrors, CountsAndTruncation) {
  // OFF header counts against the contents.
  expectInputError(write("few_vertices.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n"),
                   "the header declares 4 vertices, the file ends after 3", 6);
  expectInputError(write("few_faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                   "the header declares 2 faces, the file ends after 1", 7);
  expectInputError(write("short_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"),
                   "face 0 declares 4 vertices but lists 3", 6);
  expectInputError(write("counts.off", "OFF\nthree 1 0\n"), "expected the counts", 2);
  expectInputError(write("many_vertices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n"),
                   "more records than the header declares (3 vertices, 1 faces)", 7);
  expectInputError(write("many.ply", plyAsciiText(sphere_.positions, polygonsOf(sphere_)) + "3 0 1 2\n"),
                   "more records than the header declares", 10 + 42 + 80 + 1);
  // Truncated binary PLY and STL: the offset is where the file ends.
  const std::string ply = plyBinaryBytes(sphere_.positions, polygonsOf(sphere_));
  const std::string cut = ply.substr(0, ply.size() - 7);
  expectInputError(write("cut.ply", cut), "truncated binary PLY: the file ends inside face 79", 0,
                   static_cast<std::int64_t>(cut.size()));
  const std::string cutHeader = ply.substr(0, ply.find("end_header\n") + 11 + 100);
  expectInputError(write("cut_early.ply", cutHeader), "truncated binary PLY", 0,
                   static_cast<std::int64_t>(cutHeader.size()));
  const std::string stl = stlBinaryBytes(sphere_);
  expectInputError(write("cut.stl", stl.substr(0, stl.size() - 20)),
                   "truncated binary STL: the header declares 80 triangles (4084 bytes), the file has 4064 bytes", 0,
                   4064);
  expectInputError(write("tiny.stl", stlBinaryBytes(sphere_, "binary").substr(0, 50)), "less than the 84-byte header",
                   0, 50);
  // Truncated ASCII STL and PLY: the line.
  expectInputError(write("cut_ascii.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"),
                   "facet 0: expected 'vertex x y z'", 6);
  const std::string asciiPly = plyAsciiText(sphere_.positions, polygonsOf(sphere_));
  expectInputError(write("cut_ascii.ply", asciiPly.substr(0, asciiPly.rfind("3 ", asciiPly.size() - 2))),
                   "the header declares 80 face records, the file ends after 79", 10 + 42 + 80);
  expectInputError(write("noheader.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "no end_header", kAnyLine);
}

TEST_F(LoadErrors, NoFaces) {
  expectInputError(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
  expectInputError(write("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces");
  expectInputError(write("points.ply", plyAsciiText(sphere_.positions, {})), "no faces");
  TriangleSoup none;
  expectInputError(write("none.stl", stlBinaryBytes(none)), "no faces");
  expectInputError(write("none_ascii.stl", "solid empty\nendsolid empty\n"), "no faces");
  expectInputError(write("all_degenerate.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n"),
                   "no faces (all 2 faces are degenerate or duplicates)");
}

}  // namespace
}  // namespace hatch::test
