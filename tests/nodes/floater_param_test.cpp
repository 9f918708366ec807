// FloaterParam as a node: Input -> KNN -> FloaterParam on a planar disc with
// its rim flagged, the `uv` column and the distortion table, the outer loop
// chosen among several boundary groups, and the errors bad input gets.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>

#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

constexpr double kPi = std::numbers::pi;

const char* kPipeline = R"(pcflow: 1
nodes:
  cloud: { type: Input, params: { columns: [boundary] } }
  knn: { type: KNN, in: { points: cloud }, params: { k: 12 } }
  param: { type: FloaterParam, in: { points: cloud, neighbors: knn }, params: PARAMS }
)";

std::string pipeline(const std::string& params) {
  std::string text = kPipeline;
  return text.replace(text.find("PARAMS"), 6, params);
}

// The unit disc in the plane z = 2: 48 rim points equally spaced on the unit
// circle (flagged), then 150 sunflower points within radius 0.9.
struct Disc {
  std::vector<Vec3> points;
  std::vector<std::uint8_t> boundary;
};

Disc disc() {
  Disc d;
  for (int k = 0; k < 48; ++k) {
    d.points.emplace_back(std::cos(2 * kPi * k / 48), std::sin(2 * kPi * k / 48), 2);
    d.boundary.push_back(1);
  }
  for (int i = 0; i < 150; ++i) {
    const double r = 0.9 * std::sqrt((i + 0.5) / 150), angle = i * kPi * (3 - std::sqrt(5.0));
    d.points.emplace_back(r * std::cos(angle), r * std::sin(angle), 2);
    d.boundary.push_back(0);
  }
  return d;
}

PointCloud cloudOf(const Disc& d) {
  return PointCloud(d.points).with(Column::typed("boundary", 1, d.boundary));
}

// The largest distance of uv from the best similarity image of (x, y).
double similarityResidual(Positions points, std::span<const double> uv) {
  double best = std::numeric_limits<double>::infinity();
  for (bool reflect : {false, true}) {
    const Eigen::Index n = Eigen::Index(points.size());
    Eigen::MatrixXcd design(n, 2);
    Eigen::VectorXcd target(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      design(i, 0) = std::complex<double>(points[i].x(), reflect ? -points[i].y() : points[i].y());
      design(i, 1) = 1;
      target(i) = std::complex<double>(uv[2 * i], uv[2 * i + 1]);
    }
    const Eigen::VectorXcd fit = design.colPivHouseholderQr().solve(target);
    best = std::min(best, (design * fit - target).cwiseAbs().maxCoeff());
  }
  return best;
}

}  // namespace

TEST_CASE("FloaterParam: a flagged planar disc gets a uv column on the unit disc, a similarity of the plane",
          "[nodes][floater]") {
  // shape-preserving weights reproduce a planar patch once its rim is on the
  // circle where a similarity puts it (floater_parameterization_test.cpp): to rounding
  const auto result = test::runPipeline(pipeline("{}"), {.bindings = {{"cloud", Value::of(cloudOf(disc()))}}});
  const auto& cloud = result.output("param", "points").as<PointCloud>();
  const Column& uv = cloud.column("uv");
  CHECK(uv.width() == 2);
  CHECK(uv.type() == ColumnType::f64);
  REQUIRE(uv.rows() == cloud.size());
  CHECK(cloud.has("boundary"));
  const auto values = uv.as<double>();
  for (std::size_t k = 0; k < 48; ++k) CHECK(std::hypot(values[2 * k], values[2 * k + 1]) == Approx(1).margin(1e-12));
  CHECK(similarityResidual(cloud.positions(), values) < 1e-10);

  const auto& table = result.output("param", "distortion").as<Table>();
  REQUIRE(table.rows().size() == 1);
  CHECK(table.number(0, "stretch") == Approx(1).margin(1e-9));
  CHECK(table.number(0, "flipped_triangles") == 0);
  CHECK(table.number(0, "triangles") > 198);
  CHECK(table.number(0, "negative_weights") == 0);
  CHECK(table.number(0, "unsurrounded") == 0);
  CHECK(result.record("param").warnings.empty());

  // LSCM: the same patch up to a similarity, the rim free
  const auto free = test::runPipeline(pipeline("{ boundary: free, weights: harmonic }"),
                                      {.bindings = {{"cloud", Value::of(cloudOf(disc()))}}});
  const auto& freeCloud = free.output("param", "points").as<PointCloud>();
  CHECK(similarityResidual(freeCloud.positions(), freeCloud.column("uv").as<double>()) < 1e-10);
}

TEST_CASE("FloaterParam: the largest connected group of boundary points is the outer loop", "[nodes][floater]") {
  // three flagged points next to the centre (a hole's rim, say) stay interior:
  // off the circle, where the plane's similarity puts them
  Disc d = disc();
  std::vector<std::size_t> inner;
  for (std::size_t i = 48; i < d.points.size() && inner.size() < 3; ++i)
    if (std::hypot(d.points[i].x(), d.points[i].y()) < 0.2) inner.push_back(i);
  REQUIRE(inner.size() == 3);
  for (std::size_t i : inner) d.boundary[i] = 1;
  const auto result = test::runPipeline(pipeline("{ weights: harmonic }"), {.bindings = {{"cloud", Value::of(cloudOf(d))}}});
  const auto& cloud = result.output("param", "points").as<PointCloud>();
  // and a warning says 3 flagged points were left out of the loop
  REQUIRE(result.record("param").warnings.size() == 1);
  CHECK_THAT(result.record("param").warnings[0], Catch::Contains("3 of the 51 boundary points"));
  const auto values = cloud.column("uv").as<double>();
  for (std::size_t i : inner) CHECK(std::hypot(values[2 * i], values[2 * i + 1]) < 0.25);
  CHECK(similarityResidual(cloud.positions(), values) < 1e-10);
}

TEST_CASE("FloaterParam: no boundary column, no flagged points, too few: clear errors", "[nodes][floater][bad_input]") {
  CHECK_THROWS_WITH(test::runError(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 500, seed: 1 } }
  knn: { type: KNN, in: { points: s }, params: { k: 12 } }
  param: { type: FloaterParam, in: { points: s, neighbors: knn } }
)"),
                    Catch::Contains("boundary"));

  Runtime runtime(test::testRegistry());
  const Pipeline loaded = loadPipelineText(pipeline("{}"), test::testRegistry());
  Disc none = disc();
  std::fill(none.boundary.begin(), none.boundary.end(), 0);
  const auto unflagged = runtime.run(loaded, {.useCache = false, .bindings = {{"cloud", Value::of(cloudOf(none))}}});
  CHECK_THAT(unflagged.error(), Catch::Contains("no point has a nonzero `boundary` flag"));

  Disc two = none;
  two.boundary[0] = two.boundary[1] = 1;
  const auto few = runtime.run(loaded, {.useCache = false, .bindings = {{"cloud", Value::of(cloudOf(two))}}});
  CHECK_THAT(few.error(), Catch::Contains("has 2 points; the outer loop needs at least 3"));
}
