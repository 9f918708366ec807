// nodes/cloud_measures.hpp: a cloud's spacing and diagonal are computed once
// per set of positions, and its k-d tree built once, whichever nodes and
// parameters ask for them.
#include <catch2/catch.hpp>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/nodes/cloud_measures.hpp"
#include "support/run_pipeline.hpp"

using namespace pcflow;

TEST_CASE("the spacing of one cloud is estimated once for every length that uses it", "[nodes][lengths]") {
  // AddNoise reads two lengths in spacings; the KNN-free RadiusGraph a third,
  // all of the same sample: one estimate.
  const std::size_t before = nodes::cloudMeasuresComputed();
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 3000, seed: 4 } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.1 spacing, outlier_sigma: 2 spacing, outlier_probability: 0.01 } }
  balls: { type: RadiusGraph, in: { points: s }, params: { radius: 2 spacing } }
)");
  CHECK(nodes::cloudMeasuresComputed() - before == 1);
  // the remembered value is the estimate itself, and another cloud gets its own
  const PointCloud& sample = result.output("s").as<PointCloud>();
  CHECK(nodes::cloudSpacing(sample) == estimateSpacing(sample.positions()));
  CHECK(nodes::cloudMeasuresComputed() - before == 1);
  const PointCloud& noisy = result.output("noisy").as<PointCloud>();
  CHECK(nodes::cloudDiagonal(noisy) == boundingBoxDiagonal(noisy.positions()));
  CHECK(nodes::cloudMeasuresComputed() - before == 2);
}

TEST_CASE("the k-d tree of one cloud is built once for every node that searches it", "[nodes][lengths]") {
  // KNN, a ball and a grown RadiusGraph and CurvatureEstimator's own balls all
  // search the sample: one tree; the noisy cloud's KNN builds its own.
  const std::size_t before = nodes::cloudTreesBuilt();
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: torus, n: 3000, seed: 4 } }
  knn: { type: KNN, in: { points: s }, params: { k: 12 } }
  balls: { type: RadiusGraph, in: { points: s }, params: { radius: 2 spacing } }
  grown: { type: RadiusGraph, in: { points: s }, params: { radius: 2 spacing, mode: grown, k_seed: 6 } }
  curvature: { type: CurvatureEstimator, in: { points: s }, params: { method: Mean, radius: 3 spacing } }
  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.1 spacing } }
  noisy_knn: { type: KNN, in: { points: noisy }, params: { k: 12 } }
)");
  CHECK(nodes::cloudTreesBuilt() - before == 2);
  // the shared tree gives the lists a tree of their own would
  const PointCloud& sample = result.output("s").as<PointCloud>();
  CHECK(result.output("knn").as<Neighbors>().indices == knnAll(sample.positions(), {.k = 12}).indices);
  const double radius = 2 * nodes::cloudSpacing(sample);
  CHECK(result.output("balls").as<Neighbors>().indices == radiusAll(sample.positions(), radius).indices);
  CHECK(result.output("grown").as<Neighbors>().indices ==
        grownAll(sample.positions(), {.radius = radius, .kSeed = 6}).indices);
}
