// Turning a length parameter ("0.02", "2 spacing", "0.01 diagonal", "auto")
// into an absolute length for the cloud it applies to.
#pragma once
#include <functional>
#include <string_view>

#include "pcflow/graph/node_context.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

// The absolute value of length parameter `name` for `cloud`. `spacing`
// multiplies the cloud's mean spacing (geometry/neighborhoods/spacing.hpp), `diagonal`
// its bounding-box diagonal; `auto` calls autoRule. The value used is noted
// for --explain.
double resolveLength(NodeContext& context, std::string_view name, const PointCloud& cloud,
                     const std::function<double()>& autoRule = {});
// A length for a message or a note: 6 significant digits ("0.00208909", "1e-300").
std::string shortNumber(double value);
// "the spacing is S" after `lead`, for an error about a length too small;
// empty where the cloud's spacing is undefined (too few distinct points).
std::string spacingClause(const PointCloud& cloud, const std::string& lead);
// The same for a length given as a value (an item of a list parameter),
// noted and named in errors as `name`.
double resolveLength(NodeContext& context, const Length& length, std::string_view name, const PointCloud& cloud,
                     const std::function<double()>& autoRule = {});

}  // namespace pcflow::nodes
