// Faces from PLY, OFF and OBJ, and readMesh's triangles.
#include <catch2/catch.hpp>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/mesh_file.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "support/data.hpp"

using namespace pcflow;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {
// A unit square as one quad plus a triangle on top: 5 vertices.
const char* kPlyAscii = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 2 0\n4 0 1 2 3\n3 3 2 4\n";
}  // namespace

TEST_CASE("readPoints keeps the faces of PLY, OFF and OBJ files", "[io]") {
  TempDir dir;
  writeFile(dir / "m.ply", kPlyAscii);
  writeFile(dir / "m.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 2 0\n4 0 1 2 3\n3 3 2 4\n");
  writeFile(dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 2 0\nf 1/1 2/2 3/3 4/4\nf -2 -3 -1\n");
  for (const char* name : {"m.ply", "m.off", "m.obj"}) {
    INFO(name);
    const PointTable table = readPoints(dir / name);
    CHECK(table.positions.size() == 5);
    REQUIRE(table.faceCount() == 2);
    CHECK(table.faceOffsets == std::vector<std::size_t>{0, 4, 7});
    CHECK(table.faceIndices == std::vector<Index>{0, 1, 2, 3, 3, 2, 4});
    // readMesh fans the quad into two triangles
    const TriangleMesh mesh = readMesh(dir / name);
    CHECK(mesh.triangles == std::vector<std::array<Index, 3>>{{0, 1, 2}, {0, 2, 3}, {3, 2, 4}});
    CHECK(readPoints(dir / name).faceCount() > 0);
  }
}

TEST_CASE("faces referring to missing vertices are dropped with a warning, and clouds have no faces", "[io]") {
  TempDir dir;
  std::string bad = kPlyAscii;
  bad.replace(bad.find("3 3 2 4"), 7, "3 3 2 9");
  writeFile(dir / "bad.ply", bad);
  const PointTable table = readPoints(dir / "bad.ply");
  CHECK(table.faceCount() == 1);
  REQUIRE(table.warnings.size() == 1);
  CHECK_THAT(table.warnings[0], Catch::Contains("dropped 1 face"));
  writeFile(dir / "cloud.xyz", "0 0 0\n1 0 0\n");
  CHECK(readPoints(dir / "cloud.xyz").faceCount() == 0);
  CHECK_THROWS_WITH(readMesh(dir / "cloud.xyz"), Catch::Contains("holds no faces"));
}

TEST_CASE("dropping invalid points renumbers faces and drops the faces that touched them", "[io]") {
  TempDir dir;
  std::string text = kPlyAscii;
  text.replace(text.find("1 0 0\n"), 6, "nan 0 0\n");
  writeFile(dir / "nan.ply", text);
  const PointTable table = readPoints(dir / "nan.ply", {.dropInvalid = true});
  CHECK(table.positions.size() == 4);
  REQUIRE(table.faceCount() == 1);  // the quad touched vertex 1
  CHECK(table.faceIndices == std::vector<Index>{2, 1, 3});
}

TEST_CASE("the shared meshes read with their README vertex and face counts", "[io]") {
  PCFLOW_REQUIRE_DATA(data);
  CHECK(readMesh(data / "bun_zipper_res3.ply").triangles.size() == 3851);
  CHECK(readMesh(data / "bun_zipper_res4.ply").vertices.size() == 453);
  const TriangleMesh fandisk = readMesh(data / "fandisk.off");
  CHECK(fandisk.vertices.size() == 6475);
  CHECK(fandisk.triangles.size() == 12946);
  CHECK(readPoints(data / "bun000.ply").faceCount() == 0);  // range_grid is not a face element
}
