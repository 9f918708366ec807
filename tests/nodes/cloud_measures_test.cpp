// nodes/cloud_measures.hpp: a cloud's spacing and diagonal are computed once
// per set of positions, whichever nodes and parameters ask for them.
#include <catch2/catch.hpp>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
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
