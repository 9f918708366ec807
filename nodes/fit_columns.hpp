// What the fitting nodes (PCAFrame, CurvatureEstimator, the robust and MLS
// nodes) share: the kernel choices of their schemas and the status column
// with its undefined-count warning.
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/graph/node_context.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

// The weight kernels' names (geometry/kernels.hpp), after `extra` choices.
std::vector<std::string> kernelChoices(std::vector<std::string> extra = {});

// A u8 column of the statuses (0 stable, 1 unstable, 2 undefined). When some
// are undefined, warns "N of M <what> are undefined (<consequence>)".
Column fitStatusColumn(NodeContext& context, std::string name, std::span<const FitStatus> status,
                       std::string_view what, std::string_view consequence);

}  // namespace pcflow::nodes
