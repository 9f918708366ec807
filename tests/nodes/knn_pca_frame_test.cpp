// KNN and PCAFrame as nodes, on analytic ground truth.
#include <catch2/catch.hpp>

#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "support/run_pipeline.hpp"

using namespace pcflow;

TEST_CASE("KNN + PCAFrame: normals of a sphere within the sampling error", "[nodes]") {
  // 20000 uniform points on the unit sphere: spacing s = sqrt(4 pi / n) = 0.025,
  // 16 neighbours span r ~ 2.3 s; the PCA normal of a cap of radius r is off
  // by O(r^2) only through sampling asymmetry: a few degrees at most.
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 20000, seed: 2 } }
  knn: { type: KNN, in: { points: s }, params: { k: 16 } }
  pca: { type: PCAFrame, in: { points: s, neighbors: knn } }
)");
  const auto& neighbors = result.output("knn").as<Neighbors>();
  CHECK(neighbors.size() == 20000);
  CHECK(neighbors.of(7).size() == 16);
  CHECK(neighbors.of(7)[0] == 7);  // include_self: the point comes first

  const auto& cloud = result.output("pca", "points").as<PointCloud>();
  const auto normal = cloud.vectors("normal");
  const auto truth = result.output("s").as<PointCloud>().vectors("normal");
  double worst = 0;
  for (std::size_t i = 0; i < normal.size(); ++i) worst = std::max(worst, std::acos(std::min(1.0, std::abs(normal[i].dot(truth[i])))));
  CHECK(worst * 180 / 3.14159265358979 < 3.0);
  for (double status : cloud.scalars("frame_status")) CHECK(status == 0);
  const auto& frames = result.output("pca", "frames").as<Frames>();
  CHECK(frames.size() == 20000);
  CHECK(frames.normal[3] == normal[3]);
}

TEST_CASE("PCAFrame marks too-small neighborhoods and never passes NaN on", "[nodes]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  line: { type: Line, params: { n: 40 } }
  knn: { type: KNN, in: { points: line }, params: { k: 4 } }
  pca: { type: PCAFrame, in: { points: line, neighbors: knn } }
)");
  // collinear points: every frame is undefined, its normal zero
  const auto& cloud = result.output("pca", "points").as<PointCloud>();
  for (double status : cloud.scalars("frame_status")) CHECK(status == 2);
  for (const Vec3& n : cloud.vectors("normal")) CHECK(n == Vec3::Zero());
  CHECK_THAT(result.record("pca").warnings.at(0), Catch::Contains("40 of 40 frames are undefined"));
}

TEST_CASE("PCAFrame with an explicit radius in spacing units notes what it used", "[nodes]") {
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: plane, n: 4000, seed: 2 } }
  knn: { type: KNN, in: { points: s }, params: { k: 12 } }
  pca: { type: PCAFrame, in: { points: s, neighbors: knn }, params: { kernel: biweight, radius: 3 spacing } }
)");
  const auto& notes = result.record("pca").notes;
  REQUIRE(notes.size() == 2);
  CHECK(notes[0].first == "spacing");
  CHECK(notes[1].first == "radius");
  for (const Vec3& n : result.output("pca", "points").as<PointCloud>().vectors("normal"))
    CHECK(std::abs(n.z()) == Approx(1).margin(1e-12));
}

TEST_CASE("KNN: k must be smaller than the cloud", "[nodes]") {
  CHECK_THAT(test::runError("pcflow: 1\nnodes:\n  l: { type: Line, params: { n: 5 } }\n  k: { type: KNN, in: { points: l }, params: { k: 5 } }\n"),
             Catch::Contains("k = 5"));
}
