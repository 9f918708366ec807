// MLSProject as a node: the pipeline Sample -> AddNoise -> KNN -> MLSProject
// on a sphere of known radius, its columns, lengths, and the errors bad input
// gets.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/files.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

// RMS of | |p| - 1 |: the distance to Sample's unit sphere.
double rmsDistanceToUnitSphere(Positions points) {
  double sum = 0;
  for (const Vec3& p : points) sum += std::pow(p.norm() - 1, 2);
  return std::sqrt(sum / double(points.size()));
}

// position_sigma is a fraction of the diagonal 2 sqrt(3).
std::string noisySpherePipeline(const std::string& mlsParams, double sigma = 0.0005, int k = 16) {
  return R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 20000, seed: 2 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: )" +
         std::to_string(sigma) + R"(, seed: 3 } }
  knn: { type: KNN, in: { points: noisy }, params: { k: )" +
         std::to_string(k) + R"( } }
  mls: { type: MLSProject, in: { points: noisy, neighbors: knn }, params: )" +
         mlsParams + " }\n";
}

}  // namespace

TEST_CASE("Sample, AddNoise, KNN, MLSProject: a noisy sphere comes closer to the sphere", "[nodes][mls_projection]") {
  // Unit sphere, 20000 points (spacing 0.025), isotropic noise of 0.0005
  // diagonal = 0.0017 per coordinate, k = 16. The projection keeps about
  // half of the noise (the plane test of mls_projection_test.cpp: gain 0.5
  // for degree 2), and its curvature bias is of order h^4 (1e-6): the RMS
  // distance to the sphere at most 0.6 of the input's.
  const auto result = test::runPipeline(noisySpherePipeline("{}"));
  const auto& noisy = result.output("noisy").as<PointCloud>();
  const auto& cloud = result.output("mls").as<PointCloud>();
  REQUIRE(cloud.size() == noisy.size());
  INFO("RMS distance: " << rmsDistanceToUnitSphere(noisy.positions()) << " -> "
                        << rmsDistanceToUnitSphere(cloud.positions()));
  CHECK(rmsDistanceToUnitSphere(cloud.positions()) < 0.6 * rmsDistanceToUnitSphere(noisy.positions()));

  // the input's columns stay: Sample's truth and AddNoise's outlier flags
  for (const char* column : {"truth.normal", "truth.mean_curvature", "outlier"}) CHECK(cloud.has(column));
  const auto origin = cloud.column("origin").as<std::int32_t>();
  const auto displacement = cloud.scalars("displacement");
  const auto normal = cloud.vectors("normal");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    REQUIRE(origin[i] == static_cast<std::int32_t>(i));
    REQUIRE(cloud.column("mls_status").at(i) == 0);
    // Sample's outward normals give the output normals their sign
    REQUIRE(normal[i].dot(cloud.positions()[i]) > 0);
    const Vec3 move = cloud.positions()[i] - noisy.positions()[i];
    REQUIRE(std::abs(displacement[i]) == Approx(move.norm()).margin(1e-15));
    REQUIRE(displacement[i] * move.dot(normal[i]) >= 0);
  }
  CHECK(result.record("mls").warnings.empty());
}

TEST_CASE("MLSProject: degree 2 beats degree 1 on a sphere, radius in spacings is noted", "[nodes][mls_projection]") {
  // Noise 0.0001 diagonal = 3.5e-4, k = 32 (neighborhoods of 3.2 spacing)
  // and h = 3 spacing = 0.075: degree 1's bias, about 0.2 h^2 / R = 1e-3
  // inside (mls_projection_test.cpp derives it), is three times the noise;
  // degree 2 has no such bias and keeps about half of the noise.
  const auto one = test::runPipeline(noisySpherePipeline("{ degree: 1, radius: 3 spacing }", 0.0001, 32));
  const auto two = test::runPipeline(noisySpherePipeline("{ degree: 2, radius: 3 spacing }", 0.0001, 32));
  const double planar = rmsDistanceToUnitSphere(one.output("mls").as<PointCloud>().positions());
  const double quadric = rmsDistanceToUnitSphere(two.output("mls").as<PointCloud>().positions());
  INFO("RMS distance: degree 1 " << planar << ", degree 2 " << quadric);
  CHECK(quadric < 0.4 * planar);
  const auto& notes = two.record("mls").notes;
  REQUIRE(notes.size() == 2);
  CHECK(notes[0].first == "spacing");
  CHECK(notes[1].first == "radius");
  CHECK_THAT(notes[1].second, Catch::Contains("3 spacing"));
}

TEST_CASE("MLSProject: empty and degenerate neighborhoods are counted in warnings and left in place",
          "[nodes][mls_projection]") {
  // RadiusGraph without the points themselves and a radius below the line's
  // step: every list is empty.
  const auto empty = test::runPipeline(R"(pcflow: 1
nodes:
  line: { type: Line, params: { n: 40 } }
  balls: { type: RadiusGraph, in: { points: line }, params: { radius: 0.5, include_self: false } }
  mls: { type: MLSProject, in: { points: line, neighbors: balls } }
)");
  const auto& warnings = empty.record("mls").warnings;
  REQUIRE(warnings.size() == 2);
  CHECK_THAT(warnings[0], Catch::Contains("40 of 40 points have no neighbors"));
  CHECK_THAT(warnings[1], Catch::Contains("40 of 40 projections are undefined"));
  const auto& line = empty.output("line").as<PointCloud>();
  const auto& cloud = empty.output("mls").as<PointCloud>();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    REQUIRE(cloud.positions()[i] == line.positions()[i]);
    REQUIRE(cloud.vectors("normal")[i] == Vec3::Zero());
    REQUIRE(cloud.scalars("displacement")[i] == 0);
    REQUIRE(cloud.column("mls_status").at(i) == 2);
  }
  // collinear neighbors: no plane
  const auto collinear = test::runPipeline(R"(pcflow: 1
nodes:
  line: { type: Line, params: { n: 40 } }
  knn: { type: KNN, in: { points: line }, params: { k: 8 } }
  mls: { type: MLSProject, in: { points: line, neighbors: knn } }
)");
  REQUIRE(collinear.record("mls").warnings.size() == 1);
  CHECK_THAT(collinear.record("mls").warnings[0], Catch::Contains("40 of 40 projections are undefined"));
}

TEST_CASE("MLSProject gives the same bytes at 1 and 2 threads", "[nodes][mls_projection]") {
  const auto one = test::runPipeline(noisySpherePipeline("{}"), {.threads = 1, .useCache = false});
  const auto two = test::runPipeline(noisySpherePipeline("{}"), {.threads = 2, .useCache = false});
  CHECK(digestValue(one.output("mls").as<PointCloud>()) == digestValue(two.output("mls").as<PointCloud>()));
}

TEST_CASE("MLSProject keeps an input's origin column", "[nodes][mls_projection]") {
  // a cloud that is itself a subset of a raw cloud: origin points there
  std::vector<Vec3> points;
  std::vector<std::int32_t> origin;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      points.emplace_back(0.1 * i, 0.1 * j, 0.0);
      origin.push_back(1000 + 2 * (10 * i + j));
    }
  const PointCloud cloud = PointCloud(points).with(Column::typed("origin", 1, origin));
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  cloud: { type: Input }
  knn: { type: KNN, in: { points: cloud }, params: { k: 12 } }
  mls: { type: MLSProject, in: { points: cloud, neighbors: knn } }
)",
                                        {.bindings = {{"cloud", Value::of(cloud)}}});
  const auto kept = result.output("mls").as<PointCloud>().column("origin").as<std::int32_t>();
  CHECK(std::vector<std::int32_t>(kept.begin(), kept.end()) == origin);
}

TEST_CASE("MLSProject: bad parameters and bad clouds are clear errors with no output file",
          "[nodes][mls_projection][bad_input]") {
  CHECK_THROWS_WITH(test::runError(noisySpherePipeline("{ radius: 0 }")), Catch::Contains("'radius' must be > 0"));
  CHECK_THROWS_WITH(test::runError(noisySpherePipeline("{ radius: -1 spacing }")), Catch::Contains("'radius'"));
  CHECK_THROWS_WITH(test::runError(noisySpherePipeline("{ degree: 3 }")), Catch::Contains("'degree'"));

  test::TempDir dir;
  const std::string written = (dir / "out.ply").string();
  const std::string pipeline = R"(pcflow: 1
nodes:
  cloud: { type: Input }
  knn: { type: KNN, in: { points: cloud }, params: { k: 1 } }
  mls: { type: MLSProject, in: { points: cloud, neighbors: knn } }
  save: { type: WritePoints, in: { points: mls }, params: { path: ")" + written + R"(" } }
)";
  Runtime runtime(test::testRegistry());
  const Pipeline loaded = loadPipelineText(pipeline, test::testRegistry());

  // two points: no surface
  const auto tiny = runtime.run(loaded, {.useCache = false,
                                         .bindings = {{"cloud", Value::of(PointCloud(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}}))}}});
  CHECK_FALSE(tiny.ok());
  CHECK_THAT(tiny.error(), Catch::Contains("MLSProject") && Catch::Contains("at least 3"));

  // a NaN position, with neighbor lists that name the cloud (KNN itself would refuse it)
  const PointCloud withNan(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}, {1, 1, 0}});
  Neighbors lists;
  lists.offsets = {0, 1, 2, 3, 4};
  lists.indices = {0, 1, 2, 3};
  lists.positions = withNan.positionsDigest();
  const auto nan = runtime.run(loaded, {.useCache = false,
                                        .bindings = {{"cloud", Value::of(withNan)}, {"knn", Value::of(lists)}}});
  CHECK_FALSE(nan.ok());
  CHECK_THAT(nan.error(), Catch::Contains("point 2 has a non-finite coordinate"));
  CHECK_FALSE(std::filesystem::exists(written));
  CHECK(dir.entries().empty());
}

TEST_CASE("MLSProject: 7 neighbors without the point leave the fits that add noise, and the warning says so",
          "[nodes][mls_projection]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 5000, seed: 2 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.003, seed: 3 } }
  knn: { type: KNN, in: { points: noisy }, params: { k: 7, include_self: false } }
  mls: { type: MLSProject, in: { points: noisy, neighbors: knn } }
)");
  const auto& noisy = result.output("noisy").as<PointCloud>();
  const auto& moved = result.output("mls").as<PointCloud>();
  const auto& lists = result.output("knn").as<Neighbors>();
  const auto displacement = moved.scalars("displacement");
  for (std::size_t i = 0; i < moved.size(); ++i) {
    double farthest = 0;
    for (Index j : lists.of(i)) farthest = std::max(farthest, (noisy.positions()[j] - noisy.positions()[i]).norm());
    REQUIRE(std::abs(displacement[i]) <= farthest);
    if (moved.column("mls_status").at(i) == 2) REQUIRE(moved.positions()[i] == noisy.positions()[i]);
  }
  CHECK(rmsDistanceToUnitSphere(moved.positions()) <= rmsDistanceToUnitSphere(noisy.positions()));
  const auto& warnings = result.record("mls").warnings;
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("projections are undefined") &&
                              Catch::Contains("where the fit would not reduce the noise") &&
                              Catch::Contains("use more, or degree 1"));
}

TEST_CASE("MLSProject: a radius of 3 diagonals smooths like a plane fit, a tiny one is named in the warning",
          "[nodes][mls_projection]") {
  const auto wide = test::runPipeline(noisySpherePipeline("{ radius: 3 diagonal }", 0.001));
  CHECK(wide.record("mls").warnings.empty());
  const auto& noisy = wide.output("noisy").as<PointCloud>();
  const auto& moved = wide.output("mls").as<PointCloud>();
  for (std::size_t i = 0; i < moved.size(); ++i) REQUIRE(moved.column("mls_status").at(i) != 2);
  CHECK(rmsDistanceToUnitSphere(moved.positions()) < 0.7 * rmsDistanceToUnitSphere(noisy.positions()));

  const auto narrow = test::runPipeline(noisySpherePipeline("{ radius: 1e-9 spacing }"));
  REQUIRE(narrow.record("mls").warnings.size() == 1);
  CHECK_THAT(narrow.record("mls").warnings[0],
             Catch::Contains("20000 of 20000 projections are undefined") &&
                 Catch::Contains("20000 where the radius is so small") && Catch::Contains("raise it"));
}
