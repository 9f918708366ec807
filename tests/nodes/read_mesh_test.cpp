// ReadMesh, and Mesh::fromArrays keeping non-manifold faces on copies.
#include <catch2/catch.hpp>

#include "pcflow/graph/mesh.hpp"
#include "support/data.hpp"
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
  const Mesh mesh = Mesh::fromArrays(vertices, triangles, {}, Mesh::NonManifold::duplicateVertices, &duplicated);
  CHECK(duplicated == 1);
  CHECK(mesh.faceCount() == 2);
  CHECK(mesh.vertexCount() == 7);
  CHECK(mesh.origin() == std::vector<Index>{0, 1, 2, 3, 1, 2, 3});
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
