// RobustNormal as a node: lengths in spacing units, the status column and
// its warning, and the loader's checks of its parameters.
#include <catch2/catch.hpp>

#include <cmath>

#include "geometry/normals/robust_test_clouds.hpp"
#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

TEST_CASE("RobustNormal: a noisy plane's normals, with the lengths it resolved noted", "[nodes][robust_normal]") {
  // 20000 points of z = 0 on [-1, 1]^2 (spacing 0.014), noise 0.05 spacing
  // along each axis: the plane through each point is tilted by its own noise
  // over neighbors ~1.5 spacing away, about 2 degrees; bound 6.
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: plane, n: 20000, seed: 3 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.05 spacing, seed: 4 } }
  grown: { type: RadiusGraph, in: { points: noisy }, params: { radius: 2 spacing, mode: grown, k_seed: 8 } }
  robust: { type: RobustNormal, in: { points: noisy, neighbors: grown }, params: { newton: true } }
)");
  const auto& cloud = result.output("robust").as<PointCloud>();
  const auto normals = cloud.vectors("normal");
  const auto& status = cloud.column("normal_status");
  CHECK(status.type() == ColumnType::u8);
  CHECK(cloud.has("truth.normal"));
  double sum = 0;
  std::size_t defined = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (status.at(i) == 2) continue;
    const double error = test::angleDegrees(normals[i], Vec3::UnitZ());
    sum += error * error;
    ++defined;
  }
  CHECK(defined > cloud.size() - 20);
  CHECK(std::sqrt(sum / static_cast<double>(defined)) < 6);
  std::vector<std::string> noted;
  for (const auto& [key, value] : result.record("robust").notes) noted.push_back(key);
  CHECK(std::find(noted.begin(), noted.end(), "sigma_g") != noted.end());
  CHECK(std::find(noted.begin(), noted.end(), "sigma_w") != noted.end());
}

TEST_CASE("RobustNormal: collinear neighborhoods are undefined, zero and counted", "[nodes][robust_normal]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  line: { type: Line, params: { n: 30 } }
  knn: { type: KNN, in: { points: line }, params: { k: 5 } }
  robust: { type: RobustNormal, in: { points: line, neighbors: knn }, params: { sigma_g: 1, sigma_w: 2 } }
)");
  const auto& cloud = result.output("robust").as<PointCloud>();
  for (double code : cloud.scalars("normal_status")) CHECK(code == 2);
  for (const Vec3& n : cloud.vectors("normal")) CHECK(n == Vec3::Zero());
  CHECK_THAT(result.record("robust").warnings.at(0), Catch::Contains("30 of 30 normals are undefined"));
}

TEST_CASE("RobustNormal: a sigma that is not positive is refused before anything runs", "[nodes][robust_normal]") {
  for (const char* bad : {"sigma_g: 0", "sigma_w: -1 spacing"}) {
    INFO(bad);
    const std::string yaml = std::string(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: plane, n: 100 } }
  knn: { type: KNN, in: { points: s }, params: { k: 8 } }
  robust: { type: RobustNormal, in: { points: s, neighbors: knn }, params: { )") + bad + " } }\n";
    CHECK_THROWS_WITH(loadPipelineText(yaml, test::testRegistry()), Catch::Contains(std::string(bad).substr(0, 7)));
  }
}

TEST_CASE("RobustNormal: split_starts keeps a cube's faces near its edges, false is the paper's single start",
          "[nodes][robust_normal]") {
  // CAD settings (sigma_g = spacing / 4, sigma_w = 4 spacing) on a cube with
  // noise 0.05 spacing: RMS normal error within 2 spacing of an edge,
  // measured 26.1 degrees with the split starts, 38.2 without; bound 0.8 of it.
  auto nearEdgeError = [](const char* splitStarts) {
    const auto result = test::runPipeline(std::string(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: cube, n: 30000, seed: 5 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.05 spacing, seed: 6 } }
  grown: { type: RadiusGraph, in: { points: noisy }, params: { radius: 4 spacing, mode: grown, k_seed: 8 } }
  robust:
    type: RobustNormal
    in: { points: noisy, neighbors: grown }
    params: { sigma_g: 0.25 spacing, sigma_w: 4 spacing, split_starts: )") + splitStarts + " }\n");
    const auto& cloud = result.output("robust").as<PointCloud>();
    const auto normals = cloud.vectors("normal"), truth = cloud.vectors("truth.normal");
    const auto edgeDistance = cloud.scalars("truth.edge_distance");
    const double spacing = 2 * std::sqrt(6.0 / 30000);
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (edgeDistance[i] >= 2 * spacing) continue;
      const double error = test::angleDegrees(normals[i], truth[i]);
      sum += error * error;
      ++count;
    }
    return std::sqrt(sum / static_cast<double>(count));
  };
  const double split = nearEdgeError("true"), single = nearEdgeError("false");
  INFO("RMS normal error within 2 spacing of an edge: split starts " << split << ", n_0 = 0 only " << single);
  CHECK(split < 0.8 * single);
}
