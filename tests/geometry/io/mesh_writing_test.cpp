// writeMesh: every format read back (our readMesh; STL through OpenMesh's
// reader, which ours lacks), the columns each keeps, and failures that leave
// the final name as it was.
#include <catch2/catch.hpp>

#include <algorithm>
#include <tuple>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/mesh_file.hpp"
#include "pcflow/geometry/io/mesh_writing.hpp"

using namespace pcflow;
using pcflow::test::TempDir;

namespace {
// An octahedron whose coordinates need all 17 digits (thirds, a tenth), a
// unit normal and a colour per vertex.
struct Octahedron {
  std::vector<Vec3> vertices{{1.0 / 3, 0.1, 0}, {-1.0 / 3, 0.1, 0}, {0, 1.0 / 3 + 0.1, 0},
                             {0, -1.0 / 3 + 0.1, 0}, {0, 0.1, 2.0 / 3}, {0, 0.1, -2.0 / 3}};
  std::vector<std::array<Index, 3>> triangles{{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                              {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::vector<Vec3> normals;
  std::vector<std::uint8_t> colors;
  Octahedron() {
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      normals.push_back((vertices[v] - Vec3(0, 0.1, 0)).normalized());
      for (int c = 0; c < 3; ++c) colors.push_back(static_cast<std::uint8_t>(40 * v + 7 * c));
    }
  }
  TriangleMeshView view() const {
    return {vertices,
            triangles,
            {{"normal", 3, ColumnType::f64, normals.data(), normals.size()},
             {"color", 3, ColumnType::u8, colors.data(), vertices.size()}}};
  }
};

const ColumnData* findColumn(const TriangleMesh& mesh, const std::string& name) {
  for (const auto& column : mesh.vertexColumns)
    if (column.name == name) return &column;
  return nullptr;
}
}  // namespace

TEST_CASE("writeMesh round trips PLY, OFF and OBJ through readMesh", "[io]") {
  const Octahedron octahedron;
  TempDir dir;
  const std::vector<std::pair<MeshFormat, std::string>> formats{
      {MeshFormat::ply, "binary.ply"}, {MeshFormat::ply_ascii, "ascii.ply"}, {MeshFormat::off, "m.off"},
      {MeshFormat::obj, "m.obj"}};
  for (const auto& [format, name] : formats) {
    INFO(name);
    const CommittedFile committed = writeMesh(octahedron.view(), dir / name, format);
    CHECK(committed.size == std::filesystem::file_size(dir / name));
    const TriangleMesh read = readMesh(dir / name);
    CHECK(read.vertices == octahedron.vertices);  // exact: doubles, or 17 digits
    CHECK(read.triangles == octahedron.triangles);
    // PLY keeps every column in its type; OBJ the normals (17 digits); OFF none
    const ColumnData* normal = findColumn(read, "normal");
    const ColumnData* color = findColumn(read, "color");
    if (format == MeshFormat::off) {
      CHECK(normal == nullptr);
      CHECK(color == nullptr);
      continue;
    }
    REQUIRE(normal);
    REQUIRE(normal->values.size() == 3 * octahedron.vertices.size());
    for (std::size_t v = 0; v < octahedron.vertices.size(); ++v)
      for (int c = 0; c < 3; ++c) CHECK(normal->values.at(3 * v + c) == octahedron.normals[v][c]);
    if (format == MeshFormat::obj) {
      CHECK(color == nullptr);
    } else {
      REQUIRE(color);
      CHECK(color->type() == ColumnType::u8);
      REQUIRE(color->values.size() == octahedron.colors.size());
      for (std::size_t i = 0; i < octahedron.colors.size(); ++i) CHECK(color->values.at(i) == octahedron.colors[i]);
    }
  }
}

TEST_CASE("writeMesh writes binary STL: float positions, the same triangles", "[io]") {
  const Octahedron octahedron;
  TempDir dir;
  writeMesh(octahedron.view(), dir / "m.stl", MeshFormat::stl);
  OpenMesh::TriMesh_ArrayKernelT<> read;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Binary;
  REQUIRE(OpenMesh::IO::read_mesh(read, (dir / "m.stl").string(), options));
  REQUIRE(read.n_vertices() == octahedron.vertices.size());
  REQUIRE(read.n_faces() == octahedron.triangles.size());
  // OpenMesh's reader welds the corners and may start a face at another
  // corner: compare each face as its corners, rotated to start at the least
  auto canonical = [](std::array<Vec3, 3> corners) {
    auto less = [](const Vec3& a, const Vec3& b) { return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z()); };
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end(), less), corners.end());
    return std::tuple(corners[0].x(), corners[0].y(), corners[0].z(), corners[1].x(), corners[1].y(), corners[1].z(),
                      corners[2].x(), corners[2].y(), corners[2].z());
  };
  std::vector<decltype(canonical({}))> got, want;
  for (const auto face : read.faces()) {
    std::array<Vec3, 3> corners;
    std::size_t c = 0;
    for (const auto vertex : face.vertices()) {
      REQUIRE(c < 3);
      const auto point = read.point(vertex);
      corners[c++] = Vec3(point[0], point[1], point[2]);
    }
    got.push_back(canonical(corners));
  }
  for (const auto& t : octahedron.triangles) {
    std::array<Vec3, 3> corners;
    for (int c = 0; c < 3; ++c) corners[c] = octahedron.vertices[t[c]].cast<float>().cast<double>();
    want.push_back(canonical(corners));
  }
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  CHECK(got == want);  // the same triangles, wound alike, at float precision
}

TEST_CASE("writeMesh errors leave no file, and the old file untouched", "[io]") {
  const Octahedron octahedron;
  TempDir dir;
  const auto missing = pcflow::test::formatErrorOf([&] { writeMesh(octahedron.view(), dir / "no" / "m.ply"); });
  CHECK_THAT(missing.what(), Catch::Contains("cannot write"));
  CHECK(dir.entries().empty());

  pcflow::test::writeFile(dir / "m.ply", "old");
  std::vector<std::array<Index, 3>> bad = octahedron.triangles;
  bad.push_back({0, 1, 9});
  TriangleMeshView view = octahedron.view();
  view.triangles = bad;
  const auto error = pcflow::test::formatErrorOf([&] { writeMesh(view, dir / "m.ply"); });
  CHECK_THAT(error.what(), Catch::Contains("cannot write") && Catch::Contains("vertex 9"));
  bad.back() = {0, 2, 4};  // the first triangle again: a third face on its edges, which STL cannot hold
  pcflow::test::writeFile(dir / "m.stl", "old");
  const auto nonManifold = pcflow::test::formatErrorOf([&] { writeMesh(view, dir / "m.stl", MeshFormat::stl); });
  CHECK_THAT(nonManifold.what(), Catch::Contains("non-manifold"));
  CHECK(pcflow::test::readFile(dir / "m.stl") == "old");
  auto entries = dir.entries();
  std::sort(entries.begin(), entries.end());
  CHECK(entries == std::vector<std::string>{"m.ply", "m.stl"});
  CHECK(pcflow::test::readFile(dir / "m.ply") == "old");
}
