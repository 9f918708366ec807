// Sample with `shape: mesh`: the columns equal the geometry function's, the
// loader knows them, the mesh and the shape go together, and the pipeline
// that scores a denoiser on a mesh (ReadMesh -> Sample -> AddNoise ->
// SurfaceDistance -> Compare), on a meshed cube against the analytic one
// and on fandisk.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pcflow/geometry/sampling/mesh_sampling.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/registry.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "support/data.hpp"
#include "support/files.hpp"
#include "support/meshes.hpp"
#include "support/run_pipeline.hpp"

using namespace pcflow;

namespace {

// `pcflow: 1` and a ReadMesh node `mesh` of `file`.
std::string readMesh(const std::filesystem::path& file) {
  return "pcflow: 1\nnodes:\n  mesh: { type: ReadMesh, params: { path: \"" + file.string() + "\" } }\n";
}

std::string noteOf(const RunResult& result, const std::string& node, const std::string& name) {
  for (const auto& [key, value] : result.record(node).notes)
    if (key == name) return value;
  return "";
}

}  // namespace

TEST_CASE("Sample samples a wired mesh with its face normals and edge distance", "[nodes][mesh-sampling]") {
  test::TempDir dir;
  const auto cube = test::cubeMesh(1.5);
  test::writeOff(dir / "cube.off", cube.vertices, cube.triangles);
  const auto result = test::runPipeline(readMesh(dir / "cube.off") +
                                        "  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh, n: 3000, seed: 4 } }\n");
  const auto& cloud = result.output("s").as<PointCloud>();
  CHECK(cloud.columnNames() == std::vector<std::string>{"normal", "truth.edge_distance", "truth.normal"});
  CHECK(cloud.vectors("normal").data() == cloud.vectors("truth.normal").data());
  const Mesh& mesh = result.output("mesh").as<Mesh>();
  const SampledMesh expected = sampleMesh(mesh.vertices(), mesh.triangles(), {.count = 3000, .seed = 4});
  CHECK(std::equal(expected.positions.begin(), expected.positions.end(), cloud.positions().begin(), cloud.positions().end()));
  CHECK(std::equal(expected.normal.begin(), expected.normal.end(), cloud.vectors("truth.normal").begin()));
  const auto edges = cloud.scalars("truth.edge_distance");
  CHECK(std::equal(expected.edgeDistance.begin(), expected.edgeDistance.end(), edges.begin(), edges.end()));
  CHECK(noteOf(result, "s", "sharp_edges") == "12");
  CHECK(result.record("s").warnings.empty());
  // sharp_angle reaches the geometry: above 90° the cube has no sharp edge
  const auto blunt = test::runPipeline(
      readMesh(dir / "cube.off") +
      "  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh, n: 10, sharp_angle: 95 } }\n");
  CHECK(noteOf(blunt, "s", "sharp_edges") == "0");
  REQUIRE(blunt.record("s").warnings.size() == 1);
  CHECK_THAT(blunt.record("s").warnings[0], Catch::Contains("no sharp edge at sharp_angle 95"));
  for (const double d : blunt.output("s").as<PointCloud>().scalars("truth.edge_distance"))
    CHECK(d == std::numeric_limits<double>::infinity());
}

TEST_CASE("Sample's sharp_boundary makes an open mesh's border its edges", "[nodes][mesh-sampling]") {
  test::TempDir dir;
  const auto grid = test::gridMesh(4);
  test::writeOff(dir / "grid.off", grid.vertices, grid.triangles);
  const auto result = test::runPipeline(
      readMesh(dir / "grid.off") +
      "  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh, n: 200, sharp_boundary: true } }\n");
  CHECK(noteOf(result, "s", "sharp_edges") == "16");
  const auto& cloud = result.output("s").as<PointCloud>();
  const auto edges = cloud.scalars("truth.edge_distance");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3& p = cloud.positions()[i];
    CHECK(edges[i] == Approx(std::min({p.x(), 1 - p.x(), p.y(), 1 - p.y()})).margin(1e-15));
  }
}

TEST_CASE("Sample's mesh and shape: mesh go together", "[nodes][mesh-sampling]") {
  test::TempDir dir;
  const auto cube = test::cubeMesh(1);
  test::writeOff(dir / "cube.off", cube.vertices, cube.triangles);
  CHECK_THAT(test::runError("pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: mesh } }\n"),
             Catch::Contains("`shape: mesh` samples the mesh wired to its `mesh` input, and none is wired"));
  CHECK_THAT(test::runError(readMesh(dir / "cube.off") + "  s: { type: Sample, in: { mesh: mesh } }\n"),
             Catch::Contains("a `mesh` is wired but `shape` is sphere; set `shape: mesh`"));
  CHECK_THROWS_WITH(test::runError(readMesh(dir / "cube.off") +
                                   "  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh, sharp_angle: 0 } }\n"),
                    Catch::Contains("'sharp_angle' must be > 0 and <= 180"));
  // A mesh of degenerate faces only has nothing to sample.
  test::writeOff(dir / "flat.off", {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}, {{0, 1, 2}});
  CHECK_THAT(test::runError(readMesh(dir / "flat.off") +
                            "  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh } }\n"),
             Catch::Contains("no face of positive area"));
}

TEST_CASE("The loader knows Sample's columns for a mesh: edge distance, no curvature", "[nodes][mesh-sampling]") {
  test::TempDir dir;
  const auto cube = test::cubeMesh(1);
  test::writeOff(dir / "cube.off", cube.vertices, cube.triangles);
  Registry registry;
  registerBuiltinNodes(registry);
  registry.add(NodeSpec("NeedsEdges", "test").input("points", typeOf<PointCloud>(), {.needs = {"truth.edge_distance"}}),
               [](NodeContext&) {});
  registry.add(NodeSpec("NeedsCurvature", "test").input("points", typeOf<PointCloud>(), {.needs = {"truth.kmin"}}),
               [](NodeContext&) {});
  const auto load = [&](const char* shape, const char* consumer) {
    return loadPipelineText(readMesh(dir / "cube.off") + "  s: { type: Sample, in: { mesh: mesh }, params: { shape: " +
                                shape + " } }\n  n: { type: " + consumer + ", in: { points: s } }\n",
                            registry);
  };
  CHECK_NOTHROW(load("mesh", "NeedsEdges"));
  CHECK_THROWS_WITH(load("mesh", "NeedsCurvature"), Catch::Contains("needs column 'truth.kmin'"));
  CHECK_NOTHROW(load("torus", "NeedsCurvature"));
}

TEST_CASE("Scoring noise on a meshed cube: the same distances as on the analytic cube", "[nodes][mesh-sampling]") {
  // The 12-triangle cube is the analytic cube, so SurfaceDistance to the
  // mesh and to `shape: cube` agree on noisy points, and near_edges selects
  // by the mesh's edge distance as by the analytic one.
  test::TempDir dir;
  const auto cube = test::cubeMesh(1);
  test::writeOff(dir / "cube.off", cube.vertices, cube.triangles);
  const auto result = test::runPipeline(readMesh(dir / "cube.off") + R"(  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh, n: 10000, seed: 1 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.002, seed: 2 } }
  to_mesh: { type: SurfaceDistance, in: { points: noisy, mesh: mesh } }
  to_cube: { type: SurfaceDistance, in: { points: noisy }, params: { shape: cube } }
  near: { type: Compare, in: { estimate: to_mesh, truth: s }, params: { columns: [normal], distance: surface_distance, near_edges: 0.0277 } }
)");
  const auto toMesh = result.output("to_mesh").as<PointCloud>().scalars("surface_distance");
  const auto toCube = result.output("to_cube").as<PointCloud>().scalars("surface_distance");
  double worst = 0;
  for (std::size_t i = 0; i < toMesh.size(); ++i) worst = std::max(worst, std::abs(toMesh[i] - toCube[i]));
  CHECK(worst < 1e-15);
  const Table& near = result.output("near").as<Table>();
  REQUIRE(near.rows().size() == 6);
  CHECK(std::get<std::string>(near.at(3, "metric")) == "rms_near_edges");
  // within 0.0277 of an edge: 1 - (1 - 0.0277)^2 of each face's area (the
  // analytic cube's test in surface_distance_test.cpp)
  CHECK(near.number(3, "evaluated") == Approx(10000 * (1 - std::pow(1 - 0.0277, 2))).epsilon(0.1));
  CHECK(near.number(0, "value") == 0);  // AddNoise keeps the exact face normal
}

TEST_CASE("fandisk sampled for the denoising benchmark: on the mesh, sharp edges found, noise scored",
          "[nodes][mesh-sampling]") {
  PCFLOW_REQUIRE_DATA(data);
  const auto result = test::runPipeline(readMesh(data / "fandisk.off") + R"(  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh, n: 20000, seed: 1 } }
  clean: { type: SurfaceDistance, in: { points: s, mesh: mesh } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.0025, seed: 2 } }
  d: { type: SurfaceDistance, in: { points: noisy, mesh: mesh } }
  all: { type: Compare, in: { estimate: d, truth: s }, params: { distance: surface_distance } }
  near: { type: Compare, in: { estimate: d, truth: s }, params: { distance: surface_distance, near_edges: 0.02 } }
)");
  // 722 of fandisk's 19419 edges fold by more than 30° (docs/design-notes.md)
  CHECK(noteOf(result, "s", "sharp_edges") == "722");
  const auto clean = result.output("clean").as<PointCloud>().scalars("surface_distance");
  CHECK(*std::max_element(clean.begin(), clean.end()) < 1e-15);
  const auto edges = result.output("s").as<PointCloud>().scalars("truth.edge_distance");
  CHECK(*std::min_element(edges.begin(), edges.end()) >= 0);
  CHECK(*std::max_element(edges.begin(), edges.end()) < 0.5);  // within the part's half extent
  // Isotropic noise of σ per axis: far from the edges the distance is the
  // noise along the face normal, so the RMS there is σ (N ~ 15000: relative
  // SE < 1%; 4% allowed); near the edges the nearest face can be another one,
  // so it is less.
  const double sigma = 0.0025 * std::sqrt(0.9206 * 0.9206 + 0.5111 * 0.5111 + 1.0);  // of fandisk's diagonal
  const Table& all = result.output("all").as<Table>();
  const Table& near = result.output("near").as<Table>();
  const double nearCount = near.number(1, "evaluated");
  REQUIRE(nearCount > 0);
  REQUIRE(nearCount < 20000);
  const double sumAll = std::pow(all.number(0, "value"), 2) * 20000;
  const double sumNear = std::pow(near.number(1, "value"), 2) * nearCount;
  CHECK(std::sqrt((sumAll - sumNear) / (20000 - nearCount)) == Approx(sigma).epsilon(0.04));
  CHECK(near.number(1, "value") < sigma);
}

TEST_CASE("Sample finds the sharp edges of faces ReadMesh keeps on copied vertices", "[nodes][mesh-sampling]") {
  // ReadMesh keeps a wrongly wound face, and a third face on an edge, on
  // copies of their vertices; their edges must still count
  test::TempDir dir;
  auto cube = test::cubeMesh(1);
  std::swap(cube.triangles[0][1], cube.triangles[0][2]);  // one face wound against its neighbours
  test::writeOff(dir / "flipped.off", cube.vertices, cube.triangles);
  const auto flipped = test::runPipeline(readMesh(dir / "flipped.off") +
                                         "  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh, n: 100 } }\n");
  CHECK(noteOf(flipped, "s", "sharp_edges") == "12");
  // a fin on the edge (0, 1) of the flat square 0 1 3 2: three faces there
  const std::vector<Vec3> vertices{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0, 1}};
  test::writeOff(dir / "fin.off", vertices, {{0, 1, 3}, {0, 3, 2}, {0, 1, 4}});  // the fin's rim: boundary
  const auto fin = test::runPipeline(readMesh(dir / "fin.off") +
                                     "  s: { type: Sample, in: { mesh: mesh }, params: { shape: mesh, n: 100 } }\n");
  CHECK(noteOf(fin, "s", "sharp_edges") == "1");
}
