// Sample as a node: the ground-truth columns the schema promises, exactly as
// the geometry function computes them, in the truth.* namespace.
#include <catch2/catch.hpp>

#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/registry.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/run_pipeline.hpp"

using namespace pcflow;

TEST_CASE("Sample writes positions and exact ground truth for each shape", "[nodes]") {
  for (const char* shape : {"sphere", "torus", "ellipsoid", "plane", "wave1", "wave2", "sharp"}) {
    INFO(shape);
    const auto result = test::runPipeline(std::string("pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: ") + shape +
                                          ", n: 500, seed: 4 } }\n");
    const auto& cloud = result.output("s").as<PointCloud>();
    // the truth under names no estimator writes; `normal` as input data, on the same buffer
    CHECK(cloud.columnNames() == std::vector<std::string>{"normal", "truth.dmax", "truth.dmin", "truth.gauss_curvature",
                                                          "truth.kmax", "truth.kmin", "truth.mean_curvature",
                                                          "truth.normal"});
    CHECK(cloud.vectors("normal").data() == cloud.vectors("truth.normal").data());
    const SampledShape expected = sampleShape({.shape = parseShape(shape), .count = 500, .seed = 4});
    CHECK(std::equal(expected.positions.begin(), expected.positions.end(), cloud.positions().begin()));
    CHECK(std::equal(expected.normal.begin(), expected.normal.end(), cloud.vectors("truth.normal").begin()));
    CHECK(std::equal(expected.dmin.begin(), expected.dmin.end(), cloud.vectors("truth.dmin").begin()));
    const auto kmin = cloud.scalars("truth.kmin"), kmax = cloud.scalars("truth.kmax"),
               h = cloud.scalars("truth.mean_curvature");
    CHECK(std::equal(expected.kmin.begin(), expected.kmin.end(), kmin.begin()));
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      CHECK(kmin[i] <= kmax[i]);
      CHECK(h[i] == Approx((kmin[i] + kmax[i]) / 2).margin(1e-12));
    }
  }
}

TEST_CASE("Sample's sphere radius reaches the ground truth: H = 1/R", "[nodes]") {
  const auto result = test::runPipeline("pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: sphere, radius: 2, n: 100 } }\n");
  for (double h : result.output("s").as<PointCloud>().scalars("truth.mean_curvature")) CHECK(h == Approx(0.5).epsilon(1e-12));
}

TEST_CASE("Sample's cube and rounded box add the edge distance, and the loader knows it", "[nodes]") {
  for (const char* shape : {"cube", "rounded_box"}) {
    INFO(shape);
    const auto result = test::runPipeline(std::string("pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: ") + shape +
                                          ", side: 3, rounding_radius: 0.4, n: 500, seed: 4 } }\n");
    const auto& cloud = result.output("s").as<PointCloud>();
    const SampledShape expected =
        sampleShape({.shape = parseShape(shape), .count = 500, .seed = 4, .boxSide = 3, .roundingRadius = 0.4});
    CHECK(std::equal(expected.positions.begin(), expected.positions.end(), cloud.positions().begin()));
    const auto edges = cloud.scalars("truth.edge_distance");
    CHECK(std::equal(expected.edgeDistance.begin(), expected.edgeDistance.end(), edges.begin(), edges.end()));
    CHECK(cloud.positions()[0].cwiseAbs().maxCoeff() == Approx(1.5));
  }
  // A node that needs truth.edge_distance is wired to the shapes that have it, checked before anything runs.
  Registry registry;
  registerBuiltinNodes(registry);
  registry.add(NodeSpec("NeedsEdges", "test").input("points", typeOf<PointCloud>(), {.needs = {"truth.edge_distance"}}),
               [](NodeContext&) {});
  const auto load = [&](const char* shape) {
    return loadPipelineText(std::string("pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: ") + shape +
                                " } }\n  n: { type: NeedsEdges, in: { points: s } }\n",
                            registry);
  };
  CHECK_NOTHROW(load("cube"));
  CHECK_THROWS_WITH(load("torus"), Catch::Contains("needs column 'truth.edge_distance'"));
}
