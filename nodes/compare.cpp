// Compare: errors of estimated columns against ground truth (survey §6.5):
// RMSE of absolute values for scalars (eq. 58), RMS unoriented angle for
// vectors; undefined estimates are counted, never scored as zero error. For
// denoisers: the RMS and maximum of a distance to the true surface, the
// points moved too far, and every row again over the points near edges.
#include <cmath>
#include <optional>
#include <string_view>

#include "pcflow/geometry/metrics.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

namespace {

constexpr std::string_view kTruthPrefix = "truth.";
constexpr std::string_view kEdgeDistance = "truth.edge_distance";
constexpr std::string_view kDisplacement = "displacement";
constexpr std::string_view kNearEdgesSuffix = "_near_edges";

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
// None is an error unless other rows were asked for (`required` false).
std::vector<std::string> defaultColumns(const PointCloud& estimate, const PointCloud& truth, const PortSpec* producer,
                                        bool required) {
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
  if (names.empty() && required)
    throw std::runtime_error(
        "no column to compare: " +
        (producer ? "the estimate's producer adds [" + namesOf(producer->options.adds) + "]"
                  : "the estimate has [" + namesOf(candidates) + "]") +
        " and the truth has none of them (as `truth.X` or `X`, real, of the same width 1 or 3); name them in `columns`");
  return names;
}

// mask[i] != 0 where either mask flags point i (an empty mask flags none).
std::vector<std::uint8_t> unionOf(std::vector<std::uint8_t> mask, const std::vector<std::uint8_t>& other) {
  if (mask.empty()) return other;
  for (std::size_t i = 0; i < other.size(); ++i) mask[i] = mask[i] || other[i];
  return mask;
}

// The truth's `truth.edge_distance` (Sample's cube and rounded box).
std::span<const double> edgeDistances(const PointCloud& truth) {
  const Column* edges = truth.find(kEdgeDistance);
  if (!edges || edges->width() != 1)
    throw std::runtime_error("near_edges needs the scalar column `" + std::string(kEdgeDistance) +
                             "` in the truth (Sample gives it for the cube and the rounded box); the truth has: " +
                             namesOf(truth.columnNames()));
  return edges->values();
}

// Points that are not within `threshold` of an edge (a NaN distance is not near).
std::vector<std::uint8_t> farFromEdges(std::span<const double> edgeDistance, double threshold) {
  std::vector<std::uint8_t> far(edgeDistance.size());
  for (std::size_t i = 0; i < far.size(); ++i) far[i] = !(edgeDistance[i] < threshold);
  return far;
}

// The length of each point's `displacement` (width 3), or its absolute value (width 1).
std::vector<double> displacementLengths(const PointCloud& estimate) {
  const Column* displacement = estimate.find(kDisplacement);
  if (!displacement || (displacement->width() != 3 && displacement->width() != 1))
    throw std::runtime_error("moved_beyond needs the column `displacement` (width 3, or 1) in the estimate, as the "
                             "denoisers write it; the estimate has: " +
                             namesOf(estimate.columnNames()));
  std::vector<double> lengths(displacement->rows());
  if (displacement->width() == 1) {
    const auto values = displacement->values();
    lengths.assign(values.begin(), values.end());
  } else {
    const auto vectors = displacement->vec3();
    for (std::size_t i = 0; i < lengths.size(); ++i) lengths[i] = vectors[i].norm();
  }
  return lengths;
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
      .param(Param::text("distance").optional().doc(
          "a column of the estimate holding each point's distance to the true surface (SurfaceDistance's "
          "`surface_distance`): rows `rms` and `max` of its absolute values"))
      .param(Param::length("near_edges").optional().above(0).doc(
          "also score every row over the points whose `truth.edge_distance` (in the truth) is below this length, "
          "as metric `<metric>_near_edges`; `N spacing` is the truth cloud's spacing"))
      .param(Param::length("moved_beyond").optional().above(0).doc(
          "count the points whose `displacement` (in the estimate, as the denoisers write it) is longer than "
          "this length: row `displacement`, metric `moved_beyond`, the count as value; `N spacing` is the truth "
          "cloud's spacing"))
      .doc("The truth of column X is `truth.X` in the truth input (Sample's exact values), else `X` (a scan's "
           "file normals attached with AttachColumns). Scalars: RMSE of absolute values, sqrt(mean (|est| - "
           "|truth|)^2) (`rmse_abs`). Width-3 columns: RMS of the unoriented angle in [0°, 90°] "
           "(`rms_angle_deg`); `dmin`/`dmax` are skipped where the truth is umbilic (|kmax - kmin| < 1e-6). "
           "Points whose status column (the one the estimate's producer declares for X, e.g. PCAFrame's "
           "`frame_status` for `normal`) is 2 are counted as `undefined` and excluded, as are non-finite "
           "estimates and zero vectors. To score a denoiser, add the distance of its output to the true surface "
           "with SurfaceDistance and name it in `distance`; `near_edges` repeats each row over the points near "
           "the edges of Sample's cube or rounded box (`skipped` then counts the points farther away), and "
           "`moved_beyond` counts the points the denoiser moved too far. Those rows follow the column rows; "
           "each `_near_edges` row follows its row. Without these parameters the table is as before.");
}

static void runCompare(NodeContext& context) {
  const PointCloud& estimate = context.in<PointCloud>("estimate");
  const PointCloud& truth = context.in<PointCloud>("truth");
  const PortSpec* producer = context.producer("estimate");
  if (estimate.size() != truth.size())
    throw std::runtime_error("estimate has " + std::to_string(estimate.size()) + " points, truth " +
                             std::to_string(truth.size()) + "; Compare matches them point for point");
  const bool otherRows = context.hasParam("distance") || context.hasParam("moved_beyond");
  const std::vector<std::string> columns = context.hasParam("columns")
                                               ? context.texts("columns")
                                               : defaultColumns(estimate, truth, producer, !otherRows);
  // Points left out of the near-edge rows; unset without near_edges.
  std::optional<std::vector<std::uint8_t>> farMask;
  if (context.hasParam("near_edges")) {
    const std::span<const double> edges = edgeDistances(truth);
    farMask = farFromEdges(edges, resolveLength(context, "near_edges", truth));
  }

  Table table({"column", "metric", "value", "evaluated", "undefined", "skipped"});
  // One row, and its near-edge twin when asked, from a metric of a skip mask.
  const auto addRows = [&](const std::string& name, const std::string& metric, const auto& score,
                           const std::vector<std::uint8_t>& skip) {
    const auto add = [&](const std::string& label, const ErrorSummary& error) {
      table.addRow({name, label, error.value, static_cast<double>(error.evaluated),
                    static_cast<double>(error.undefined), static_cast<double>(error.skipped)});
    };
    add(metric, score(skip));
    if (farMask) add(metric + std::string(kNearEdgesSuffix), score(unionOf(skip, *farMask)));
  };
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
    const std::vector<std::uint8_t> undefined = undefinedMask(estimate, producer, name);
    if (estimated->width() == 1) {
      addRows(name, "rmse_abs", [&](const std::vector<std::uint8_t>& skip) {
        return rmseAbsolute(estimated->values(), expected->values(), undefined, skip);
      }, {});
    } else if (estimated->width() == 3) {
      addRows(name, "rms_angle_deg", [&](const std::vector<std::uint8_t>& skip) {
        return rmsAngleDegrees(estimated->vec3(), expected->vec3(), undefined, skip);
      }, skipMask(truth, name));
    } else {
      throw std::runtime_error("column '" + name + "' has width " + std::to_string(estimated->width()) +
                               "; Compare scores widths 1 and 3");
    }
  }
  if (context.hasParam("distance")) {
    const std::string& name = context.text("distance");
    const Column* distances = estimate.find(name);
    if (!distances || distances->width() != 1)
      throw std::runtime_error("distance: the estimate has no scalar column '" + name +
                               "' (add it with SurfaceDistance; the estimate has: " + namesOf(estimate.columnNames()) +
                               ")");
    const auto values = distances->values();
    addRows(name, "rms", [&](const std::vector<std::uint8_t>& skip) { return rmsMagnitude(values, skip); }, {});
    addRows(name, "max", [&](const std::vector<std::uint8_t>& skip) { return maxMagnitude(values, skip); }, {});
  }
  if (context.hasParam("moved_beyond")) {
    const std::vector<double> lengths = displacementLengths(estimate);
    const double threshold = resolveLength(context, "moved_beyond", truth);
    addRows(std::string(kDisplacement), "moved_beyond",
            [&](const std::vector<std::uint8_t>& skip) { return countAbove(lengths, threshold, skip); }, {});
  }
  context.set("table", std::move(table));
}

void addCompare(Registry& registry) { registry.add(compareSpec(), runCompare); }

}  // namespace pcflow::nodes
