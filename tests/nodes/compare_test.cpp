// Compare: survey eq. 58 and the RMS unoriented angle on hand-made clouds;
// the truth looked up as `truth.X`, the default columns and the status
// columns taken from what the estimate's producer declares.
#include <catch2/catch.hpp>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

// Compare of two bound clouds: no node produced the estimate.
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

// Compare of `estimate` as made by a node `Estimator` whose output declares
// `declared` (the columns it adds, their status roles), against a bound truth.
RunResult compareProduced(const PointCloud& estimate, const PortOptions& declared, const PointCloud& truth,
                          const std::string& params = "") {
  Registry registry;
  registerBuiltinNodes(registry);
  registry.add(NodeSpec("Estimator", "test: hands out a fixed estimate").output("points", typeOf<PointCloud>(), declared),
               [estimate](NodeContext& context) { context.set("points", estimate); });
  const Pipeline pipeline = loadPipelineText("pcflow: 1\nnodes:\n  e: { type: Estimator }\n  t: { type: Input }\n"
                                             "  c: { type: Compare, in: { estimate: e, truth: t }" + params + " }\n",
                                             registry);
  Runtime runtime(registry);
  RunOptions options{.useCache = false};
  options.bindings["t"] = Value::of(truth);
  return runtime.run(pipeline, options);
}

std::vector<std::string> columnsOf(const Table& table) {
  std::vector<std::string> names;
  for (std::size_t row = 0; row < table.rows().size(); ++row) names.push_back(std::get<std::string>(table.at(row, "column")));
  return names;
}

}  // namespace

TEST_CASE("Compare: RMSE of absolute values, unoriented angles, undefined counted apart", "[nodes]") {
  const PointCloud base(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  const PointCloud truth = base.with(Column::scalars("truth.kmin", {1, -2, 3, 4}))
                               .with(Column::vectors("truth.normal", {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}}));
  // |kmin| errors: 0 (sign ignored), 1, 0, undefined (status 2) -> sqrt(1/3)
  // normal angles: 0 (flipped: unoriented), 90, 45, undefined  -> sqrt((0 + 8100 + 2025) / 3)
  // The status columns have names Compare cannot know: the producer declares them.
  const PointCloud estimate = base.with(Column::scalars("kmin", {-1, 3, 3, 100}))
                                  .with(Column::vectors("normal", {{0, 0, -1}, {1, 0, 0}, {0, 1, 1}, {1, 0, 0}}))
                                  .with(Column::typed("kmin_fit", 1, std::vector<std::uint8_t>{0, 0, 0, 2}))
                                  .with(Column::typed("normal_fit", 1, std::vector<std::uint8_t>{0, 0, 0, 2}));
  const PortOptions declared{.adds = {"kmin", "normal", "kmin_fit", "normal_fit"},
                             .status = {{.column = "kmin_fit", .of = {"kmin"}}, {.column = "normal_fit", .of = {"normal"}}}};
  const RunResult result = compareProduced(estimate, declared, truth);
  REQUIRE(result.ok());
  const Table& table = result.output("c").as<Table>();
  REQUIRE(table.rows().size() == 2);  // the u8 status columns are not scored
  CHECK(std::get<std::string>(table.at(0, "column")) == "kmin");
  CHECK(table.number(0, "value") == Approx(std::sqrt(1.0 / 3)));
  CHECK(table.number(0, "evaluated") == 3);
  CHECK(table.number(0, "undefined") == 1);
  CHECK(std::get<std::string>(table.at(1, "metric")) == "rms_angle_deg");
  CHECK(table.number(1, "value") == Approx(std::sqrt((8100.0 + 2025.0) / 3)));
  CHECK(table.number(1, "undefined") == 1);
}

TEST_CASE("Compare: a status column grades only the columns its producer says it grades", "[nodes]") {
  const PointCloud base(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}});
  const PointCloud truth = base.with(Column::scalars("truth.kmin", {1, 1})).with(Column::scalars("truth.kmax", {2, 2}));
  const PointCloud estimate = base.with(Column::scalars("kmin", {1, 3}))
                                  .with(Column::scalars("kmax", {2, 4}))
                                  .with(Column::typed("fit", 1, std::vector<std::uint8_t>{0, 2}));
  const PortOptions declared{.adds = {"kmin", "kmax", "fit"}, .status = {{.column = "fit", .of = {"kmin"}}}};
  const RunResult produced = compareProduced(estimate, declared, truth);
  REQUIRE(produced.ok());
  const Table& table = produced.output("c").as<Table>();
  CHECK(table.number(0, "undefined") == 1);  // kmin: point 1 is undefined
  CHECK(table.number(0, "value") == 0);
  CHECK(table.number(1, "undefined") == 0);  // kmax: point 1 counts, |4| - |2| = 2
  CHECK(table.number(1, "value") == Approx(std::sqrt(2.0)));
  // a bound estimate has no producer to declare a status: nothing is guessed from names
  const RunResult bound = compare(estimate.with(Column::typed("curvature_status", 1, std::vector<std::uint8_t>{0, 2})),
                                  truth, ", params: { columns: [kmin] }");
  REQUIRE(bound.ok());
  CHECK(bound.output("c").as<Table>().number(0, "undefined") == 0);
}

TEST_CASE("Compare: the truth of X is truth.X, else X", "[nodes]") {
  const PointCloud base(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}});
  // the truth cloud's own `normal` is noisy input data; `truth.normal` is exact
  const PointCloud truth = base.with(Column::vectors("normal", {{1, 0, 0}, {1, 0, 0}}))
                               .with(Column::vectors("truth.normal", {{0, 0, 1}, {0, 0, 1}}))
                               .with(Column::scalars("kmin", {1, 2}));  // a scan's attached truth: no prefix
  const PointCloud estimate = base.with(Column::vectors("normal", {{0, 0, 1}, {0, 0, 1}})).with(Column::scalars("kmin", {1, 3}));
  const RunResult result = compare(estimate, truth, ", params: { columns: [normal, kmin] }");
  REQUIRE(result.ok());
  const Table& table = result.output("c").as<Table>();
  CHECK(table.number(0, "value") == 0);  // against truth.normal, not the noisy normal (90 degrees)
  CHECK(table.number(1, "value") == Approx(std::sqrt(0.5)));
  CHECK_THAT(compare(estimate.with(Column::scalars("kmax", {1, 1})), truth, ", params: { columns: [kmax] }").error(),
             Catch::Contains("column 'kmax' has no truth: the truth has neither `truth.kmax` nor `kmax`"));
}

TEST_CASE("Compare against Sample scores what the estimator estimated, not the truth it carries", "[nodes]") {
  // Sample's exact curvature flows through AddNoise and PCAFrame as truth.*;
  // PCAFrame adds normal, surface_variation and frame_status, and only the
  // normal has a truth: one row, not six curvature rows of error 0
  const RunResult pca = test::runPipeline(R"(pcflow: 1
nodes:
  sample: { type: Sample, params: { shape: torus, n: 3000, seed: 1 } }
  noisy: { type: AddNoise, in: { points: sample }, params: { position_sigma: 0.002, seed: 2 } }
  knn: { type: KNN, in: { points: noisy }, params: { k: 16 } }
  pca: { type: PCAFrame, in: { points: noisy, neighbors: knn } }
  errors: { type: Compare, in: { estimate: pca.points, truth: sample } }
)");
  const Table& normals = pca.output("errors").as<Table>();
  CHECK(columnsOf(normals) == std::vector<std::string>{"normal"});
  CHECK(normals.number(0, "value") > 1);  // noise of 0.2% of the diagonal over 16 neighbors: degrees, not 0

  // CurvatureEstimator estimates all seven, in the order it declares them
  const RunResult jet = test::runPipeline(R"(pcflow: 1
nodes:
  sample: { type: Sample, params: { shape: torus, n: 3000, seed: 1 } }
  knn: { type: KNN, in: { points: sample }, params: { k: 20 } }
  curvature: { type: CurvatureEstimator, in: { points: sample, neighbors: knn }, params: { method: Jet } }
  errors: { type: Compare, in: { estimate: curvature.points, truth: sample } }
)");
  CHECK(columnsOf(jet.output("errors").as<Table>()) ==
        std::vector<std::string>{"normal", "kmin", "kmax", "mean_curvature", "gauss_curvature", "dmin", "dmax"});
}

TEST_CASE("Compare of a bound estimate defaults to its columns but the truth it carries", "[nodes]") {
  const PointCloud base(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}});
  const PointCloud truth = base.with(Column::scalars("truth.kmin", {1, 1})).with(Column::scalars("truth.kmax", {2, 2}));
  // an estimate of kmin that still carries Sample's truth.kmax
  const PointCloud estimate = base.with(Column::scalars("kmin", {1, 2})).with(Column::scalars("truth.kmax", {2, 2}));
  const RunResult result = compare(estimate, truth);
  REQUIRE(result.ok());
  CHECK(columnsOf(result.output("c").as<Table>()) == std::vector<std::string>{"kmin"});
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
  // a producer's columns without a truth: the message names what it adds
  CHECK_THAT(compareProduced(two.with(Column::scalars("h", {1, 2})), {.adds = {"h"}}, two).error(),
             Catch::Contains("no column to compare: the estimate's producer adds [h]"));
}

TEST_CASE("Compare: distance rows, near-edge rows and the points moved too far", "[nodes]") {
  const PointCloud base(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  const PointCloud truth = base.with(Column::vectors("truth.normal", {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}}))
                               .with(Column::scalars("truth.edge_distance", {0, 0.5, 2, std::nan("")}));
  const double nan = std::nan("");
  // normals 0°, 90°, 0°, 45° off; distances 3, -4 (signed), NaN (a NaN point), 1
  const PointCloud estimate = base.with(Column::vectors("normal", {{0, 0, 1}, {1, 0, 0}, {0, 0, 2}, {1, 0, 1}}))
                                  .with(Column::scalars("surface_distance", {3, -4, nan, 1}))
                                  .with(Column::vectors("displacement", {{0, 0, 0.5}, {0, 0.2, 0}, {1, 1, 1}, {0, 0, 0}}));
  const RunResult result =
      compare(estimate, truth,
              ", params: { columns: [normal], distance: surface_distance, near_edges: 1, moved_beyond: 0.3 }");
  REQUIRE(result.ok());
  const Table& table = result.output("c").as<Table>();
  REQUIRE(table.rows().size() == 8);
  const auto row = [&](std::size_t i) {
    return std::get<std::string>(table.at(i, "column")) + " " + std::get<std::string>(table.at(i, "metric"));
  };
  CHECK(row(0) == "normal rms_angle_deg");
  CHECK(table.number(0, "value") == Approx(std::sqrt((90.0 * 90 + 45.0 * 45) / 4)));
  // near edges (edge distance < 1): points 0 and 1; a NaN edge distance is not near
  CHECK(row(1) == "normal rms_angle_deg_near_edges");
  CHECK(table.number(1, "value") == Approx(std::sqrt(90.0 * 90 / 2)));
  CHECK(table.number(1, "evaluated") == 2);
  CHECK(table.number(1, "skipped") == 2);
  CHECK(row(2) == "surface_distance rms");
  CHECK(table.number(2, "value") == Approx(std::sqrt((9.0 + 16 + 1) / 3)));
  CHECK(table.number(2, "undefined") == 1);
  CHECK(row(3) == "surface_distance rms_near_edges");
  CHECK(table.number(3, "value") == Approx(std::sqrt((9.0 + 16) / 2)));
  CHECK(row(4) == "surface_distance max");
  CHECK(table.number(4, "value") == 4);
  CHECK(row(5) == "surface_distance max_near_edges");
  CHECK(table.number(5, "value") == 4);
  CHECK(row(6) == "displacement moved_beyond");
  CHECK(table.number(6, "value") == 2);  // |(0, 0, 0.5)| and |(1, 1, 1)| exceed 0.3
  CHECK(table.number(6, "evaluated") == 4);
  CHECK(row(7) == "displacement moved_beyond_near_edges");
  CHECK(table.number(7, "value") == 1);

  // a scalar displacement (a move along the normal) counts by its absolute value
  const RunResult along = compare(base.with(Column::scalars("displacement", {-0.5, 0.1, 0.2, 0.4})), truth,
                                  ", params: { moved_beyond: 0.3 }");
  REQUIRE(along.ok());
  CHECK(along.output("c").as<Table>().rows().size() == 1);
  CHECK(along.output("c").as<Table>().number(0, "value") == 2);
}

TEST_CASE("Compare: the denoiser rows name what they miss", "[nodes]") {
  const PointCloud base(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}});
  const PointCloud truth = base.with(Column::vectors("truth.normal", {{0, 0, 1}, {0, 0, 1}}));
  const PointCloud estimate = base.with(Column::vectors("normal", {{0, 0, 1}, {0, 0, 1}}));
  CHECK_THAT(compare(estimate, truth, ", params: { distance: surface_distance }").error(),
             Catch::Contains("no scalar column 'surface_distance' (add it with SurfaceDistance"));
  CHECK_THAT(compare(estimate, truth, ", params: { near_edges: 2 spacing }").error(),
             Catch::Contains("near_edges needs the scalar column `truth.edge_distance` in the truth"));
  CHECK_THAT(compare(estimate, truth, ", params: { moved_beyond: 0.1 }").error(),
             Catch::Contains("moved_beyond needs the column `displacement`"));
}

// Found by the hostile review of the denoisers: a zero or negative length
// gave NaN rows (near_edges) or counted every point (moved_beyond).
TEST_CASE("Compare: near_edges and moved_beyond must be positive lengths", "[nodes]") {
  for (const std::string params : {"near_edges: 0", "near_edges: -1", "moved_beyond: -1 spacing", "moved_beyond: 0"}) {
    INFO(params);
    CHECK_THROWS_WITH(loadPipelineText("pcflow: 1\nnodes:\n  e: { type: Input }\n  t: { type: Input }\n"
                                       "  c: { type: Compare, in: { estimate: e, truth: t }, params: { " + params + " } }\n",
                                       test::testRegistry()),
                      Catch::Contains(params.substr(0, params.find(':'))));
  }
}
