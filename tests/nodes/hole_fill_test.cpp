// HoleDetect and MLSHoleFill as nodes: a plane with a round hole filled on
// the plane, the same up to scale at 1000 times the size, the table and the
// `filled` column; and what bad wiring and odd input get (unoriented
// normals at load time, a huge hole id, a ring too thin, rims with no room,
// a cloud at one point, weak_angle above angle, a cloud filled twice).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

const char* kFill = R"(pcflow: 1
nodes:
  cloud: { type: Input, params: { columns: [normal] } }
  knn: { type: KNN, in: { points: cloud }, params: { k: 32 } }
  detect: { type: HoleDetect, in: { points: cloud, neighbors: knn }, params: DETECT }
  fill: { type: MLSHoleFill, in: { points: detect.points, neighbors: knn }, params: FILL }
)";

std::string fillPipeline(const std::string& detect = "{ max_hole_diameter: 0.5 }", const std::string& fill = "{}") {
  std::string text = kFill;
  text.replace(text.find("DETECT"), 6, detect);
  return text.replace(text.find("FILL"), 4, fill);
}

// Sample's plane (20,000 points on [-1, 1]^2, normals +z) without the disc of
// radius 0.1 about (0.3, 0.2), every coordinate times `scale`.
PointCloud holedPlane(double scale = 1) {  // with an `origin` column, as a denoiser's output has
  const SampledShape plane = sampleShape({.shape = Shape::plane, .count = 20000, .seed = 3});
  std::vector<Vec3> points, normals;
  for (std::size_t i = 0; i < plane.positions.size(); ++i) {
    if ((plane.positions[i] - Vec3(0.3, 0.2, 0)).norm() < 0.1) continue;
    points.push_back(scale * plane.positions[i]);
    normals.push_back(plane.normal[i]);
  }
  std::vector<double> origin(points.size());
  for (std::size_t i = 0; i < origin.size(); ++i) origin[i] = double(i);
  return PointCloud(points).with(Column::vectors("normal", normals)).with(Column::scalars("origin", origin));
}

RunResult run(const std::string& yaml, const PointCloud& cloud) {
  return test::runPipeline(yaml, {.bindings = {{"cloud", Value::of(cloud)}}});
}

std::vector<Vec3> newPoints(const PointCloud& cloud) {
  std::vector<Vec3> added;
  const Column& filled = cloud.column("filled");
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (filled.at(i) == 1) added.push_back(cloud.positions()[i]);
  return added;
}

bool anyContains(const std::vector<std::string>& lines, const std::string& text) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

}  // namespace

TEST_CASE("HoleDetect -> MLSHoleFill fills a plane's hole on the plane, the same up to scale", "[nodes][holes]") {
  const PointCloud holed = holedPlane();
  const auto result = run(fillPipeline(), holed);
  const auto& filled = result.output("fill", "points").as<PointCloud>();
  const std::vector<Vec3> added = newPoints(filled);
  REQUIRE(added.size() > 100);
  CHECK(filled.size() == holed.size() + added.size());
  CHECK_FALSE(filled.has("origin"));  // a new point has no raw point
  for (const Vec3& p : added) {
    CHECK(std::abs(p.z()) < 1e-9);
    CHECK((p - Vec3(0.3, 0.2, 0)).norm() < 0.1 + 0.014);
  }
  const auto normals = filled.vectors("normal");
  CHECK(std::all_of(normals.begin() + std::ptrdiff_t(holed.size()), normals.end(),
                    [](const Vec3& n) { return n.z() > 0.999; }));
  const auto& table = result.output("fill", "holes").as<Table>();
  REQUIRE(table.rows().size() == 1);
  CHECK(table.number(0, "hole") == 1);
  CHECK(table.number(0, "added") == double(added.size()));
  CHECK(std::get<std::string>(table.at(0, "problem")).empty());

  // 1000 times larger (a scan in mm): the same points, 1000 times larger
  const auto large = run(fillPipeline("{ max_hole_diameter: 500 }"), holedPlane(1000));
  const std::vector<Vec3> addedLarge = newPoints(large.output("fill", "points").as<PointCloud>());
  REQUIRE(addedLarge.size() == added.size());
  for (std::size_t k = 0; k < added.size(); ++k) CHECK((addedLarge[k] / 1000 - added[k]).norm() < 1e-9);
}

TEST_CASE("MLSHoleFill refuses PCA normals without OrientNormals at load time", "[nodes][holes][bad_input]") {
  CHECK_THROWS_WITH(loadPipelineText(R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }
  knn: { type: KNN, in: { points: s }, params: { k: 32 } }
  pca: { type: PCAFrame, in: { points: s, neighbors: knn } }
  detect: { type: HoleDetect, in: { points: pca.points, neighbors: knn } }
  fill: { type: MLSHoleFill, in: { points: detect.points, neighbors: knn } }
)",
                                     test::testRegistry()),
                    Catch::Contains("oriented") && Catch::Contains("OrientNormals"));
}

TEST_CASE("MLSHoleFill groups rims by the hole ids present and says when a ring is too thin", "[nodes][holes][bad_input]") {
  // one rim numbered 3,000,000 (an id from elsewhere): one row, that id, at once
  const PointCloud holed = holedPlane();
  const auto detected = run(fillPipeline(), holed).output("detect", "points").as<PointCloud>();
  std::vector<std::int32_t> ids(detected.size(), 0);
  const auto marks = detected.scalars("hole_id");
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = marks[i] == 1 ? 3000000 : 0;
  const PointCloud renumbered = detected.with(Column::typed("hole_id", 1, ids));
  const auto result = test::runPipeline(R"(pcflow: 1
nodes:
  cloud: { type: Input, params: { columns: [normal, boundary, hole_id] } }
  knn: { type: KNN, in: { points: cloud }, params: { k: 32 } }
  fill: { type: MLSHoleFill, in: { points: cloud, neighbors: knn } }
)",
                                        {.bindings = {{"cloud", Value::of(renumbered)}}});
  const auto& table = result.output("fill", "holes").as<Table>();
  REQUIRE(table.rows().size() == 1);
  CHECK(table.number(0, "hole") == 3000000);
  CHECK(table.number(0, "added") > 100);

  // a ring 1 spacing wide: a warning saying so, nothing added
  const auto thin = run(fillPipeline("{ max_hole_diameter: 0.5 }", "{ ring_width: 1 spacing }"), holed);
  CHECK(anyContains(thin.record("fill").warnings, "too thin"));
  CHECK(newPoints(thin.output("fill", "points").as<PointCloud>()).empty());
}

TEST_CASE("MLSHoleFill on a cloud filled before keeps its new points flagged", "[nodes][holes]") {
  const auto once = run(fillPipeline(), holedPlane());
  const PointCloud& first = once.output("fill", "points").as<PointCloud>();
  const std::size_t added = newPoints(first).size();
  const auto twice = run(fillPipeline(), first.without("boundary").without("hole_id"));
  CHECK(newPoints(twice.output("fill", "points").as<PointCloud>()).size() >= added);
}

TEST_CASE("HoleDetect: one position, weak_angle above angle", "[nodes][holes][bad_input]") {
  const PointCloud same = PointCloud(std::vector<Vec3>(50, Vec3(1, 2, 3)))
                              .with(Column::vectors("normal", std::vector<Vec3>(50, Vec3::UnitZ())));
  const Pipeline pipeline = loadPipelineText(R"(pcflow: 1
nodes:
  cloud: { type: Input, params: { columns: [normal] } }
  knn: { type: KNN, in: { points: cloud }, params: { k: 8 } }
  detect: { type: HoleDetect, in: { points: cloud, neighbors: knn } }
)",
                                             test::testRegistry());
  Runtime runtime(test::testRegistry());
  const RunResult result = runtime.run(pipeline, {.useCache = false, .bindings = {{"cloud", Value::of(same)}}});
  CHECK_THAT(result.error(), Catch::Contains("one position"));

  // angle lowered alone: weak_angle follows it, with a note
  const auto clamped = run(fillPipeline("{ max_hole_diameter: 0.5, angle: 100 }"), holedPlane());
  const auto notes = clamped.record("detect").notes;
  CHECK(std::any_of(notes.begin(), notes.end(), [](const auto& n) { return n.first == "weak_angle"; }));
}
