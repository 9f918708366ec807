// Compare: survey eq. 58 and the RMS unoriented angle on hand-made clouds.
#include <catch2/catch.hpp>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

RunResult compare(const PointCloud& estimate, const PointCloud& truth, const std::string& params = "") {
  const Pipeline pipeline = loadPipelineText("pcflow: 1\nnodes:\n  e: { type: Input }\n  t: { type: Input }\n"
                                             "  c: { type: Compare, in: { estimate: e, truth: t }" + params + " }\n",
                                             test::testRegistry());
  Runtime runtime(test::testRegistry());
  RunOptions options;
  options.bindings["e"] = Value::of(estimate);
  options.bindings["t"] = Value::of(truth);
  return runtime.run(pipeline, options);
}

}  // namespace

TEST_CASE("Compare: RMSE of absolute values, unoriented angles, undefined counted apart", "[nodes]") {
  const PointCloud base(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  const PointCloud truth = base.with(Column::scalars("kmin", {1, -2, 3, 4}))
                               .with(Column::vectors("normal", {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}}));
  // |kmin| errors: 0 (sign ignored), 1, 0, undefined (status 2) -> sqrt(1/3)
  // normal angles: 0 (flipped: unoriented), 90, 45, undefined  -> sqrt((0 + 8100 + 2025) / 3)
  const PointCloud estimate = base.with(Column::scalars("kmin", {-1, 3, 3, 100}))
                                  .with(Column::vectors("normal", {{0, 0, -1}, {1, 0, 0}, {0, 1, 1}, {0, 0, 1}}))
                                  .with(Column::typed("frame_status", 1, std::vector<std::uint8_t>{0, 0, 0, 2}))
                                  .with(Column::typed("curvature_status", 1, std::vector<std::uint8_t>{0, 0, 0, 2}));
  const RunResult result = compare(estimate, truth);
  REQUIRE(result.ok());
  const Table& table = result.output("c").as<Table>();
  REQUIRE(table.rows().size() == 2);
  CHECK(std::get<std::string>(table.at(0, "column")) == "kmin");
  CHECK(table.number(0, "value") == Approx(std::sqrt(1.0 / 3)));
  CHECK(table.number(0, "evaluated") == 3);
  CHECK(table.number(0, "undefined") == 1);
  CHECK(std::get<std::string>(table.at(1, "metric")) == "rms_angle_deg");
  CHECK(table.number(1, "value") == Approx(std::sqrt((8100.0 + 2025.0) / 3)));
  CHECK(table.number(1, "undefined") == 1);
}

TEST_CASE("Compare: principal directions are skipped at umbilic points", "[nodes]") {
  const PointCloud base(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}});
  const PointCloud truth = base.with(Column::scalars("kmin", {1, 1})).with(Column::scalars("kmax", {1, 2}))
                               .with(Column::vectors("dmin", {{1, 0, 0}, {1, 0, 0}}));
  const PointCloud estimate = base.with(Column::vectors("dmin", {{0, 1, 0}, {1, 0, 0}}));
  const RunResult result = compare(estimate, truth, ", params: { columns: [dmin] }");
  REQUIRE(result.ok());
  const Table& table = result.output("c").as<Table>();
  CHECK(table.number(0, "value") == 0);
  CHECK(table.number(0, "skipped") == 1);
}

TEST_CASE("Compare refuses mismatched clouds and missing columns, naming them", "[nodes]") {
  const PointCloud two(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}});
  const PointCloud three(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  CHECK_THAT(compare(two, three, ", params: { columns: [normal] }").error(), Catch::Contains("estimate has 2 points, truth 3"));
  CHECK_THAT(compare(two, two, ", params: { columns: [normal] }").error(), Catch::Contains("column 'normal' is missing from the estimate"));
  CHECK_THAT(compare(two, two).error(), Catch::Contains("no column to compare"));
}
