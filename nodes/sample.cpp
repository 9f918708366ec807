// Sample: analytic shapes sampled uniformly by area, with exact ground truth
// in the `truth.*` columns (docs/attributes.md), apart from any estimate.
#include "pcflow/geometry/shapes.hpp"

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static std::vector<std::string> shapeChoices() {
  std::vector<std::string> names;
  for (auto name : shapeNames()) names.emplace_back(name);
  return names;
}

static NodeSpec sampleSpec() {
  const SampleOptions defaults;
  return NodeSpec("Sample", "Points sampled uniformly by area on an analytic shape, with exact ground truth")
      .category("sources")
      .version(2)
      .output("points", typeOf<PointCloud>(),
              {.adds = {"normal", "truth.normal", "truth.kmin", "truth.kmax", "truth.mean_curvature",
                        "truth.gauss_curvature", "truth.dmin", "truth.dmax"},
               .doc = "positions with their exact normal, principal curvatures and directions as `truth.*`, and "
                      "the exact normal again as `normal`, input data for the nodes that read normals"})
      .param(Param::choice("shape", shapeChoices()).def("sphere").doc(
          "sphere, torus (axis z), ellipsoid, or a height field on [-1,1]^2: plane z = 0, wave1 z = 0.2 cos 5x, "
          "wave2 z = 0.2 cos 5x cos 5y, sharp z = -exp(-(x-0.1)^2/0.01) - exp(-(x+0.1)^2/0.01), paraboloid "
          "z = (x^2 + y^2) / 2, saddle z = (x^2 - y^2) / 2; hyperboloid x^2 + y^2 - z^2 = 0.25 for |z| <= 0.866, "
          "goursat the rounded cube x^4 + y^4 + z^4 - |x|^2 - 1/2 = 0 scaled into [-1,1]^3"))
      .param(Param::integer("n").def(10000).min(1).max(1e9).doc("number of points"))
      .param(Param::integer("seed").def(0).min(0).doc("random seed: the same seed gives the same points"))
      .param(Param::real("radius").def(defaults.radius).above(0).doc("sphere radius"))
      .param(Param::real("major_radius").def(defaults.majorRadius).above(0).doc("torus: radius of the ring"))
      .param(Param::real("minor_radius").def(defaults.minorRadius).above(0).doc("torus: radius of the tube"))
      .param(Param::reals("semi_axes").size(3).above(0)
                 .def(std::vector<double>{defaults.semiAxes.x(), defaults.semiAxes.y(), defaults.semiAxes.z()})
                 .doc("ellipsoid semi-axes a, b, c along x, y, z"))
      .doc("Closed shapes have outward normals, height fields the normal pointing to +z. Curvature is "
           "positive where the surface bends away from the normal (a sphere of radius R: kmin = kmax = 1/R); "
           "kmin <= kmax, mean_curvature = (kmin + kmax)/2, gauss_curvature = kmin kmax. The exact values are "
           "named `truth.X`, so they flow through estimators without passing for their estimates: Compare "
           "reads them as the truth of `X`, Render draws them when asked for `truth.X`. `normal` is the "
           "exact normal as a scanner would give it (AddNoise perturbs it, `truth.normal` stays exact).");
}

static void runSample(NodeContext& context) {
  SampleOptions options;
  options.shape = parseShape(context.text("shape"));
  options.count = context.count("n");
  options.seed = static_cast<std::uint64_t>(context.integer("seed"));
  options.radius = context.real("radius");
  options.majorRadius = context.real("major_radius");
  options.minorRadius = context.real("minor_radius");
  const auto& axes = context.reals("semi_axes");
  options.semiAxes = Vec3(axes[0], axes[1], axes[2]);
  SampledShape shape = sampleShape(options, context.progress(options.count));
  PointCloud cloud(std::move(shape.positions));
  const Column normal = Column::vectors("truth.normal", std::move(shape.normal));
  cloud = cloud.with(normal)
              .with(normal.renamed("normal"))  // one buffer, two roles
              .with(Column::vectors("truth.dmin", std::move(shape.dmin)))
              .with(Column::vectors("truth.dmax", std::move(shape.dmax)))
              .with(Column::scalars("truth.kmin", std::move(shape.kmin)))
              .with(Column::scalars("truth.kmax", std::move(shape.kmax)))
              .with(Column::scalars("truth.mean_curvature", std::move(shape.meanCurvature)))
              .with(Column::scalars("truth.gauss_curvature", std::move(shape.gaussCurvature)));
  context.set("points", std::move(cloud));
}

void addSample(Registry& registry) { registry.add(sampleSpec(), runSample); }

}  // namespace pcflow::nodes
