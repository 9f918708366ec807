// OrientNormals: PCA normals of a sphere made outward by mst, toward a
// viewpoint, and the errors a pipeline can make.
#include <catch2/catch.hpp>

#include <cmath>

#include "pcflow/graph/point_cloud.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

// The fraction of `estimate` normals that point the way of `truth`'s.
double agreement(const PointCloud& estimate, const PointCloud& truth) {
  const auto a = estimate.vectors("normal"), b = truth.vectors("normal");
  std::size_t agree = 0;
  for (std::size_t i = 0; i < a.size(); ++i) agree += a[i].dot(b[i]) > 0 ? 1 : 0;
  return static_cast<double>(agree) / static_cast<double>(a.size());
}

const std::string kPipeline =
    "pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: torus, n: 10000, seed: 1 } }\n"
    "  knn: { type: KNN, in: { points: s } }\n"
    "  pca: { type: PCAFrame, in: { points: s, neighbors: knn } }\n"
    "  orient: { type: OrientNormals, in: { points: pca.points, neighbors: knn }, params: PARAMS }\n";

std::string withParams(const std::string& params) {
  std::string text = kPipeline;
  return text.replace(text.find("PARAMS"), 6, params);
}

}  // namespace

TEST_CASE("OrientNormals mst turns the PCA normals of a torus outward", "[nodes][orientation]") {
  const auto result = test::runPipeline(withParams("{ method: mst }"));
  const auto& truth = result.output("s").as<PointCloud>();
  const auto& pca = result.output("pca", "points").as<PointCloud>();
  const auto& oriented = result.output("orient").as<PointCloud>();
  CHECK(agreement(pca, truth) < 0.9);  // PCA normals have no sign to speak of
  CHECK(agreement(oriented, truth) == 1.0);
  CHECK(oriented.has("surface_variation"));  // the other columns pass through
}

TEST_CASE("OrientNormals scale_space orients the PCA normals of a noisy torus", "[nodes][orientation]") {
  const auto result = test::runPipeline(
      "pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: torus, n: 20000, seed: 1 } }\n"
      "  noisy: { type: AddNoise, in: { points: s }, params: { position_sigma: 0.005, seed: 2 } }\n"
      "  knn: { type: KNN, in: { points: noisy } }\n"
      "  pca: { type: PCAFrame, in: { points: noisy, neighbors: knn } }\n"
      "  orient: { type: OrientNormals, in: { points: pca.points }, params: { method: scale_space } }\n");
  const double agree = agreement(result.output("orient").as<PointCloud>(), result.output("s").as<PointCloud>());
  CHECK(std::max(agree, 1 - agree) >= 0.999);  // up to one global flip
  CHECK(!result.record("orient").notes.empty());
}

TEST_CASE("OrientNormals viewpoint turns every normal toward it", "[nodes][orientation]") {
  // seen from the torus's axis far above, the upper half faces up
  const auto result = test::runPipeline(withParams("{ method: viewpoint, viewpoint: [0, 0, 100] }"));
  const auto& oriented = result.output("orient").as<PointCloud>();
  const auto positions = oriented.positions();
  const auto normals = oriented.vectors("normal");
  for (std::size_t i = 0; i < positions.size(); ++i) CHECK(normals[i].dot(Vec3(0, 0, 100) - positions[i]) >= 0);
}

TEST_CASE("OrientNormals mst without neighbors, or seeded off the cloud, is a clear error", "[nodes][orientation][bad_input]") {
  const std::string noNeighbors =
      "pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: sphere, n: 500 } }\n"
      "  orient: { type: OrientNormals, in: { points: s } }\n";
  CHECK_THAT(test::runError(noNeighbors), Catch::Contains("needs the `neighbors` input"));
  CHECK_THAT(test::runError(withParams("{ seed: 20000 }")), Catch::Contains("seed 20000"));
}

TEST_CASE("RadiusGraph and OrientNormals on clouds of 2 and of 10 identical points: warnings and clear errors", "[nodes][orientation][bad_input]") {
  for (const std::vector<Vec3>& points :
       {std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}}, std::vector<Vec3>(10, Vec3(0.5, 0.5, 0.5))}) {
    INFO(points.size() << " points");
    const std::string pipeline =
        "pcflow: 1\nnodes:\n  cloud: { type: Input }\n"
        "  knn: { type: KNN, in: { points: cloud }, params: { k: 1 } }\n"
        "  pca: { type: PCAFrame, in: { points: cloud, neighbors: knn } }\n"
        "  mst: { type: OrientNormals, in: { points: pca.points, neighbors: knn } }\n"
        "  scale: { type: OrientNormals, in: { points: pca.points }, params: { method: scale_space, radius: 1 } }\n";
    const auto result = test::runPipeline(pipeline, {.bindings = {{"cloud", Value::of(PointCloud(points))}}});
    // no frame is defined, so nothing is oriented, and each node says so
    for (const char* node : {"mst", "scale"}) {
      INFO(node);
      REQUIRE(result.record(node).warnings.size() == 1);
      CHECK_THAT(result.record(node).warnings[0], Catch::Contains("have no normal to orient"));
      for (const Vec3& n : result.output(node).as<PointCloud>().vectors("normal")) CHECK(n == Vec3::Zero());
    }
  }
}

TEST_CASE("KNN, RadiusGraph and PCAFrame on 1 point, radius 0 and fully duplicated points", "[nodes][neighborhoods][bad_input]") {
  const std::string one =
      "pcflow: 1\nnodes:\n  cloud: { type: Input }\n  knn: { type: KNN, in: { points: cloud }, params: { k: 1 } }\n";
  Runtime runtime(test::testRegistry());
  const auto single = runtime.run(loadPipelineText(one, test::testRegistry()),
                                  {.useCache = false, .bindings = {{"cloud", Value::of(PointCloud(std::vector<Vec3>{{1, 2, 3}}))}}});
  CHECK_FALSE(single.ok());
  CHECK_THAT(single.error(), Catch::Contains("the cloud has 1"));

  // a load error, with its place in the text
  CHECK_THROWS_WITH(test::runError("pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: sphere, n: 100 } }\n"
                                   "  r: { type: RadiusGraph, in: { points: s }, params: { radius: 0 } }\n"),
                    Catch::Contains(":4:64") && Catch::Contains("'radius' must be > 0"));

  // every position 16 times: a point's 16 nearest neighbors are its own
  // copies, so no frame is defined and the orientation says so
  std::vector<Vec3> copies;
  for (int i = 0; i < 50; ++i)
    for (int c = 0; c < 16; ++c) copies.emplace_back(std::cos(0.1 * i), std::sin(0.1 * i), 0.01 * i * i);
  const std::string pipeline =
      "pcflow: 1\nnodes:\n  cloud: { type: Input }\n  knn: { type: KNN, in: { points: cloud }, params: { k: 15 } }\n"
      "  pca: { type: PCAFrame, in: { points: cloud, neighbors: knn } }\n"
      "  mst: { type: OrientNormals, in: { points: pca.points, neighbors: knn } }\n";
  const auto result = test::runPipeline(pipeline, {.bindings = {{"cloud", Value::of(PointCloud(copies))}}});
  for (double status : result.output("pca", "points").as<PointCloud>().scalars("frame_status")) CHECK(status == 2);
  for (const Vec3& n : result.output("mst").as<PointCloud>().vectors("normal")) CHECK(n == Vec3::Zero());
  CHECK_THAT(result.record("mst").warnings.at(0), Catch::Contains("have no normal to orient"));
}
