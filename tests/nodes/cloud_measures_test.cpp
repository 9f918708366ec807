// nodes/cloud_measures.hpp: a cloud's spacing and diagonal are computed once
// per set of positions, whichever nodes and parameters ask for them, and
// nodes searching a cloud together share its k-d tree.
#include <catch2/catch.hpp>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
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

TEST_CASE("nodes searching one cloud at the same time share its k-d tree, which is not kept after", "[nodes][lengths]") {
  const PointCloud cloud(sampleShape({.shape = Shape::torus, .count = 3000, .seed = 4}).positions);
  const std::size_t before = nodes::cloudTreesBuilt();
  auto tree = nodes::cloudTree(cloud);
  // a cloud sharing the positions (a column added) gets the same tree while it is held
  CHECK(nodes::cloudTree(cloud.with(Column::scalars("h", std::vector<double>(cloud.size(), 1.0)))) == tree);
  CHECK(nodes::cloudTreesBuilt() - before == 1);
  CHECK(knnAll(*tree, {.k = 12}).indices == knnAll(cloud.positions(), {.k = 12}).indices);
  tree.reset();  // nobody holds it: the next user builds a new one
  CHECK(nodes::cloudTree(cloud) != nullptr);
  CHECK(nodes::cloudTreesBuilt() - before == 2);
}

TEST_CASE("KNN, RadiusGraph and CurvatureEstimator on a shared tree give the lists of their own", "[nodes][lengths]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: torus, n: 3000, seed: 4 } }
  knn: { type: KNN, in: { points: s }, params: { k: 12 } }
  balls: { type: RadiusGraph, in: { points: s }, params: { radius: 2 spacing } }
  grown: { type: RadiusGraph, in: { points: s }, params: { radius: 2 spacing, mode: grown, k_seed: 6 } }
  curvature: { type: CurvatureEstimator, in: { points: s }, params: { method: Mean, radius: 3 spacing } }
)");
  const PointCloud& sample = result.output("s").as<PointCloud>();
  CHECK(result.output("knn").as<Neighbors>().indices == knnAll(sample.positions(), {.k = 12}).indices);
  const double radius = 2 * nodes::cloudSpacing(sample);
  CHECK(result.output("balls").as<Neighbors>().indices == radiusAll(sample.positions(), radius).indices);
  CHECK(result.output("grown").as<Neighbors>().indices ==
        grownAll(sample.positions(), {.radius = radius, .kSeed = 6}).indices);
}
