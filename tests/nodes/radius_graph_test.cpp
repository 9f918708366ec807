// RadiusGraph: the ball is radiusAll's, auto aims at target_neighbors, grown
// stays in its sheet, and PCAFrame reads its lists of any length.
#include <catch2/catch.hpp>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

std::string noteOf(const RunResult& result, const std::string& node, const std::string& key) {
  for (const auto& [name, value] : result.record(node).notes)
    if (name == key) return value;
  return {};
}

}  // namespace

TEST_CASE("RadiusGraph in ball mode gives radiusAll's lists", "[nodes][neighborhoods]") {
  const auto result = test::runPipeline(
      "pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: sphere, n: 3000, seed: 1 } }\n"
      "  r: { type: RadiusGraph, in: { points: s }, params: { radius: 0.1, max_neighbors: 20 } }\n");
  const auto& cloud = result.output("s").as<PointCloud>();
  const auto& lists = result.output("r").as<Neighbors>();
  const NeighborLists expected = radiusAll(cloud.positions(), 0.1, 20);
  CHECK(lists.indices == expected.indices);
  CHECK(lists.offsets == expected.offsets);
}

TEST_CASE("RadiusGraph radius auto holds about target_neighbors, and PCAFrame reads the lists", "[nodes][neighborhoods]") {
  const auto result = test::runPipeline(
      "pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: torus, n: 20000, seed: 2 } }\n"
      "  r: { type: RadiusGraph, in: { points: s }, params: { target_neighbors: 20 } }\n"
      "  pca: { type: PCAFrame, in: { points: s, neighbors: r } }\n");
  // 20 * 0.972^2 others (the spacing estimate's bias, spacing_test) plus the point itself
  CHECK(std::stod(noteOf(result, "r", "mean neighbors")) == Approx(19.9).epsilon(0.05));
  CHECK_THAT(noteOf(result, "r", "radius"), Catch::Contains("(auto)"));
  const auto& pca = result.output("pca", "points").as<PointCloud>();
  std::size_t stable = 0;
  for (double status : pca.scalars("frame_status")) stable += status == 0 ? 1 : 0;
  CHECK(stable == pca.size());
}

TEST_CASE("RadiusGraph grown stays in its sheet of a thin slab", "[nodes][neighborhoods]") {
  std::vector<Vec3> slab;
  for (double z : {0.0, 5.0})
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) slab.emplace_back(i, j, z);
  const std::string yaml =
      "pcflow: 1\nnodes:\n  cloud: { type: Input }\n"
      "  r: { type: RadiusGraph, in: { points: cloud }, params: { radius: 8, mode: MODE } }\n";
  auto crossings = [&](const std::string& mode) {
    std::string text = yaml;
    text.replace(text.find("MODE"), 4, mode);
    const auto result = test::runPipeline(text, {.bindings = {{"cloud", Value::of(PointCloud(slab))}}});
    const auto& lists = result.output("r").as<Neighbors>();
    std::size_t crossing = 0;
    for (std::size_t q = 0; q < slab.size(); ++q)
      for (Index p : lists.of(q)) crossing += slab[p].z() != slab[q].z() ? 1 : 0;
    return crossing;
  };
  CHECK(crossings("grown") == 0);
  CHECK(crossings("ball") > 0);
}

TEST_CASE("RadiusGraph radius auto on identical points is a clear error", "[nodes][neighborhoods][bad_input]") {
  const std::string pipeline =
      "pcflow: 1\nnodes:\n  cloud: { type: Input }\n  r: { type: RadiusGraph, in: { points: cloud } }\n";
  Runtime runtime(test::testRegistry());
  const auto result = runtime.run(loadPipelineText(pipeline, test::testRegistry()),
                                  {.useCache = false, .bindings = {{"cloud", Value::of(PointCloud(std::vector<Vec3>(10, Vec3::Zero())))}}});
  CHECK_FALSE(result.ok());
  CHECK_THAT(result.error(), Catch::Contains("same position") && Catch::Contains("spacing is undefined"));
}
