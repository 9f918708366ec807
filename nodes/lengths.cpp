#include "pcflow/nodes/lengths.hpp"

#include <cstdio>
#include <stdexcept>

#include "pcflow/nodes/cloud_measures.hpp"

namespace pcflow::nodes {

static std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

double resolveLength(NodeContext& context, std::string_view name, const PointCloud& cloud,
                     const std::function<double()>& autoRule) {
  const Length length = context.length(name);
  const std::string param(name);
  double value = 0;
  switch (length.unit) {
    case LengthUnit::absolute:
      return length.value;
    case LengthUnit::pixels:
      throw std::logic_error("parameter '" + param + "' is in pixels: the caller converts it");
    case LengthUnit::spacing: {
      const double spacing = cloudSpacing(cloud);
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
      value = autoRule();
      break;
  }
  context.note(param, length.unit == LengthUnit::automatic ? shortNumber(value) + " (auto)"
                                                           : shortNumber(value) + " (" + length.text() + ")");
  return value;
}

}  // namespace pcflow::nodes
