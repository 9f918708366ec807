#include "pcflow/nodes/shape_params.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace pcflow::nodes {

Param shapeParam() {
  std::vector<std::string> names;
  for (auto name : shapeNames()) names.emplace_back(name);
  return Param::choice("shape", std::move(names))
      .doc("sphere, torus (axis z), ellipsoid, or a height field on [-1,1]^2: plane z = 0, wave1 z = 0.2 cos 5x, "
           "wave2 z = 0.2 cos 5x cos 5y, sharp z = -exp(-(x-0.1)^2/0.01) - exp(-(x+0.1)^2/0.01), paraboloid "
           "z = (x^2 + y^2) / 2, saddle z = (x^2 - y^2) / 2; hyperboloid x^2 + y^2 - z^2 = 0.25 for |z| <= 0.866, "
           "goursat the rounded cube x^4 + y^4 + z^4 - |x|^2 - 1/2 = 0 scaled into [-1,1]^3; cube the surface of "
           "[-side/2, side/2]^3, rounded_box that cube with its edges and corners rounded to `rounding_radius`");
}

NodeSpec& addShapeParams(NodeSpec& spec) {
  const SampleOptions defaults;
  return spec.param(Param::real("radius").def(defaults.radius).above(0).doc("sphere radius"))
      .param(Param::real("major_radius").def(defaults.majorRadius).above(0).doc("torus: radius of the ring"))
      .param(Param::real("minor_radius").def(defaults.minorRadius).above(0).doc("torus: radius of the tube"))
      .param(Param::reals("semi_axes").size(3).above(0)
                 .def(std::vector<double>{defaults.semiAxes.x(), defaults.semiAxes.y(), defaults.semiAxes.z()})
                 .doc("ellipsoid semi-axes a, b, c along x, y, z"))
      .param(Param::real("side").def(defaults.boxSide).above(0).doc("cube, rounded_box: edge length of the box"))
      .param(Param::real("rounding_radius")
                 .def(defaults.roundingRadius)
                 .above(0)
                 .doc("rounded_box: radius of the fillets along the edges and of the corners, below side/2"));
}

SampleOptions shapeOptions(const NodeContext& context, Shape shape) {
  SampleOptions options;
  options.shape = shape;
  options.radius = context.real("radius");
  options.majorRadius = context.real("major_radius");
  options.minorRadius = context.real("minor_radius");
  const auto& axes = context.reals("semi_axes");
  options.semiAxes = Vec3(axes[0], axes[1], axes[2]);
  options.boxSide = context.real("side");
  options.roundingRadius = context.real("rounding_radius");
  if (shape == Shape::rounded_box && !(options.roundingRadius < 0.5 * options.boxSide))
    throw std::invalid_argument("rounding_radius (" + std::to_string(options.roundingRadius) +
                                ") must be below side / 2 (" + std::to_string(0.5 * options.boxSide) +
                                ") for the rounded box to keep flat faces");
  return options;
}

}  // namespace pcflow::nodes
