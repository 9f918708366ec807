// SurfaceDistance: the column equals the geometry functions' distances, for a
// Sample shape and for a mesh; the surface named exactly once; and the
// pipeline a denoiser is scored by (Sample -> AddNoise -> SurfaceDistance ->
// Compare).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "pcflow/geometry/meshing/mesh_distance.hpp"
#include "pcflow/geometry/sampling/shape_distance.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "support/data.hpp"
#include "support/files.hpp"
#include "support/meshes.hpp"
#include "support/run_pipeline.hpp"

using namespace pcflow;

namespace {

// A torus grid mesh written as an OFF file.
void writeTorusOff(const std::filesystem::path& file) {
  const GridMesh mesh = torusGridMesh(24, 12);
  test::writeOff(file, mesh.positions, mesh.faces);
}

}  // namespace

TEST_CASE("SurfaceDistance gives each point's exact distance to a Sample shape", "[nodes]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  box: { type: Sample, params: { shape: rounded_box, side: 3, rounding_radius: 0.5, n: 2000, seed: 1 } }
  noisy: { type: AddNoise, in: { points: box }, params: { position_sigma: 0.01, seed: 2 } }
  unsigned: { type: SurfaceDistance, in: { points: noisy }, params: { shape: rounded_box, side: 3, rounding_radius: 0.5 } }
  signed: { type: SurfaceDistance, in: { points: noisy }, params: { shape: rounded_box, side: 3, rounding_radius: 0.5, signed: true } }
)");
  const PointCloud& noisy = result.output("noisy").as<PointCloud>();
  const PointCloud& measured = result.output("unsigned").as<PointCloud>();
  const SampleOptions options{.shape = Shape::rounded_box, .boxSide = 3, .roundingRadius = 0.5};
  const std::vector<double> expected = distancesToShape(options, noisy.positions());
  const auto distances = measured.scalars("surface_distance");
  CHECK(std::equal(expected.begin(), expected.end(), distances.begin(), distances.end()));
  // rows, positions and the truth columns ride along unchanged
  CHECK(measured.positions().data() == noisy.positions().data());
  CHECK(measured.has("truth.edge_distance"));
  const auto signedDistances = result.output("signed").as<PointCloud>().scalars("surface_distance");
  bool inside = false, outside = false, magnitudes = true;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    magnitudes = magnitudes && std::abs(signedDistances[i]) == distances[i];
    inside = inside || signedDistances[i] < 0;
    outside = outside || signedDistances[i] > 0;
  }
  CHECK(magnitudes);
  CHECK(inside);
  CHECK(outside);
}

TEST_CASE("SurfaceDistance to a mesh is the distance to its nearest triangle", "[nodes]") {
  test::TempDir dir;
  writeTorusOff(dir / "torus.off");
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  torus: { type: Sample, params: { shape: torus, n: 1500, seed: 3 } }
  mesh: { type: ReadMesh, params: { path: ")" + (dir / "torus.off").string() + R"(" } }
  d: { type: SurfaceDistance, in: { points: torus, mesh: mesh } }
)");
  const Mesh& mesh = result.output("mesh").as<Mesh>();
  const PointCloud& torus = result.output("torus").as<PointCloud>();
  const TriangleMeshDistance expected(mesh.vertices(), mesh.triangles());
  const auto distances = result.output("d").as<PointCloud>().scalars("surface_distance");
  bool same = true;
  for (std::size_t i = 0; i < torus.size(); ++i) same = same && distances[i] == expected.closest(torus.positions()[i]).distance;
  CHECK(same);
}

TEST_CASE("SurfaceDistance on fandisk: its own vertices are on it", "[nodes]") {
  PCFLOW_REQUIRE_DATA(data);
  const std::string path = (data / "fandisk.off").string();
  const auto result = test::runPipeline("pcflow: 1\nnodes:\n  mesh: { type: ReadMesh, params: { path: " + path +
                                        " } }\n  points: { type: ReadPoints, params: { path: " + path +
                                        " } }\n  d: { type: SurfaceDistance, in: { points: points, mesh: mesh } }\n");
  const auto distances = result.output("d").as<PointCloud>().scalars("surface_distance");
  REQUIRE(distances.size() > 1000);
  CHECK(*std::max_element(distances.begin(), distances.end()) == 0);
}

TEST_CASE("SurfaceDistance needs the surface named exactly once", "[nodes]") {
  test::TempDir dir;
  writeTorusOff(dir / "torus.off");
  const std::string sample = "pcflow: 1\nnodes:\n  s: { type: Sample, params: { n: 10 } }\n";
  const std::string mesh = "  mesh: { type: ReadMesh, params: { path: \"" + (dir / "torus.off").string() + "\" } }\n";
  CHECK_THAT(test::runError(sample + "  d: { type: SurfaceDistance, in: { points: s } }\n"),
             Catch::Contains("needs the true surface: set `shape`"));
  CHECK_THAT(test::runError(sample + mesh + "  d: { type: SurfaceDistance, in: { points: s, mesh: mesh }, params: { shape: sphere } }\n"),
             Catch::Contains("not both"));
  CHECK_THAT(test::runError(sample + mesh + "  d: { type: SurfaceDistance, in: { points: s, mesh: mesh }, params: { signed: true } }\n"),
             Catch::Contains("`signed` needs a `shape`"));
  CHECK_THAT(test::runError(sample + "  d: { type: SurfaceDistance, in: { points: s }, params: { shape: rounded_box, rounding_radius: 1 } }\n"),
             Catch::Contains("rounding_radius (1.000000) must be below side / 2 (1.000000)"));
}

TEST_CASE("Scoring noise with SurfaceDistance and Compare: RMS distance = sigma on a cube's faces", "[nodes]") {
  // AddNoise adds N(0, σ^2) to each coordinate, σ = 0.002 of the diagonal
  // 2 sqrt(3). Away from the edges the distance to the cube is |noise along
  // the face normal|, so the RMS over points farther than 4σ from every edge
  // is σ within sampling error (N ~ 9000: relative SE 1/sqrt(2N) < 1%; 4%
  // allowed).
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  cube: { type: Sample, params: { shape: cube, n: 10000, seed: 1 } }
  noisy: { type: AddNoise, in: { points: cube }, params: { position_sigma: 0.002, seed: 2 } }
  d: { type: SurfaceDistance, in: { points: noisy }, params: { shape: cube } }
  all: { type: Compare, in: { estimate: d, truth: cube }, params: { distance: surface_distance } }
  near: { type: Compare, in: { estimate: d, truth: cube }, params: { columns: [normal], distance: surface_distance, near_edges: 0.0277 } }
)");
  const double sigma = 0.002 * 2 * std::sqrt(3.0);
  const Table& all = result.output("all").as<Table>();
  REQUIRE(all.rows().size() == 2);
  CHECK(std::get<std::string>(all.at(0, "metric")) == "rms");
  CHECK(std::get<std::string>(all.at(1, "metric")) == "max");
  CHECK(all.number(0, "evaluated") == 10000);
  CHECK(all.number(1, "value") > 3 * sigma);  // the largest of 10000 |N(0, σ^2)|
  const Table& near = result.output("near").as<Table>();
  REQUIRE(near.rows().size() == 6);
  // rows: normal, normal near edges, rms, rms near edges, max, max near edges
  CHECK(std::get<std::string>(near.at(3, "metric")) == "rms_near_edges");
  const double nearCount = near.number(3, "evaluated");
  // within 0.0277 = 4σ of an edge: 1 - (1 - 0.0277)^2 of each face's area
  CHECK(nearCount == Approx(10000 * (1 - std::pow(1 - 0.0277, 2))).epsilon(0.1));
  CHECK(near.number(3, "skipped") == 10000 - nearCount);
  // the far points' RMS from the two sums
  const double sumAll = std::pow(all.number(0, "value"), 2) * 10000;
  const double sumNear = std::pow(near.number(3, "value"), 2) * nearCount;
  CHECK(std::sqrt((sumAll - sumNear) / (10000 - nearCount)) == Approx(sigma).epsilon(0.04));
  // Sample's exact normal through AddNoise (which leaves it) is exact everywhere
  CHECK(near.number(0, "value") == 0);
  CHECK(near.number(1, "value") == 0);
}
