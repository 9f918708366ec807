// Sample's shape and its parameters, declared once for every node that
// names an analytic shape: Sample draws points on it, SurfaceDistance
// measures points against it, so the two read the same names.
#pragma once
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/graph/node_context.hpp"
#include "pcflow/graph/node_spec.hpp"

namespace pcflow::nodes {

// The `shape` choice (every Sample shape), without a default.
Param shapeParam();

// The shape parameters: radius, major_radius, minor_radius, semi_axes,
// side, rounding_radius (defaults from SampleOptions).
NodeSpec& addShapeParams(NodeSpec& spec);

// SampleOptions for `shape` with the shape parameters of `context`;
// std::invalid_argument, in the parameters' names, for a rounding_radius of
// at least side / 2.
SampleOptions shapeOptions(const NodeContext& context, Shape shape);

}  // namespace pcflow::nodes
