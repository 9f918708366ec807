// MCMStep, BallPivot and BackTrack as nodes, and chained as the scale-space
// meshing pipeline: a sphere's curvature from the motion, a closed manifold
// on a noise-free sphere, one loop around a plane's hole, the same mesh at 1
// and 2 threads, BackTrack's two ends of the trajectory, and the errors bad
// input gets (with no partial mesh file).
#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>

#include "pcflow/geometry/meshing/mesh_checks.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/graph/trajectory.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/files.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

MeshChecks checksOf(const Mesh& mesh) { return checkMesh(mesh.vertices(), mesh.triangles()); }

// Sample -> AddNoise -> MCMStep -> KNN -> PCAFrame -> OrientNormals -> BallPivot -> BackTrack
std::string scaleSpacePipeline(const std::string& shape, int n, double noise, const std::string& extra = "") {
  return R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: )" +
         shape + ", n: " + std::to_string(n) + R"(, seed: 4 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: )" +
         std::to_string(noise) + R"(, seed: 5 } }
  smooth: { type: MCMStep, in: { points: noisy } }
  knn: { type: KNN, in: { points: smooth.points }, params: { k: 16 } }
  pca: { type: PCAFrame, in: { points: smooth.points, neighbors: knn } }
  orient: { type: OrientNormals, in: { points: pca.points, neighbors: knn } }
  mesh: { type: BallPivot, in: { points: orient } }
  back: { type: BackTrack, in: { mesh: mesh.mesh, trajectory: smooth.trajectory } }
)" + extra;
}

// The unit square of z = 0 sampled at random, without the points within
// `hole` of its centre, normals +z.
PointCloud planeWithHole(std::size_t n, double hole) {
  std::vector<Vec3> points;
  for (std::size_t i = 0; points.size() < n; ++i) {
    Random random(11, i);
    const Vec3 p(random.uniform(), random.uniform(), 0);
    if ((p - Vec3(0.5, 0.5, 0)).norm() > hole) points.push_back(p);
  }
  return PointCloud(points).with(Column::vectors("normal", std::vector<Vec3>(points.size(), Vec3::UnitZ())));
}

const char* kBallPivotOnInput = R"(pcflow: 1
nodes:
  cloud: { type: Input, params: { columns: [normal] } }
  mesh: { type: BallPivot, in: { points: cloud } }
)";

}  // namespace

TEST_CASE("MCMStep: a sphere's mean curvature from the motion, origin and trajectory", "[nodes][mcm]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 20000, seed: 1 } }
  smooth: { type: MCMStep, in: { points: s }, params: { iterations: 3, radius: 0.15 } }
)");
  const auto& cloud = result.output("smooth", "points").as<PointCloud>();
  const auto& trajectory = result.output("smooth", "trajectory").as<Trajectory>();
  REQUIRE(cloud.size() == 20000);
  REQUIRE(trajectory.stepCount() == 4);
  CHECK(trajectory.at(3).data() == cloud.positions().data());  // the last step is the cloud's own buffer
  const auto& raw = result.output("s").as<PointCloud>();
  CHECK(std::equal(raw.positions().begin(), raw.positions().end(), trajectory.at(0).begin()));
  double mean = 0;
  for (double h : cloud.scalars("mean_curvature")) mean += h;
  // Sample's outward normals sign H: +1 on the unit sphere (Theorem 2); r =
  // 0.15 puts about 110 points in a ball, so the point's own place at the
  // centre lowers the mean squared offset, and H, by only about 1%
  CHECK(mean / 20000 == Approx(1).epsilon(0.05));
  const auto origin = cloud.column("origin").as<std::int32_t>();
  for (std::size_t i = 0; i < cloud.size(); i += 997) CHECK(origin[i] == static_cast<std::int32_t>(i));
  CHECK(cloud.has("truth.normal"));  // the input's columns stay
  CHECK(result.record("smooth").warnings.empty());
}

TEST_CASE("MCMStep removes isolated points with a warning, and too small a radius names the spacing",
          "[nodes][mcm][bad_input]") {
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < 3000; ++i) {
    Random random(2, i);
    points.emplace_back(random.uniform(), random.uniform(), 0);
  }
  points.emplace_back(9, 9, 9);
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  cloud: { type: Input }
  smooth: { type: MCMStep, in: { points: cloud } }
)",
                                        {.bindings = {{"cloud", Value::of(PointCloud(points))}}});
  const auto& cloud = result.output("smooth", "points").as<PointCloud>();
  CHECK(cloud.size() == 3000);
  CHECK(result.output("smooth", "trajectory").as<Trajectory>().origin.back() == 2999);
  REQUIRE(result.record("smooth").warnings.size() == 1);
  CHECK_THAT(result.record("smooth").warnings[0], Catch::Contains("1 of 3001") && Catch::Contains("removed"));

  Runtime runtime(test::testRegistry());
  const Pipeline small = loadPipelineText(R"(pcflow: 1
nodes:
  cloud: { type: Input }
  smooth: { type: MCMStep, in: { points: cloud }, params: { radius: 0.0001 } }
)",
                                          test::testRegistry());
  const auto failed = runtime.run(small, {.useCache = false, .bindings = {{"cloud", Value::of(PointCloud(points))}}});
  CHECK_FALSE(failed.ok());
  CHECK_THAT(failed.error(), Catch::Contains("spacing is") && Catch::Contains("larger radius"));
  const auto tiny = runtime.run(small, {.useCache = false,
                                        .bindings = {{"cloud", Value::of(PointCloud({{0, 0, 0}, {1, 0, 0}}))}}});
  CHECK_THAT(tiny.error(), Catch::Contains("2 points"));
}

TEST_CASE("BallPivot on a noise-free sphere: a closed manifold, Euler characteristic 2, no holes",
          "[nodes][ball_pivot]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 20000, seed: 6 } }
  mesh: { type: BallPivot, in: { points: s } }
)");
  const Mesh& mesh = result.output("mesh", "mesh").as<Mesh>();
  REQUIRE(mesh.vertexCount() == 20000);
  const MeshChecks checks = checksOf(mesh);
  CHECK(checks.referencedVertices == 20000);
  CHECK(checks.eulerCharacteristic == 2);
  CHECK(checks.boundaryEdges == 0);
  CHECK(checks.nonManifoldEdges == 0);
  CHECK(checks.nonManifoldVertices == 0);
  CHECK(checks.inconsistentEdges == 0);
  CHECK(checks.duplicateFaces == 0);
  CHECK(checks.selfIntersections == 0);
  CHECK(result.output("mesh", "holes").as<Table>().rows().empty());
  // outward: Sample's normals wind every triangle outward
  const auto vertices = mesh.vertices();
  for (const auto& t : mesh.triangles())
    REQUIRE((vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).dot(vertices[t[0]]) > 0);
  CHECK(mesh.findVertexColumn("truth.normal"));  // the input's columns ride along
}

TEST_CASE("BallPivot on a plane with a hole: the border and one loop around the hole", "[nodes][ball_pivot]") {
  const PointCloud plane = planeWithHole(8000, 0.15);
  const auto result = test::runPipeline(kBallPivotOnInput, {.bindings = {{"cloud", Value::of(plane)}}});
  const Table& holes = result.output("mesh", "holes").as<Table>();
  REQUIRE(holes.rows().size() == 2);
  // longest first: the square's border (perimeter 4), then the hole (circumference 2 pi 0.15 = 0.94)
  CHECK(holes.number(0, "length") == Approx(4).epsilon(0.03));
  CHECK(holes.number(1, "length") == Approx(2 * M_PI * 0.15).epsilon(0.1));
  CHECK(holes.number(1, "diameter") == Approx(std::sqrt(2.0) * 0.3).epsilon(0.1));
  const MeshChecks checks = checksOf(result.output("mesh", "mesh").as<Mesh>());
  CHECK(checks.nonManifoldEdges == 0);
  CHECK(checks.selfIntersections == 0);
  CHECK(checks.eulerCharacteristic == 0);  // a disc with a hole
}

TEST_CASE("BallPivot's meshes of the smooth Sample shapes have no crossing triangles", "[nodes][ball_pivot]") {
  // sharp is left out: its troughs' bottoms curve at half a spacing, tighter
  // than any ball, which bridges across them (docs/meshing.md, bench/RESULTS.md)
  for (const char* shape : {"sphere", "torus", "ellipsoid", "wave1", "wave2", "paraboloid", "saddle"}) {
    INFO(shape);
    const auto result = test::runPipeline(std::string(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: )") + shape + R"(, n: 15000, seed: 3 } }
  mesh: { type: BallPivot, in: { points: s } }
)");
    const MeshChecks checks = checksOf(result.output("mesh", "mesh").as<Mesh>());
    CHECK(checks.selfIntersections == 0);
    CHECK(checks.nonManifoldEdges == 0);
    CHECK(checks.inconsistentEdges == 0);
    CHECK(checks.referencedVertices >= 0.99 * 15000);
  }
}

TEST_CASE("BallPivot makes the same mesh at 1 and 2 threads", "[nodes][ball_pivot]") {
  const std::string pipeline = scaleSpacePipeline("torus", 20000, 0.002);
  std::vector<std::array<Index, 3>> one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = test::runPipeline(pipeline).output("mesh", "mesh").as<Mesh>().triangles();
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = test::runPipeline(pipeline).output("mesh", "mesh").as<Mesh>().triangles();
  }
  CHECK(one.size() > 39000);
  CHECK(one == two);
}

TEST_CASE("Scale-space meshing of a noisy torus: every point a vertex, manifold, back on the raw points",
          "[nodes][ball_pivot][back_track]") {
  const auto result = test::runPipeline(scaleSpacePipeline("torus", 20000, 0.002,
                                                           "  last: { type: BackTrack, in: { mesh: mesh.mesh, "
                                                           "trajectory: smooth.trajectory }, params: { to_step: 4 } }\n"));
  const Mesh& coarse = result.output("mesh", "mesh").as<Mesh>();
  const Mesh& back = result.output("back").as<Mesh>();
  const Mesh& last = result.output("last").as<Mesh>();
  const auto& raw = result.output("noisy").as<PointCloud>();
  const MeshChecks checks = checksOf(back);
  CHECK(checks.referencedVertices >= 0.99 * 20000);
  CHECK(checks.nonManifoldEdges == 0);
  CHECK(checks.inconsistentEdges == 0);
  CHECK(checks.selfIntersections == 0);
  // the same connectivity; to_step 0: the raw points exactly; the last step: nothing moves
  CHECK(back.triangles() == coarse.triangles());
  const auto vertices = back.vertices();
  const auto origin = back.origin();
  for (std::size_t v = 0; v < vertices.size(); ++v) REQUIRE(vertices[v] == raw.positions()[origin[v]]);
  CHECK(last.vertices() == coarse.vertices());
  // transported normals: PCA at the raw scale, signed like the coarse ones (outward)
  const auto normals = back.findVertexColumn("normal")->vec3();
  const auto coarseNormals = coarse.findVertexColumn("normal")->vec3();
  for (std::size_t v = 0; v < vertices.size(); ++v) REQUIRE(normals[v].dot(coarseNormals[v]) > 0);
}

TEST_CASE("BallPivot and BackTrack: bad input is a clear error, and no partial mesh file", "[nodes][ball_pivot][bad_input]") {
  // unoriented normals: at load time
  CHECK_THROWS_WITH(test::runError(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 2000 } }
  knn: { type: KNN, in: { points: s }, params: { k: 16 } }
  pca: { type: PCAFrame, in: { points: s, neighbors: knn } }
  mesh: { type: BallPivot, in: { points: pca.points } }
)"),
                    Catch::Contains("needs an oriented 'normal'") && Catch::Contains("OrientNormals"));
  // no normals at all
  CHECK_THROWS_WITH(test::runError(R"(pcflow: 1
nodes:
  cloud: { type: Input }
  smooth: { type: MCMStep, in: { points: cloud } }
  mesh: { type: BallPivot, in: { points: smooth.points } }
)"),
                    Catch::Contains("needs column 'normal'"));

  test::TempDir dir;
  const auto written = dir / "mesh.ply";
  const std::string pipeline = R"(pcflow: 1
nodes:
  cloud: { type: Input, params: { columns: [normal] } }
  mesh: { type: BallPivot, in: { points: cloud }, params: { radii: [RADII] } }
  save: { type: WriteMesh, in: { mesh: mesh.mesh }, params: { path: ")" + written.string() + R"(" } }
)";
  Runtime runtime(test::testRegistry());
  const auto run = [&](const std::string& radii, const PointCloud& cloud) {
    std::string text = pipeline;
    text.replace(text.find("RADII"), 5, radii);
    return runtime.run(loadPipelineText(text, test::testRegistry()),
                       {.useCache = false, .bindings = {{"cloud", Value::of(cloud)}}});
  };
  const PointCloud plane = planeWithHole(2000, 0.1);
  // a radius too small: the message names the spacing
  const auto small = run("0.0001", plane);
  CHECK_FALSE(small.ok());
  CHECK_THAT(small.error(), Catch::Contains("the spacing is") && Catch::Contains("larger radii"));
  CHECK_THAT(run("2 spacing, 1 spacing", plane).error(), Catch::Contains("increase"));
  CHECK_THAT(run("2 spacingz", plane).error(), Catch::Contains("radii"));
  CHECK_THAT(run("auto", PointCloud(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}}).with(Column::vectors(
                             "normal", std::vector<Vec3>(2, Vec3::UnitZ())))).error(),
             Catch::Contains("a triangle needs 3"));
  CHECK_FALSE(std::filesystem::exists(written));
  // a mesh path the writer cannot write: a folder in the way
  std::filesystem::create_directories(written);
  CHECK_THROWS_WITH(run("auto", plane), Catch::Contains("is a folder"));
  CHECK(std::filesystem::is_directory(written));
  CHECK(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()) == 1);

  // BackTrack past the trajectory's last step
  CHECK_THAT(test::runError(scaleSpacePipeline("sphere", 3000, 0.001).replace(
                 scaleSpacePipeline("sphere", 3000, 0.001).find("trajectory: smooth.trajectory }"),
                 std::string("trajectory: smooth.trajectory }").size(),
                 "trajectory: smooth.trajectory }, params: { to_step: 9 }")),
             Catch::Contains("the trajectory has steps 0 to 4"));
}

TEST_CASE("BallPivot meshes an exactly regular grid: cocircular quads are touched at once", "[nodes][ball_pivot]") {
  // every quad of the grid is cocircular: the fourth point lies on the pivoting ball's sphere from the start
  std::vector<Vec3> grid;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) grid.emplace_back(0.01 * i, 0.01 * j, 0);
  const PointCloud cloud = PointCloud(grid).with(Column::vectors("normal", std::vector<Vec3>(grid.size(), Vec3::UnitZ())));
  const auto result = test::runPipeline(kBallPivotOnInput, {.bindings = {{"cloud", Value::of(cloud)}}});
  const MeshChecks checks = checksOf(result.output("mesh", "mesh").as<Mesh>());
  CHECK(checks.faces == 2 * 59 * 59);
  CHECK(checks.boundaryLoops == 1);
  CHECK(checks.nonManifoldVertices == 0);
}

TEST_CASE("What a hostile review found: wrong wiring, bad lengths and names are clear errors",
          "[nodes][ball_pivot][back_track][bad_input]") {
  // BackTrack given a mesh of other points than its trajectory's, even a smaller one
  const std::string mismatched = R"(pcflow: 1
nodes:
  a: { type: Sample, params: { shape: sphere, n: 3000, seed: 1 } }
  b: { type: Sample, params: { shape: sphere, n: 2000, seed: 2 } }
  smooth_a: { type: MCMStep, in: { points: a } }
  smooth_b: { type: MCMStep, in: { points: b } }
  mesh: { type: BallPivot, in: { points: smooth_b.points } }
  back: { type: BackTrack, in: { mesh: mesh.mesh, trajectory: smooth_a.trajectory } }
)";
  CHECK_THAT(test::runError(mismatched), Catch::Contains("not where the trajectory's last step puts"));

  // a ball radius of auto mixed with lengths; no usable normal
  const PointCloud plane = planeWithHole(2000, 0.1);
  Runtime runtime(test::testRegistry());
  const auto ballPivotWith = [&](const std::string& radii, const PointCloud& cloud) {
    return runtime
        .run(loadPipelineText(R"(pcflow: 1
nodes:
  cloud: { type: Input, params: { columns: [normal] } }
  mesh: { type: BallPivot, in: { points: cloud }, params: { radii: [)" + radii + "] } }\n",
                              test::testRegistry()),
             {.useCache = false, .bindings = {{"cloud", Value::of(cloud)}}})
        .error();
  };
  CHECK_THAT(ballPivotWith("auto, 2 spacing", plane), Catch::Contains("auto stands alone"));
  const PointCloud unusable = plane.with(Column::vectors("normal", std::vector<Vec3>(plane.size(), Vec3::Zero())));
  CHECK_THAT(ballPivotWith("auto", unusable), Catch::Contains("no point has a usable normal"));

  // a radius that is most of the cloud: a warning that says so
  const auto huge = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }
  smooth: { type: MCMStep, in: { points: s }, params: { radius: 0.5 diagonal, iterations: 1 } }
)");
  REQUIRE(huge.record("smooth").warnings.size() == 1);
  CHECK_THAT(huge.record("smooth").warnings[0], Catch::Contains("of the bounding-box diagonal"));

  // a mesh file name no reader takes back
  test::TempDir dir;
  const std::string written = (dir / "mesh.xyz").string();
  CHECK_THAT(test::runError(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }
  mesh: { type: BallPivot, in: { points: s } }
  save: { type: WriteMesh, in: { mesh: mesh.mesh }, params: { path: ")" + written + R"(" } }
)"),
             Catch::Contains("names no mesh format"));
  CHECK(dir.entries().empty());
}
