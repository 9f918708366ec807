// ReadMesh: faces, vertex columns and their load-time probe, and
// Mesh::fromArrays keeping non-manifold faces on copies.
#include <catch2/catch.hpp>

#include "graph/graph_test_nodes.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "support/data.hpp"
#include "support/files.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

TEST_CASE("Mesh::fromArrays keeps a flipped triangle on copies of its vertices", "[nodes]") {
  // two triangles sharing edge 1-2 with the same orientation along it: not a
  // manifold half-edge mesh
  const std::vector<Vec3> vertices{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<std::array<Index, 3>> triangles{{0, 1, 2}, {1, 2, 3}};
  CHECK_THROWS_WITH(Mesh::fromArrays(vertices, triangles), Catch::Contains("non-manifold"));
  std::size_t duplicated = 0;
  const Mesh mesh =
      Mesh::fromArrays(vertices, triangles, {.nonManifold = Mesh::NonManifold::duplicateVertices}, &duplicated);
  CHECK(duplicated == 1);
  CHECK(mesh.faceCount() == 2);
  CHECK(mesh.vertexCount() == 7);
  CHECK(std::vector<std::int32_t>(mesh.origin().begin(), mesh.origin().end()) ==
        std::vector<std::int32_t>{0, 1, 2, 3, 1, 2, 3});
}

TEST_CASE("ReadMesh reads the shared meshes, keeping every face", "[nodes]") {
  PCFLOW_REQUIRE_DATA(data);
  const auto result = test::runPipeline("pcflow: 1\nnodes:\n  bunny: { type: ReadMesh, params: { path: " +
                                        (data / "bun_zipper_res3.ply").string() + " } }\n  fandisk: { type: ReadMesh, params: { path: " +
                                        (data / "fandisk.off").string() + " } }\n");
  const Mesh& bunny = result.output("bunny").as<Mesh>();
  CHECK(bunny.faceCount() == 3851);
  CHECK(bunny.origin().size() == bunny.vertexCount());
  CHECK_THAT(result.record("bunny").warnings.at(0), Catch::Contains("kept on copies of their vertices"));
  const Mesh& fandisk = result.output("fandisk").as<Mesh>();
  CHECK(fandisk.vertexCount() == 6475);
  CHECK(fandisk.faceCount() == 12946);
  CHECK(fandisk.boundaryLoopCount() == 0);  // a closed CAD part
}

namespace {
// Two triangles sharing edge 1-2 with the same orientation along it (the
// second is kept on copies), each vertex with a float normal, a uchar colour
// and a float quality.
const char* kFlippedPly =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "property float nx\nproperty float ny\nproperty float nz\nproperty uchar red\nproperty uchar green\n"
    "property uchar blue\nproperty float quality\nelement face 2\nproperty list uchar int vertex_indices\n"
    "end_header\n"
    "0 0 0 0 0 1 10 11 12 0.5\n1 0 0 0 0 1 20 21 22 1.5\n0 1 0 0 0 -1 30 31 32 2.5\n1 1 0 0 0 -1 40 41 42 3.5\n"
    "3 0 1 2\n3 1 2 3\n";
}  // namespace

TEST_CASE("ReadMesh keeps the file's vertex properties as vertex columns, copies included", "[nodes]") {
  test::TempDir work;
  test::writeFile(work / "flipped.ply", kFlippedPly);
  const auto result = test::runPipeline("pcflow: 1\nnodes:\n  m: { type: ReadMesh, params: { path: \"" +
                                        (work / "flipped.ply").string() + "\" } }\n");
  const Mesh& mesh = result.output("m").as<Mesh>();
  REQUIRE(mesh.vertexCount() == 7);
  std::vector<std::string> names;
  for (const auto& column : mesh.vertexColumns()) names.push_back(column.name());
  CHECK(names == std::vector<std::string>{"color", "normal", "origin", "quality"});
  const Column& normal = *mesh.findVertexColumn("normal");
  CHECK(normal.type() == ColumnType::f32);
  CHECK(normal.width() == 3);
  const Column& color = *mesh.findVertexColumn("color");
  CHECK(color.type() == ColumnType::u8);
  const auto quality = mesh.findVertexColumn("quality")->values();
  // vertices 4..6 copy file vertices 1, 2, 3
  CHECK(std::vector<double>(quality.begin(), quality.end()) == std::vector<double>{0.5, 1.5, 2.5, 3.5, 1.5, 2.5, 3.5});
  CHECK(color.at(6, 2) == 42);
  CHECK(normal.at(5, 2) == -1);
  CHECK(std::vector<std::int32_t>(mesh.origin().begin(), mesh.origin().end()) ==
        std::vector<std::int32_t>{0, 1, 2, 3, 1, 2, 3});
}

TEST_CASE("ReadMesh: origin is each vertex's index in the file, or the file's own origin property", "[nodes]") {
  test::TempDir work;
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  test::writeFile(work / "plain.ply", header + face + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  test::writeFile(work / "origin.ply", header + "property uint origin\n" + face + "0 0 0 7\n1 0 0 9\n0 1 0 4\n3 0 1 2\n");
  test::writeFile(work / "bad.ply", header + "property float origin\n" + face + "0 0 0 7\n1 0 0 -1\n0 1 0 4\n3 0 1 2\n");
  auto origin = [&](const char* file) {
    const auto result = test::runPipeline("pcflow: 1\nnodes:\n  m: { type: ReadMesh, params: { path: \"" +
                                          (work / file).string() + "\" } }\n");
    const Mesh& mesh = result.output("m").as<Mesh>();
    CHECK(mesh.findVertexColumn("origin")->type() == ColumnType::i32);
    return std::vector<std::int32_t>(mesh.origin().begin(), mesh.origin().end());
  };
  CHECK(origin("plain.ply") == std::vector<std::int32_t>{0, 1, 2});
  CHECK(origin("origin.ply") == std::vector<std::int32_t>{7, 9, 4});
  CHECK_THAT(test::runError("pcflow: 1\nnodes:\n  m: { type: ReadMesh, params: { path: \"" +
                            (work / "bad.ply").string() + "\" } }\n"),
             Catch::Contains("vertex 1 has origin -1") && Catch::Contains("not a point index"));
}

TEST_CASE("ReadMesh: the loader knows the file's vertex columns before anything runs", "[nodes]") {
  test::TempDir work;
  test::writeFile(work / "flipped.ply", kFlippedPly);
  test::writeFile(work / "plain.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  Registry registry = graph_test::graphTestRegistry();
  nodes::addReadMesh(registry);
  auto pipeline = [&](const char* file) {
    return "pcflow: 1\nnodes:\n  m: { type: ReadMesh, params: { path: \"" + (work / file).string() +
           "\" } }\n  shade: { type: ShadeMesh, in: { mesh: m } }\n";
  };
  const Pipeline withNormals = loadPipelineText(pipeline("flipped.ply"), registry);
  CHECK(withNormals.node("m").outputColumns.at("mesh") ==
        std::vector<std::string>{"color", "normal", "origin", "quality"});
  const auto errors = graph_test::loadErrors(pipeline("plain.off"), registry);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].message ==
        "input 'mesh' of node 'shade' (ShadeMesh) needs vertex column 'normal', but 'm.mesh' carries only [origin]");
}
