// RobustDenoise as a node: in a pipeline after RadiusGraph's grown
// neighborhoods, its columns, its warnings, thread counts, and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numeric>

#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "support/files.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

// RMS of |p| - 1: the distance to the unit sphere.
double sphereRms(Positions points) {
  double sum = 0;
  for (const Vec3& p : points) sum += (p.norm() - 1) * (p.norm() - 1);
  return std::sqrt(sum / static_cast<double>(points.size()));
}

std::string denoisePipeline(const std::string& params) {
  return R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 20000, seed: 5 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.2 spacing, seed: 6 } }
  grown: { type: RadiusGraph, in: { points: noisy }, params: { radius: 2 spacing, mode: grown, k_seed: 8 } }
  denoised: { type: RobustDenoise, in: { points: noisy, neighbors: grown }, params: { )" +
         params + " } }\n";
}

}  // namespace

TEST_CASE("RobustDenoise: Sample, AddNoise, grown RadiusGraph, RobustDenoise denoises a sphere", "[nodes][robust_denoise]") {
  // 20000 points of the unit sphere, spacing h = 0.025; isotropic noise 0.2 h
  // per coordinate, so 0.2 h = 0.005 radially. A plane's residual would be
  // 0.29 of that (the geometry test's N_eff = 12.3); the sphere adds the
  // plane fit's curvature bias, about sigma_w^2 / 2 = 0.05 h, and its
  // normal's tilt (see the geometry test). Measured RMS distance: noisy
  // 0.0049; mederos 0.0018, fleishman 0.0024, mederos with 3 passes 0.0017
  // (later passes see little noise, and add curvature bias). Bounds: 0.42,
  // 0.58 and 0.42 of the noise.
  for (const auto& [params, bound] : {std::pair{std::string("method: mederos"), 0.42},
                                      std::pair{std::string("method: fleishman"), 0.58},
                                      std::pair{std::string("passes: 3"), 0.42}}) {
    INFO(params);
    const auto result = test::runPipeline(denoisePipeline(params));
    const auto& noisy = result.output("noisy").as<PointCloud>();
    const auto& cloud = result.output("denoised").as<PointCloud>();
    INFO("RMS distance " << sphereRms(noisy.positions()) << " -> " << sphereRms(cloud.positions()));
    CHECK(sphereRms(noisy.positions()) == Approx(0.005).epsilon(0.05));
    CHECK(sphereRms(cloud.positions()) < bound * sphereRms(noisy.positions()));
    // origin: each point's index; the input's other columns stay
    const auto origin = cloud.column("origin").as<std::int32_t>();
    for (std::size_t i = 0; i < cloud.size(); ++i) REQUIRE(origin[i] == static_cast<std::int32_t>(i));
    CHECK(cloud.has("truth.normal"));
    CHECK(cloud.has("outlier"));
    CHECK(cloud.column("normal_status").type() == ColumnType::u8);
    if (params == "passes: 3") continue;
    // one pass: the move is displacement times normal
    const auto displacement = cloud.scalars("displacement");
    const auto normal = cloud.vectors("normal");
    for (std::size_t i = 0; i < cloud.size(); ++i)
      REQUIRE((cloud.positions()[i] - noisy.positions()[i] - displacement[i] * normal[i]).norm() < 1e-12);
  }
}

TEST_CASE("RobustDenoise: --explain notes the spacing once for its three lengths", "[nodes][robust_denoise]") {
  const auto result = test::runPipeline(denoisePipeline("method: fleishman"));
  std::vector<std::string> keys;
  for (const auto& [key, value] : result.record("denoised").notes) keys.push_back(key);
  CHECK(keys == std::vector<std::string>{"spacing", "sigma_g", "sigma_w", "tolerance"});
}

TEST_CASE("RobustDenoise: identical bytes at 1 and 2 threads", "[nodes][robust_denoise]") {
  const auto one = test::runPipeline(denoisePipeline("passes: 2"), {.threads = 1});
  const auto two = test::runPipeline(denoisePipeline("passes: 2"), {.threads = 2});
  const auto& a = one.output("denoised").as<PointCloud>();
  const auto& b = two.output("denoised").as<PointCloud>();
  CHECK(std::memcmp(a.positions().data(), b.positions().data(), a.size() * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(a.vectors("normal").data(), b.vectors("normal").data(), a.size() * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(a.scalars("displacement").data(), b.scalars("displacement").data(), a.size() * sizeof(double)) == 0);
}

TEST_CASE("RobustDenoise: points with empty neighborhoods are counted and stay", "[nodes][robust_denoise]") {
  // Outliers 0.3 off a plane have no neighbor within 2 spacing; without the
  // point itself in its list, their lists are empty.
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: plane, n: 4000, seed: 7 } }
  noisy: { type: AddNoise, in: { points: s }, params: { outlier_probability: 0.01, outlier_sigma: 0.3, seed: 8 } }
  balls: { type: RadiusGraph, in: { points: noisy }, params: { radius: 2 spacing, include_self: false } }
  denoised: { type: RobustDenoise, in: { points: noisy, neighbors: balls } }
)");
  const auto& noisy = result.output("noisy").as<PointCloud>();
  const auto& cloud = result.output("denoised").as<PointCloud>();
  const auto& lists = result.output("balls").as<Neighbors>();
  std::size_t empty = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!lists.of(i).empty()) continue;
    ++empty;
    CHECK(cloud.positions()[i] == noisy.positions()[i]);
    CHECK(cloud.column("normal_status").at(i) == 2);
    CHECK(cloud.vectors("normal")[i] == Vec3::Zero());
  }
  REQUIRE(empty > 10);
  const auto& warnings = result.record("denoised").warnings;
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains(" of 4000 normals are undefined"));
  CHECK_THAT(warnings[0], Catch::Contains("stayed where they were"));
}

TEST_CASE("RobustDenoise: an input's own origin is kept", "[nodes][robust_denoise]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: plane, n: 2000, seed: 9 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.1 spacing, seed: 10 } }
  grown: { type: RadiusGraph, in: { points: noisy }, params: { radius: 2 spacing, mode: grown } }
  first: { type: RobustDenoise, in: { points: noisy, neighbors: grown } }
  again: { type: RadiusGraph, in: { points: first }, params: { radius: 2 spacing, mode: grown } }
  second: { type: RobustDenoise, in: { points: first, neighbors: again } }
)");
  const auto& first = result.output("first").as<PointCloud>().column("origin");
  const auto& second = result.output("second").as<PointCloud>().column("origin");
  CHECK(second.data() == first.data());  // the very column, not a new one
}

TEST_CASE("RobustDenoise: bad input gets a clear error and no output file", "[nodes][robust_denoise]") {
  test::TempDir dir;
  const std::string out = (dir / "out.ply").string();
  auto sink = [&](const std::string& from) {
    return "  save: { type: WritePoints, in: { points: " + from + " }, params: { path: " + out + " } }\n";
  };
  SECTION("a sigma that is not positive is refused at load time") {
    CHECK_THROWS_WITH(loadPipelineText(denoisePipeline("sigma_g: 0") + sink("denoised"), test::testRegistry()),
                      Catch::Contains("sigma_g"));
    CHECK_THROWS_WITH(loadPipelineText(denoisePipeline("sigma_w: -2 spacing") + sink("denoised"), test::testRegistry()),
                      Catch::Contains("sigma_w"));
    CHECK_THROWS_WITH(loadPipelineText(denoisePipeline("tolerance: 0") + sink("denoised"), test::testRegistry()),
                      Catch::Contains("tolerance"));
  }
  SECTION("fewer than 3 points") {
    const std::string error = test::runError(R"(pcflow: 1
nodes:
  line: { type: Line, params: { n: 2 } }
  balls: { type: RadiusGraph, in: { points: line }, params: { radius: 5 } }
  denoised: { type: RobustDenoise, in: { points: line, neighbors: balls }, params: { sigma_g: 1, sigma_w: 2, tolerance: 0.001 } }
)" + sink("denoised"));
    CHECK_THAT(error, Catch::Contains("a cloud of 2 points has too few: at least 3 are needed"));
  }
  SECTION("NaN positions") {
    // KNN and RadiusGraph refuse NaN themselves; a host can bind both values
    std::vector<Vec3> points;
    for (int i = 0; i < 20; ++i) points.emplace_back(i % 5, i / 5, 0);
    points[7].x() = std::numeric_limits<double>::quiet_NaN();
    PointCloud cloud(points);
    Neighbors lists;
    lists.offsets.push_back(0);
    for (Index i = 0; i < 20; ++i) {
      for (Index j = 0; j < 20; ++j) lists.indices.push_back(j);
      lists.offsets.push_back(lists.indices.size());
    }
    lists.positions = cloud.positionsDigest();
    const Pipeline pipeline = loadPipelineText(R"(pcflow: 1
nodes:
  cloud: { type: Input }
  lists: { type: KNN, in: { points: cloud }, params: { k: 4 } }
  denoised: { type: RobustDenoise, in: { points: cloud, neighbors: lists }, params: { sigma_g: 1, sigma_w: 2, tolerance: 0.001 } }
)" + sink("denoised"), test::testRegistry());
    Runtime runtime(test::testRegistry());
    const RunResult result = runtime.run(
        pipeline, {.useCache = false, .bindings = {{"cloud", Value::of(cloud)}, {"lists", Value::of(lists)}}});
    CHECK_FALSE(result.ok());
    CHECK_THAT(result.error(), Catch::Contains("point 7 has a non-finite coordinate"));
  }
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK(dir.entries().empty());
}

TEST_CASE("RobustDenoise: method mls is MLSProject with h = sqrt(2) sigma_w, degree 2", "[nodes][robust_denoise]") {
  // the same spatial weight: exp(-d^2 / (2 sigma_w^2)) = exp(-d^2 / h^2)
  const double sigmaW = 0.05;
  char radius[32];
  std::snprintf(radius, sizeof radius, "%.17g", std::sqrt(2.0) * sigmaW);
  const auto result = test::runPipeline(denoisePipeline("method: mls, sigma_w: 0.05") +
                                        "  mls: { type: MLSProject, in: { points: noisy, neighbors: grown }, params: "
                                        "{ radius: " + radius + ", degree: 2 } }\n");
  const auto& denoised = result.output("denoised").as<PointCloud>();
  const auto& mls = result.output("mls").as<PointCloud>();
  REQUIRE(denoised.size() == mls.size());
  CHECK(std::memcmp(denoised.positions().data(), mls.positions().data(), mls.size() * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(denoised.scalars("displacement").data(), mls.scalars("displacement").data(),
                    mls.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(denoised.vectors("normal").data(), mls.vectors("normal").data(), mls.size() * sizeof(Vec3)) == 0);
  const auto status = denoised.column("normal_status").as<std::uint8_t>();
  const auto mlsStatus = mls.column("mls_status").as<std::uint8_t>();
  CHECK(std::equal(status.begin(), status.end(), mlsStatus.begin()));
  // a quadric fitted to the ~12 points of a 2-spacing neighborhood: RMS
  // distance 0.0049 -> 0.0030 (mederos: 0.0018)
  const auto& noisy = result.output("noisy").as<PointCloud>();
  CHECK(sphereRms(denoised.positions()) < 0.7 * sphereRms(noisy.positions()));
}

TEST_CASE("RobustDenoise: method mls with passes other than 1 is refused", "[nodes][robust_denoise]") {
  CHECK_THAT(test::runError(denoisePipeline("method: mls, passes: 2")),
             Catch::Contains("passes: method mls runs one pass"));
}

TEST_CASE("RobustDenoise: the input's normals give the output normals their signs", "[nodes][robust_denoise]") {
  // Sample's normals point outward; AddNoise keeps them
  const auto result = test::runPipeline(denoisePipeline("method: mederos"));
  const auto& noisy = result.output("noisy").as<PointCloud>();
  const auto& cloud = result.output("denoised").as<PointCloud>();
  const auto normal = cloud.vectors("normal");
  const auto displacement = cloud.scalars("displacement");
  std::size_t outward = 0, defined = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (normal[i].squaredNorm() == 0) continue;
    ++defined;
    outward += normal[i].dot(cloud.positions()[i]) > 0;
    REQUIRE((cloud.positions()[i] - noisy.positions()[i] - displacement[i] * normal[i]).norm() < 1e-12);
  }
  CHECK(defined > cloud.size() * 99 / 100);
  CHECK(outward == defined);
}

TEST_CASE("RobustDenoise: max_neighbors of 1 or 2 with passes is refused", "[nodes][robust_denoise]") {
  CHECK_THAT(test::runError(denoisePipeline("passes: 2, max_neighbors: 2")),
             Catch::Contains("max_neighbors: 2 leaves later passes fewer than the 3 neighbors a plane needs"));
}
