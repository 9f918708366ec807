// host_app: a C++ program that embeds the pcflow runtime. It adds its own
// node type (Scale) through the same Registry::add the built-in nodes use,
// runs a pipeline on a cloud it built in memory, reads the result back in
// memory and checks it against the answer it knows: a grid on the plane
// z = 0, scaled about the origin, is still on z = 0, so every PCA normal is
// ±(0, 0, 1). It also shows how a pipeline that does not validate is
// reported. Exit code 0 when every check passes, 1 otherwise.
#include <algorithm>
#include <cmath>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "pcflow/graph/node_context.hpp"
#include "pcflow/graph/node_spec.hpp"
#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/registry.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/runtime.hpp"

namespace {

using pcflow::PointCloud;
using pcflow::Vec3;

// ---- a host node type: schema + run function, as nodes/*.cpp write them

// Scale: every position multiplied by `factor`, about the origin. The other
// columns pass through untouched: a uniform positive scale leaves unit
// normals and indices valid.
pcflow::NodeSpec scaleSpec() {
  return pcflow::NodeSpec("Scale", "Positions multiplied by a factor, about the origin")
      .category("host")
      .version(1)  // bump whenever the output changes: it invalidates cached results
      .input("points", pcflow::typeOf<PointCloud>())
      .output("points", pcflow::typeOf<PointCloud>(), {.doc = "the scaled cloud; other columns unchanged"})
      .param(pcflow::Param::real("factor").def(2.0).above(0).doc("scale factor; positive, so orientation is kept"));
}

void runScale(pcflow::NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const double factor = context.real("factor");
  const pcflow::Positions positions = cloud.positions();
  const pcflow::ProgressFn progress = context.progress(positions.size());
  constexpr std::size_t block = 1 << 16;  // report progress, and notice a cancel, every 64k points
  std::vector<Vec3> scaled;
  scaled.reserve(positions.size());
  for (std::size_t begin = 0; begin < positions.size(); begin += block) {
    const std::size_t end = std::min(positions.size(), begin + block);
    for (std::size_t i = begin; i < end; ++i) scaled.push_back(factor * positions[i]);
    progress(end - begin);
  }
  context.set("points", cloud.withPositions(std::move(scaled)));
}

// ---- the pipeline and its input

// `cloud` is an Input: the host binds a value to it by node id. Declaring the
// columns the bound cloud carries lets the loader check the wiring (and
// report a node that needs a missing column) before anything runs.
constexpr const char* kPipeline = R"(pcflow: 1
name: host-demo
description: normals of a scaled plane, from a cloud the host application binds
params:
  factor: { default: 2, doc: scale applied before the normals are estimated }
nodes:
  cloud:  { type: Input, params: { columns: [origin] } }
  scaled: { type: Scale, in: { points: cloud }, params: { factor: "${factor}" } }
  knn:    { type: KNN, in: { points: scaled }, params: { k: 8 } }
  pca:    { type: PCAFrame, in: { points: scaled, neighbors: knn } }
)";

// Two mistakes: a misspelt parameter and a k out of range. The loader reports
// both at once, each with its line and column.
constexpr const char* kBadPipeline = R"(pcflow: 1
name: host-demo-typo
nodes:
  cloud:  { type: Input }
  scaled: { type: Scale, in: { points: cloud }, params: { factr: 2 } }
  knn:    { type: KNN, in: { points: scaled }, params: { k: 0 } }
)";

constexpr double kFactor = 2.5;  // overrides the pipeline's `factor` at load time, like `--set factor=2.5`
constexpr int kGridSide = 21;    // 21 x 21 points
constexpr double kSpacing = 0.1;

// A regular grid on the plane z = 0, away from the origin, with an `origin`
// column holding each point's index so the checks can match points by it.
PointCloud planeGrid() {
  std::vector<Vec3> positions;
  std::vector<std::int32_t> origin;
  for (int row = 0; row < kGridSide; ++row)
    for (int col = 0; col < kGridSide; ++col) {
      origin.push_back(static_cast<std::int32_t>(positions.size()));
      positions.emplace_back(1.0 + kSpacing * col, -1.0 + kSpacing * row, 0.0);
    }
  return PointCloud(std::move(positions)).with(pcflow::Column::typed("origin", 1, std::move(origin)));
}

// ---- checks

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

class Checks {
 public:
  void expect(bool passed, const std::string& what) {
    std::cout << (passed ? "ok   " : "FAIL ") << what << '\n';
    ++total_;
    failed_ += !passed;
  }
  int exitCode() const {
    if (failed_) std::cout << "host_app: " << failed_ << " of " << total_ << " checks failed\n";
    else std::cout << "host_app: all " << total_ << " checks passed\n";
    return failed_ ? 1 : 0;
  }

 private:
  int total_ = 0, failed_ = 0;
};

void checkResult(const PointCloud& input, const PointCloud& output, Checks& checks) {
  checks.expect(output.size() == input.size(), "output has " + std::to_string(output.size()) + " points");

  // Matched by the `origin` column: Scale, KNN and PCAFrame keep the order.
  const auto origin = output.column("origin").as<std::int32_t>();
  bool sameOrder = true;
  for (std::size_t i = 0; i < output.size(); ++i) sameOrder &= origin[i] == static_cast<std::int32_t>(i);
  checks.expect(sameOrder, "origin column passed through Scale and PCAFrame in order");

  // Positions: this repeats Scale's one multiplication per coordinate, so the
  // two agree exactly; 1e-15 relative leaves room for a compiler that fuses
  // operations differently.
  double worstPosition = 0;
  for (std::size_t i = 0; i < output.size(); ++i)
    worstPosition = std::max(worstPosition, (output.positions()[i] - kFactor * input.positions()[i]).norm() /
                                                (kFactor * input.positions()[i].norm()));
  checks.expect(worstPosition <= 1e-15, "positions scaled by " + number(kFactor) + " (worst relative error " +
                                            number(worstPosition) + ")");

  // Normals: every neighborhood lies exactly in z = 0, so its covariance has
  // no z part and the eigenvector of the smallest eigenvalue is ±z up to the
  // eigensolver's rounding, far below 1e-9.
  const Vec3 up(0, 0, 1);
  double worstNormal = 0;
  for (const Vec3& normal : output.vectors("normal"))
    worstNormal = std::max(worstNormal, std::min((normal - up).norm(), (normal + up).norm()));
  checks.expect(worstNormal <= 1e-9, "normals are ±z within 1e-9 (worst " + number(worstNormal) + ")");

  // 8 neighbors (the point included) on a grid are never collinear.
  const auto status = output.column("frame_status").as<std::uint8_t>();
  checks.expect(std::all_of(status.begin(), status.end(), [](std::uint8_t s) { return s == 0; }),
                "every frame is stable (frame_status 0)");
}

}  // namespace

int main() {
  try {
    pcflow::Registry registry;
    pcflow::registerBuiltinNodes(registry);
    registry.add(scaleSpec(), runScale);
    std::cout << "host_app: " << registry.typeNames().size() << " node types, Scale among them\n";

    const pcflow::Pipeline pipeline = pcflow::loadPipelineText(
        kPipeline, registry, {.overrides = {"factor=" + number(kFactor)}, .displayName = "host-demo"});
    const PointCloud grid = planeGrid();

    pcflow::Runtime runtime(registry);
    pcflow::RunOptions options;
    options.bindings["cloud"] = pcflow::Value::of(grid);
    const pcflow::RunResult result = runtime.run(pipeline, options);
    if (!result.ok()) {
      std::cerr << "host_app: the run failed: " << result.error() << '\n';
      return 1;
    }
    std::cout << "host_app: ran '" << pipeline.name << "' on " << grid.size() << " points:";
    for (const pcflow::NodeRecord& record : result.records())
      std::cout << ' ' << record.id << " (" << pcflow::outcomeName(record.outcome) << ')';
    std::cout << '\n';

    Checks checks;
    checkResult(grid, result.output("pca", "points").as<PointCloud>(), checks);

    // The runtime keeps its memory cache: the same cloud again computes nothing.
    const pcflow::RunResult again = runtime.run(pipeline, options);
    checks.expect(again.ok() && again.record("scaled").outcome == pcflow::NodeOutcome::memoryHit &&
                      again.record("pca").outcome == pcflow::NodeOutcome::memoryHit,
                  "a second run is served from the memory cache");

    try {
      pcflow::loadPipelineText(kBadPipeline, registry, {.displayName = "host-demo-typo"});
      checks.expect(false, "the bad pipeline is rejected");
    } catch (const pcflow::PipelineError& error) {
      std::cout << "host_app: caught PipelineError:\n";
      for (const pcflow::Diagnostic& diagnostic : error.diagnostics()) std::cout << "  " << diagnostic.text() << '\n';
      const auto& diagnostics = error.diagnostics();
      checks.expect(diagnostics.size() == 2, "the bad pipeline is rejected with both of its errors");
      checks.expect(std::any_of(diagnostics.begin(), diagnostics.end(),
                                [](const pcflow::Diagnostic& d) { return d.hint == "did you mean \"factor\"?"; }),
                    "the misspelt parameter gets a did-you-mean hint");
    }
    return checks.exitCode();
  } catch (const std::exception& error) {
    std::cerr << "host_app: error: " << error.what() << '\n';
    return 1;
  }
}
