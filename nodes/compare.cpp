// Compare: errors of estimated columns against ground truth (survey §6.5):
// RMSE of absolute values for scalars (eq. 58), RMS unoriented angle for
// vectors; undefined estimates are counted, never scored as zero error.
#include <cmath>
#include <string_view>

#include "pcflow/geometry/metrics.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

namespace {

constexpr std::string_view kTruthPrefix = "truth.";

bool isTruthColumn(std::string_view name) { return name.starts_with(kTruthPrefix); }

// The truth of column `name`: `truth.name` (Sample's exact values), else
// `name` itself (a scan's file normals attached as truth).
const Column* truthOf(const PointCloud& truth, const std::string& name) {
  if (const Column* exact = truth.find(std::string(kTruthPrefix) + name)) return exact;
  return truth.find(name);
}

std::string namesOf(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  return list.empty() ? "none" : list;
}

// Points whose estimate the estimator itself declared undefined (status 2),
// read from the status column its producer declares for `column`.
std::vector<std::uint8_t> undefinedMask(const PointCloud& estimate, const PortSpec* producer, const std::string& column) {
  std::vector<std::uint8_t> mask;
  const std::string* statusColumn = producer ? producer->statusOf(column) : nullptr;
  if (!statusColumn || !estimate.has(*statusColumn)) return mask;
  const Column& status = estimate.column(*statusColumn);
  mask.resize(status.rows());
  for (std::size_t i = 0; i < status.rows(); ++i) mask[i] = status.at(i) == 2;
  return mask;
}

// §6.5: principal directions are not scored on umbilic points, |k1 - k2| < 1e-6.
std::vector<std::uint8_t> skipMask(const PointCloud& truth, const std::string& column) {
  std::vector<std::uint8_t> mask;
  if (column != "dmin" && column != "dmax") return mask;
  const Column* kminColumn = truthOf(truth, "kmin");
  const Column* kmaxColumn = truthOf(truth, "kmax");
  if (!kminColumn || !kmaxColumn || kminColumn->width() != 1 || kmaxColumn->width() != 1) return mask;
  const auto kmin = kminColumn->values();
  const auto kmax = kmaxColumn->values();
  mask.resize(kmin.size());
  for (std::size_t i = 0; i < kmin.size(); ++i) mask[i] = std::abs(kmax[i] - kmin[i]) < 1e-6;
  return mask;
}

// The columns the estimate's producer says it adds (what it estimated), or,
// for a bound estimate, every column but the truth it carries along; of
// those, the real columns of width 1 or 3 that have a truth of that width.
std::vector<std::string> defaultColumns(const PointCloud& estimate, const PointCloud& truth, const PortSpec* producer) {
  std::vector<std::string> candidates;
  if (producer)
    candidates = producer->options.adds;
  else
    for (const auto& name : estimate.columnNames())
      if (!isTruthColumn(name)) candidates.push_back(name);
  std::vector<std::string> names;
  for (const auto& name : candidates) {
    const Column* column = estimate.find(name);
    const Column* other = truthOf(truth, name);
    if (column && other && !column->integer() && other->width() == column->width() &&
        (column->width() == 1 || column->width() == 3))
      names.push_back(name);
  }
  if (names.empty())
    throw std::runtime_error(
        "no column to compare: " +
        (producer ? "the estimate's producer adds [" + namesOf(producer->options.adds) + "]"
                  : "the estimate has [" + namesOf(candidates) + "]") +
        " and the truth has none of them (as `truth.X` or `X`, real, of the same width 1 or 3); name them in `columns`");
  return names;
}

}  // namespace

static NodeSpec compareSpec() {
  return NodeSpec("Compare", "Errors of estimated columns against ground truth (survey §6.5, eq. 58)")
      .category("evaluation")
      .version(2)
      .input("estimate", typeOf<PointCloud>(), {.doc = "the estimated columns"})
      .input("truth", typeOf<PointCloud>(),
             {.doc = "the ground truth, point for point (same count and order): of column X, `truth.X`, else `X`"})
      .output("table", typeOf<Table>(), {.doc = "one row per column: column, metric, value, evaluated, undefined, skipped"})
      .param(Param::texts("columns").optional().doc(
          "columns of the estimate to compare (default: those its producer adds, when they have a truth; for a "
          "bound estimate, every column but `truth.*` that has one)"))
      .doc("The truth of column X is `truth.X` in the truth input (Sample's exact values), else `X` (a scan's "
           "file normals attached with AttachColumns). Scalars: RMSE of absolute values, sqrt(mean (|est| - "
           "|truth|)^2) (`rmse_abs`). Width-3 columns: RMS of the unoriented angle in [0°, 90°] "
           "(`rms_angle_deg`); `dmin`/`dmax` are skipped where the truth is umbilic (|kmax - kmin| < 1e-6). "
           "Points whose status column (the one the estimate's producer declares for X, e.g. PCAFrame's "
           "`frame_status` for `normal`) is 2 are counted as `undefined` and excluded, as are non-finite "
           "estimates and zero vectors.");
}

static void runCompare(NodeContext& context) {
  const PointCloud& estimate = context.in<PointCloud>("estimate");
  const PointCloud& truth = context.in<PointCloud>("truth");
  const PortSpec* producer = context.producer("estimate");
  if (estimate.size() != truth.size())
    throw std::runtime_error("estimate has " + std::to_string(estimate.size()) + " points, truth " +
                             std::to_string(truth.size()) + "; Compare matches them point for point");
  const std::vector<std::string> columns =
      context.hasParam("columns") ? context.texts("columns") : defaultColumns(estimate, truth, producer);

  Table table({"column", "metric", "value", "evaluated", "undefined", "skipped"});
  for (const std::string& name : columns) {
    const Column* estimated = estimate.find(name);
    const Column* expected = truthOf(truth, name);
    if (!estimated)
      throw std::runtime_error("column '" + name + "' is missing from the estimate (it has: " +
                               namesOf(estimate.columnNames()) + ")");
    if (!expected)
      throw std::runtime_error("column '" + name + "' has no truth: the truth has neither `truth." + name + "` nor `" +
                               name + "` (it has: " + namesOf(truth.columnNames()) + ")");
    if (estimated->width() != expected->width())
      throw std::runtime_error("column '" + name + "' has width " + std::to_string(estimated->width()) +
                               " in the estimate, " + std::to_string(expected->width()) + " in the truth ('" +
                               expected->name() + "')");
    ErrorSummary error;
    std::string metric;
    if (estimated->width() == 1) {
      metric = "rmse_abs";
      error = rmseAbsolute(estimated->values(), expected->values(), undefinedMask(estimate, producer, name));
    } else if (estimated->width() == 3) {
      metric = "rms_angle_deg";
      error = rmsAngleDegrees(estimated->vec3(), expected->vec3(), undefinedMask(estimate, producer, name),
                              skipMask(truth, name));
    } else {
      throw std::runtime_error("column '" + name + "' has width " + std::to_string(estimated->width()) +
                               "; Compare scores widths 1 and 3");
    }
    table.addRow({name, metric, error.value, static_cast<double>(error.evaluated), static_cast<double>(error.undefined),
                  static_cast<double>(error.skipped)});
  }
  context.set("table", std::move(table));
}

void addCompare(Registry& registry) { registry.add(compareSpec(), runCompare); }

}  // namespace pcflow::nodes
