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

TEST_CASE("a length in spacings on a cloud too small for a spacing names the node, the parameter and the remedy",
          "[nodes][lengths]") {
  // the spacing estimate needs 7 distinct points: 5 have none
  const std::string sample = "  s: { type: Sample, params: { shape: sphere, n: 5, seed: 1 } }\n";
  const std::string mls = test::runError("pcflow: 1\nnodes:\n" + sample + R"(  knn: { type: KNN, in: { points: s }, params: { k: 4 } }
  mls: { type: MLSProject, in: { points: s, neighbors: knn }, params: { radius: 1 spacing } }
)");
  CHECK_THAT(mls, Catch::Contains("'mls' (MLSProject)") && Catch::Contains("parameter 'radius' is '1 spacing'") &&
                      Catch::Contains("cloud of 5 points") &&
                      Catch::Contains("give 'radius' an absolute length or N diagonal"));
  const std::string graph = test::runError("pcflow: 1\nnodes:\n" + sample +
                                           "  g: { type: RadiusGraph, in: { points: s } }\n");
  CHECK_THAT(graph, Catch::Contains("'g' (RadiusGraph)") && Catch::Contains("parameter 'radius' is auto") &&
                        Catch::Contains("give 'radius' an absolute length or N diagonal"));
  const std::string denoise = test::runError("pcflow: 1\nnodes:\n" + sample + R"(  g: { type: RadiusGraph, in: { points: s }, params: { radius: 0.5 diagonal } }
  rd: { type: RobustDenoise, in: { points: s, neighbors: g } }
)");
  CHECK_THAT(denoise, Catch::Contains("'rd' (RobustDenoise)") && Catch::Contains("parameter 'sigma_g' is '1 spacing'") &&
                          Catch::Contains("give 'sigma_g' an absolute length or N diagonal"));
  // 10 points have a spacing: the defaults run
  const auto ten = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 10, seed: 1 } }
  g: { type: RadiusGraph, in: { points: s } }
  knn: { type: KNN, in: { points: s }, params: { k: 9 } }
  mls: { type: MLSProject, in: { points: s, neighbors: knn }, params: { radius: 2 spacing } }
)");
  CHECK(ten.output("mls").as<PointCloud>().size() == 10);
}
