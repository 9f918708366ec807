// writeMesh: every format read back (our readMesh; STL through OpenMesh's
// reader, which ours lacks), the columns each keeps, and failures that leave
// the final name as it was.
#include <catch2/catch.hpp>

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
    const ColumnData* normal = findColumn(read, "normal");
    REQUIRE(normal);
    REQUIRE(normal->values.size() == 3 * octahedron.vertices.size());
    for (std::size_t v = 0; v < octahedron.vertices.size(); ++v)
      for (int c = 0; c < 3; ++c)
        CHECK(normal->values.at(3 * v + c) ==
              Approx(octahedron.normals[v][c]).margin(std::numeric_limits<float>::epsilon()));
    const ColumnData* color = findColumn(read, "color");
    if (format == MeshFormat::obj) {
      CHECK(color == nullptr);  // OBJ keeps no colours
    } else {
      REQUIRE(color);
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
  std::size_t f = 0;
  for (const auto face : read.faces()) {
    INFO("face " << f);
    std::vector<Vec3> corners;
    for (const auto vertex : face.vertices()) {
      const auto point = read.point(vertex);
      corners.emplace_back(point[0], point[1], point[2]);
    }
    REQUIRE(corners.size() == 3);
    for (int c = 0; c < 3; ++c) {
      const Vec3 expected = octahedron.vertices[octahedron.triangles[f][c]].cast<float>().cast<double>();
      CHECK(corners[c] == expected);
    }
    ++f;
  }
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
  bad.back() = {0, 2, 4};  // the first triangle again: a third face on its edges
  const auto nonManifold = pcflow::test::formatErrorOf([&] { writeMesh(view, dir / "m.ply"); });
  CHECK_THAT(nonManifold.what(), Catch::Contains("non-manifold"));
  CHECK(dir.entries() == std::vector<std::string>{"m.ply"});
  CHECK(pcflow::test::readFile(dir / "m.ply") == "old");
}
