#include "pcflow/nodes/lengths.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "pcflow/nodes/cloud_measures.hpp"

namespace pcflow::nodes {

std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// The cloud's spacing for parameter `param`, or an error that says which
// parameter needed it and what to write instead: the estimate needs 7
// distinct points (geometry/neighborhoods/spacing.hpp), which a small cloud
// may not have.
static double spacingFor(const std::string& param, const std::string& written, const PointCloud& cloud) {
  try {
    return cloudSpacing(cloud);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("parameter '" + param + "' is " + written + ", but the spacing of this cloud of " +
                                std::to_string(cloud.size()) + " points is undefined (" + e.what() + "); give '" +
                                param + "' an absolute length or N diagonal");
  }
}

std::string spacingClause(const PointCloud& cloud, const std::string& lead) {
  try {
    return lead + "the spacing is " + shortNumber(cloudSpacing(cloud));
  } catch (const std::invalid_argument&) {
    return "";
  }
}

double resolveLength(NodeContext& context, std::string_view name, const PointCloud& cloud,
                     const std::function<double()>& autoRule) {
  return resolveLength(context, context.length(name), name, cloud, autoRule);
}

double resolveLength(NodeContext& context, const Length& length, std::string_view name, const PointCloud& cloud,
                     const std::function<double()>& autoRule) {
  const std::string param(name);
  double value = 0;
  switch (length.unit) {
    case LengthUnit::absolute:
      return length.value;
    case LengthUnit::pixels:
      throw std::logic_error("parameter '" + param + "' is in pixels: the caller converts it");
    case LengthUnit::spacing: {
      const double spacing = spacingFor(param, "'" + length.text() + "'", cloud);
      context.note("spacing", shortNumber(spacing));
      value = length.value * spacing;
      break;
    }
    case LengthUnit::diagonal: {
      const double diagonal = cloudDiagonal(cloud);
      context.note("diagonal", shortNumber(diagonal));
      value = length.value * diagonal;
      break;
    }
    case LengthUnit::automatic:
      if (!autoRule) throw std::logic_error("parameter '" + param + "' has no auto rule");
      // an auto rule measures the cloud: its spacing, for the nodes that have one
      try {
        value = autoRule();
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("parameter '" + param + "' is auto, which needs the cloud's spacing, undefined for " +
                                    std::to_string(cloud.size()) + " points (" + e.what() + "); give '" + param +
                                    "' an absolute length or N diagonal");
      }
      break;
  }
  context.note(param, length.unit == LengthUnit::automatic ? shortNumber(value) + " (auto)"
                                                           : shortNumber(value) + " (" + length.text() + ")");
  return value;
}

}  // namespace pcflow::nodes
