// Crop on a grid whose answer is counted by hand: the rows a ball and a box
// keep, their `origin`, the rim's `boundary` flags, and the empty-crop error.
#include <catch2/catch.hpp>

#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

// The integer grid {-3..3}^2 at z = 0, with a column that names each row.
PointCloud grid() {
  std::vector<Vec3> points;
  std::vector<double> tag;
  for (int y = -3; y <= 3; ++y)
    for (int x = -3; x <= 3; ++x) {
      points.emplace_back(x, y, 0);
      tag.push_back(100 * y + x);
    }
  return PointCloud(points).with(Column::scalars("tag", tag));
}

std::string cropPipeline(const std::string& params) {
  return "pcflow: 1\nnodes:\n  cloud: { type: Input, params: { columns: [tag] } }\n"
         "  crop: { type: Crop, in: { points: cloud }, params: " + params + " }\n";
}

}  // namespace

TEST_CASE("Crop: a ball keeps the grid points within its radius, the rim flagged", "[nodes][crop]") {
  // |(x, y)| <= 2: the 13 points with x² + y² <= 4 (1 + 4 + 4 + 4 at radii 0, 1, √2, 2);
  // rim 0.5 flags those with |p| >= 1.5: the 4 at radius 2
  const auto result = test::runPipeline(cropPipeline("{ radius: 2, rim: 0.5 }"),
                                        {.bindings = {{"cloud", Value::of(grid())}}});
  const auto& cloud = result.output("crop").as<PointCloud>();
  REQUIRE(cloud.size() == 13);
  const auto origin = cloud.column("origin").as<std::int32_t>();
  const auto tag = cloud.scalars("tag");
  const auto boundary = cloud.column("boundary").as<std::uint8_t>();
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3& p = cloud.positions()[i];
    CHECK(p.norm() <= 2);
    CHECK(tag[i] == 100 * p.y() + p.x());               // each row keeps its own columns
    CHECK(origin[i] == int(7 * (p.y() + 3) + p.x() + 3));  // and names its input row
    CHECK(boundary[i] == (p.norm() >= 1.5 ? 1 : 0));
    flagged += boundary[i];
  }
  CHECK(flagged == 4);
  CHECK_FALSE(test::runPipeline(cropPipeline("{ radius: 2 }"), {.bindings = {{"cloud", Value::of(grid())}}})
                  .output("crop")
                  .as<PointCloud>()
                  .has("boundary"));
}

TEST_CASE("Crop: a box keeps the points inside it, border included", "[nodes][crop]") {
  // x in [-1, 2], y in [0, 3]: 4 x 4 points
  const auto result = test::runPipeline(cropPipeline("{ shape: box, min: [-1, 0, -1], max: [2, 3, 1], rim: 0.5 }"),
                                        {.bindings = {{"cloud", Value::of(grid())}}});
  const auto& cloud = result.output("crop").as<PointCloud>();
  REQUIRE(cloud.size() == 16);
  const auto boundary = cloud.column("boundary").as<std::uint8_t>();
  std::size_t flagged = 0;
  for (std::uint8_t b : boundary) flagged += b;
  CHECK(flagged == 12);  // the 4 x 4 square's perimeter: 16 - 2 x 2 inside
}

TEST_CASE("Crop: an empty region and a reversed box are errors", "[nodes][crop][bad_input]") {
  Runtime runtime(test::testRegistry());
  auto errorOf = [&](const std::string& params) {
    return runtime.run(loadPipelineText(cropPipeline(params), test::testRegistry()),
                       {.useCache = false, .bindings = {{"cloud", Value::of(grid())}}})
        .error();
  };
  CHECK_THAT(errorOf("{ center: [10, 0, 0], radius: 1 }"), Catch::Contains("no point of the 49 is inside the ball"));
  CHECK_THAT(errorOf("{ shape: box, min: [1, 0, 0], max: [0, 1, 1] }"), Catch::Contains("min must not exceed its max"));
}

TEST_CASE("Crop: a rim that flags every point, or none, is said", "[nodes][crop][bad_input]") {
  // a flat box (z from 0 to 0): every point lies on its z faces, so every one is within the rim
  const auto flat = test::runPipeline(cropPipeline("{ shape: box, min: [-2, -2, 0], max: [2, 2, 0], rim: 0.5 }"),
                                      {.bindings = {{"cloud", Value::of(grid())}}});
  REQUIRE(flat.record("crop").warnings.size() == 1);
  CHECK_THAT(flat.record("crop").warnings[0], Catch::Contains("every point") && Catch::Contains("flat one"));
  const auto fine = test::runPipeline(cropPipeline("{ radius: 2, rim: 0.5 }"), {.bindings = {{"cloud", Value::of(grid())}}});
  CHECK(fine.record("crop").warnings.empty());
}
