// Compare: errors of estimated columns against ground truth (survey §6.5):
// RMSE of absolute values for scalars (eq. 58), RMS unoriented angle for
// vectors; undefined estimates are counted, never scored as zero error.
#include <algorithm>
#include <cmath>

#include "pcflow/geometry/metrics.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

namespace {

bool isCurvatureColumn(const std::string& name) {
  static const std::vector<std::string> curvature = {"kmin", "kmax", "mean_curvature", "gauss_curvature", "dmin", "dmax"};
  return std::find(curvature.begin(), curvature.end(), name) != curvature.end();
}

// Points whose estimate the estimator itself declared undefined (status 2).
std::vector<std::uint8_t> undefinedMask(const PointCloud& estimate, const std::string& column) {
  const char* statusColumn = isCurvatureColumn(column) ? "curvature_status"
                             : estimate.has("frame_status") ? "frame_status"
                                                            : "curvature_status";
  std::vector<std::uint8_t> mask;
  if (!estimate.has(statusColumn)) return mask;
  const Column& status = estimate.column(statusColumn);
  mask.resize(status.rows());
  for (std::size_t i = 0; i < status.rows(); ++i) mask[i] = status.at(i) == 2;
  return mask;
}

// §6.5: principal directions are not scored on umbilic points, |k1 - k2| < 1e-6.
std::vector<std::uint8_t> skipMask(const PointCloud& truth, const std::string& column) {
  std::vector<std::uint8_t> mask;
  if ((column != "dmin" && column != "dmax") || !truth.has("kmin") || !truth.has("kmax")) return mask;
  const auto kmin = truth.scalars("kmin");
  const auto kmax = truth.scalars("kmax");
  mask.resize(kmin.size());
  for (std::size_t i = 0; i < kmin.size(); ++i) mask[i] = std::abs(kmax[i] - kmin[i]) < 1e-6;
  return mask;
}

std::vector<std::string> defaultColumns(const PointCloud& estimate, const PointCloud& truth) {
  std::vector<std::string> names;
  for (const auto& column : estimate.columns()) {
    const Column* other = truth.find(column.name());
    if (other && !column.integer() && other->width() == column.width() && (column.width() == 1 || column.width() == 3))
      names.push_back(column.name());
  }
  return names;
}

}  // namespace

static NodeSpec compareSpec() {
  return NodeSpec("Compare", "Errors of estimated columns against ground truth (survey §6.5, eq. 58)")
      .category("evaluation")
      .version(1)
      .input("estimate", typeOf<PointCloud>(), {.doc = "the estimated columns"})
      .input("truth", typeOf<PointCloud>(), {.doc = "the ground truth, point for point (same count and order)"})
      .output("table", typeOf<Table>(), {.doc = "one row per column: column, metric, value, evaluated, undefined, skipped"})
      .param(Param::texts("columns").optional().doc(
          "columns to compare (default: every real column of width 1 or 3 present in both)"))
      .doc("Scalars: RMSE of absolute values, sqrt(mean (|est| - |truth|)^2) (`rmse_abs`). Width-3 columns: RMS "
           "of the unoriented angle in [0°, 90°] (`rms_angle_deg`); `dmin`/`dmax` are skipped where the truth "
           "is umbilic (|kmax - kmin| < 1e-6). Points the estimator marks undefined (`frame_status` or "
           "`curvature_status` = 2) are counted as `undefined` and excluded.");
}

static void runCompare(NodeContext& context) {
  const PointCloud& estimate = context.in<PointCloud>("estimate");
  const PointCloud& truth = context.in<PointCloud>("truth");
  if (estimate.size() != truth.size())
    throw std::runtime_error("estimate has " + std::to_string(estimate.size()) + " points, truth " +
                             std::to_string(truth.size()) + "; Compare matches them point for point");
  const std::vector<std::string> columns =
      context.hasParam("columns") ? context.texts("columns") : defaultColumns(estimate, truth);
  if (columns.empty()) throw std::runtime_error("no column to compare: estimate and truth share none");

  Table table({"column", "metric", "value", "evaluated", "undefined", "skipped"});
  for (const std::string& name : columns) {
    for (const PointCloud* cloud : {&estimate, &truth})
      if (!cloud->has(name))
        throw std::runtime_error("column '" + name + "' is missing from the " + (cloud == &estimate ? "estimate" : "truth") +
                                 " (it has: " + [&] { std::string list; for (const auto& c : cloud->columnNames()) list += (list.empty() ? "" : ", ") + c; return list; }() + ")");
    const Column& estimated = estimate.column(name);
    const Column& expected = truth.column(name);
    if (estimated.width() != expected.width())
      throw std::runtime_error("column '" + name + "' has width " + std::to_string(estimated.width()) +
                               " in the estimate, " + std::to_string(expected.width()) + " in the truth");
    ErrorSummary error;
    std::string metric;
    if (estimated.width() == 1) {
      metric = "rmse_abs";
      error = rmseAbsolute(estimated.values(), expected.values(), undefinedMask(estimate, name));
    } else if (estimated.width() == 3) {
      metric = "rms_angle_deg";
      error = rmsAngleDegrees(estimated.vec3(), expected.vec3(), undefinedMask(estimate, name), skipMask(truth, name));
    } else {
      throw std::runtime_error("column '" + name + "' has width " + std::to_string(estimated.width()) +
                               "; Compare scores widths 1 and 3");
    }
    table.addRow({name, metric, error.value, static_cast<double>(error.evaluated), static_cast<double>(error.undefined),
                  static_cast<double>(error.skipped)});
  }
  context.set("table", std::move(table));
}

void addCompare(Registry& registry) { registry.add(compareSpec(), runCompare); }

}  // namespace pcflow::nodes
