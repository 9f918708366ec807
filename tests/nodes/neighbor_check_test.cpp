// nodes/neighbor_check.hpp: every node that reads neighbor lists refuses
// lists built on other points than its `points` input.
#include <catch2/catch.hpp>

#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

constexpr const char* kMismatch =
    "the neighbor lists were built on other points than this node's `points` input (wire the same cloud into both)";

// A sphere and a torus of the same point count, and `neighbors` built on the sphere.
std::string sphereAndTorus(const std::string& neighbors, const std::string& consumer) {
  return "pcflow: 1\nnodes:\n"
         "  sphere: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }\n"
         "  torus: { type: Sample, params: { shape: torus, n: 2000, seed: 1 } }\n"
         "  nbrs: " + neighbors + "\n"
         "  use: " + consumer + "\n";
}

}  // namespace

TEST_CASE("Neighbor lists of a sphere fed with a torus of the same size are refused by every consumer",
          "[nodes][neighbors]") {
  // before the lists knew their cloud, PCAFrame ran on this wiring without a
  // word and gave normals 52 degrees off
  for (const char* neighbors : {"{ type: KNN, in: { points: sphere }, params: { k: 12 } }",
                                "{ type: RadiusGraph, in: { points: sphere }, params: { radius: 4 spacing } }"})
    for (const char* consumer :
         {"{ type: PCAFrame, in: { points: torus, neighbors: nbrs } }",
          "{ type: OrientNormals, in: { points: torus, neighbors: nbrs }, params: { method: mst } }",
          "{ type: CurvatureEstimator, in: { points: torus, neighbors: nbrs }, params: { method: Jet } }"}) {
      INFO(neighbors << " -> " << consumer);
      CHECK_THAT(test::runError(sphereAndTorus(neighbors, consumer)), Catch::Contains(kMismatch));
    }
}

TEST_CASE("Neighbor lists pass on the very positions they were built on, whichever cloud carries them",
          "[nodes][neighbors]") {
  // pca.points shares the sphere's positions; `again` recomputes equal ones
  // in a buffer of its own: both are the same points
  const RunResult result = test::runPipeline(R"(pcflow: 1
nodes:
  sphere: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }
  again: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }
  nbrs: { type: KNN, in: { points: sphere }, params: { k: 12 } }
  pca: { type: PCAFrame, in: { points: sphere, neighbors: nbrs } }
  orient: { type: OrientNormals, in: { points: pca.points, neighbors: nbrs }, params: { method: mst } }
  curvature: { type: CurvatureEstimator, in: { points: again, neighbors: nbrs }, params: { method: Jet } }
)");
  const Neighbors& neighbors = result.output("nbrs").as<Neighbors>();
  CHECK(neighbors.positions == result.output("sphere").as<PointCloud>().positionsDigest());
  CHECK(result.output("orient").as<PointCloud>().size() == 2000);
  CHECK(result.output("curvature").as<PointCloud>().size() == 2000);
}

TEST_CASE("Neighbor lists of moved points are refused: only identical positions pass", "[nodes][neighbors]") {
  // AddNoise moves every point by a tiny amount; the lists of the clean cloud are not its lists
  CHECK_THAT(test::runError(R"(pcflow: 1
nodes:
  sphere: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }
  noisy: { type: AddNoise, in: { points: sphere }, params: { position_sigma: 0.0001, seed: 2 } }
  nbrs: { type: KNN, in: { points: sphere }, params: { k: 12 } }
  pca: { type: PCAFrame, in: { points: noisy, neighbors: nbrs } }
)"),
             Catch::Contains(kMismatch));
  // and lists for another number of points say both counts
  CHECK_THAT(test::runError(R"(pcflow: 1
nodes:
  small: { type: Sample, params: { shape: sphere, n: 1000, seed: 1 } }
  large: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }
  nbrs: { type: KNN, in: { points: small }, params: { k: 12 } }
  pca: { type: PCAFrame, in: { points: large, neighbors: nbrs } }
)"),
             Catch::Contains(kMismatch) && Catch::Contains("they are for 1000 points, the cloud has 2000"));
}

TEST_CASE("Neighbor lists a host builds must name the cloud they were built on", "[nodes][neighbors]") {
  const Pipeline pipeline = loadPipelineText(R"(pcflow: 1
nodes:
  line: { type: Line, params: { n: 3 } }
  nbrs: { type: KNN, in: { points: line }, params: { k: 1 } }
  pca: { type: PCAFrame, in: { points: line, neighbors: nbrs } }
)",
                                             test::testRegistry());
  Neighbors lists;  // each of the three points its own only neighbor
  lists.offsets = {0, 1, 2, 3};
  lists.indices = {0, 1, 2};
  Runtime runtime(test::testRegistry());
  RunOptions options{.useCache = false};
  options.bindings["nbrs"] = Value::of(lists);
  CHECK_THAT(runtime.run(pipeline, options).error(), Catch::Contains("do not say which points they were built on"));

  // with the digest of the line's positions (x = value 0, y = i) they pass
  lists.positions = PointCloud(std::vector<Vec3>{{0, 0, 0}, {0, 1, 0}, {0, 2, 0}}).positionsDigest();
  options.bindings["nbrs"] = Value::of(lists);
  const RunResult result = runtime.run(pipeline, options);
  INFO(result.error());
  CHECK(result.ok());
}
