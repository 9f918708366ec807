// AddNoise as a node: lengths in diagonal units, ground truth untouched,
// normals perturbed only on request, outliers flagged.
#include <catch2/catch.hpp>

#include <numeric>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "support/run_pipeline.hpp"

using namespace pcflow;

namespace {
const std::string kNoisy = R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 20000, seed: 1 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.01, seed: 3 } }
)";
}

TEST_CASE("AddNoise: a bare sigma is a fraction of the bounding-box diagonal", "[nodes]") {
  const auto result = test::runPipeline(kNoisy);
  const auto& truth = result.output("s").as<PointCloud>();
  const auto& noisy = result.output("noisy").as<PointCloud>();
  const double sigma = 0.01 * boundingBoxDiagonal(truth.positions());
  // 3 x 20000 Gaussian deviates: the sample sigma is within 5 standard errors
  // (relative error of a sigma estimate ~ 1/sqrt(2N) = 0.3%)
  double sum = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) sum += (noisy.positions()[i] - truth.positions()[i]).squaredNorm();
  CHECK(std::sqrt(sum / (3.0 * truth.size())) == Approx(sigma).epsilon(5 * 0.003));
  CHECK(result.record("noisy").notes.front().first == "diagonal");
}

TEST_CASE("AddNoise leaves every ground-truth column as it was, and flags outliers", "[nodes]") {
  const auto result = test::runPipeline(kNoisy + "  out: { type: AddNoise, in: { points: s }, params: { outlier_probability: 0.1, seed: 5 } }\n");
  const auto& truth = result.output("s").as<PointCloud>();
  for (const char* node : {"noisy", "out"}) {
    const auto& noisy = result.output(node).as<PointCloud>();
    for (const auto& column : truth.columns()) {
      INFO(node << " " << column.name());
      CHECK(noisy.column(column.name()).values().data() == column.values().data());  // shared, not copied
    }
  }
  const auto outlier = result.output("out").as<PointCloud>().scalars("outlier");
  const double fraction = std::accumulate(outlier.begin(), outlier.end(), 0.0) / static_cast<double>(outlier.size());
  CHECK(fraction == Approx(0.1).margin(5 * std::sqrt(0.1 * 0.9 / 20000)));
}

TEST_CASE("AddNoise perturbs normals only when asked, and needs them then", "[nodes]") {
  const auto result = test::runPipeline(kNoisy + "  flipped: { type: AddNoise, in: { points: s }, params: { flip_probability: 1 } }\n");
  const auto truth = result.output("s").as<PointCloud>().vectors("normal");
  const auto flipped = result.output("flipped").as<PointCloud>().vectors("normal");
  for (std::size_t i = 0; i < truth.size(); ++i) CHECK(flipped[i] == -truth[i]);
  CHECK(result.output("noisy").as<PointCloud>().vectors("normal").data() == truth.data());
  // the truth of the normal is never perturbed: Compare measures against it
  CHECK(result.output("flipped").as<PointCloud>().vectors("truth.normal").data() == truth.data());

  const std::string error = test::runError(R"(pcflow: 1
nodes:
  line: { type: Line, params: { n: 20 } }
  noisy: { type: AddNoise, in: { points: line }, params: { normal_sigma: 0.1 } }
)");
  CHECK_THAT(error, Catch::Contains("need a `normal` column"));
}

TEST_CASE("AddNoise with direction normal moves each point along its normal only", "[nodes]") {
  const auto result = test::runPipeline(kNoisy + R"(  along: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.01, direction: normal, seed: 3 } }
)");
  const auto& truth = result.output("s").as<PointCloud>();
  const auto& along = result.output("along").as<PointCloud>();
  const auto& isotropic = result.output("noisy").as<PointCloud>();
  const double sigma = 0.01 * boundingBoxDiagonal(truth.positions());
  double sum = 0, largestTangential = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Vec3 d = along.positions()[i] - truth.positions()[i];
    const Vec3 normal = truth.vectors("normal")[i];
    sum += d.dot(normal) * d.dot(normal);
    largestTangential = std::max(largestTangential, (d - d.dot(normal) * normal).norm());
    // the same deviate as the isotropic noise's x (same seed)
    CHECK(d.dot(normal) == Approx(isotropic.positions()[i].x() - truth.positions()[i].x()).margin(1e-15));
  }
  CHECK(largestTangential < 1e-15);
  CHECK(std::sqrt(sum / static_cast<double>(truth.size())) == Approx(sigma).epsilon(5 * 0.005));
  // normals untouched
  CHECK(along.vectors("normal").data() == truth.vectors("normal").data());

  const std::string error = test::runError(R"(pcflow: 1
nodes:
  line: { type: Line, params: { n: 20 } }
  noisy: { type: AddNoise, in: { points: line }, params: { position_sigma: 0.1, direction: normal } }
)");
  CHECK_THAT(error, Catch::Contains("direction: normal needs a `normal` or `truth.normal` column"));
}
