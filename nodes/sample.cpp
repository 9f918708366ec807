// Sample: analytic shapes sampled uniformly by area, with exact ground truth
// in the `truth.*` columns (docs/attributes.md), apart from any estimate.
#include "pcflow/geometry/sampling/shapes.hpp"

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/shape_params.hpp"

namespace pcflow::nodes {

static constexpr const char* kEdgeDistance = "truth.edge_distance";

static NodeSpec sampleSpec() {
  NodeSpec spec("Sample", "Points sampled uniformly by area on an analytic shape, with exact ground truth");
  spec.category("sources")
      .version(2)
      .output("points", typeOf<PointCloud>(),
              {.adds = {"normal", "truth.normal", "truth.kmin", "truth.kmax", "truth.mean_curvature",
                        "truth.gauss_curvature", "truth.dmin", "truth.dmax"},
               .doc = "positions with their exact normal, principal curvatures and directions as `truth.*`, and "
                      "the exact normal again as `normal`, input data for the nodes that read normals; the cube "
                      "and the rounded box also give `truth.edge_distance`"})
      .param(shapeParam().def("sphere"))
      .param(Param::integer("n").def(10000).min(1).max(1e9).doc("number of points"))
      .param(Param::integer("seed").def(0).min(0).doc("random seed: the same seed gives the same points"));
  addShapeParams(spec)
      // truth.edge_distance exists for the shapes with edges only.
      .probeColumns("points",
                    [](const ParamValues& params, const auto&) -> std::optional<std::vector<std::string>> {
                      const auto shape = params.find("shape");
                      const auto* name = shape == params.end() ? nullptr : std::get_if<std::string>(&shape->second);
                      std::vector<std::string> columns;
                      for (const std::string_view known : shapeNames())  // an unknown name is the choice's error
                        if (name && *name == known && hasEdges(parseShape(known))) columns.emplace_back(kEdgeDistance);
                      return columns;
                    })
      .doc("Closed shapes have outward normals, height fields the normal pointing to +z. Curvature is "
           "positive where the surface bends away from the normal (a sphere of radius R: kmin = kmax = 1/R); "
           "kmin <= kmax, mean_curvature = (kmin + kmax)/2, gauss_curvature = kmin kmax. The exact values are "
           "named `truth.X`, so they flow through estimators without passing for their estimates: Compare "
           "reads them as the truth of `X`, Render draws them when asked for `truth.X`. `normal` is the "
           "exact normal as a scanner would give it (AddNoise perturbs it, `truth.normal` stays exact). The cube "
           "and the rounded box add `truth.edge_distance`: on the cube the distance to the nearest of its 12 "
           "edges, on the rounded box the distance to the nearest fillet (0 on the fillets and corners), what "
           "Compare's `near_edges` selects by. SurfaceDistance takes the same shape parameters and gives the "
           "exact distance of any point to the shape.");
  return spec;
}

static void runSample(NodeContext& context) {
  SampleOptions options = shapeOptions(context, parseShape(context.text("shape")));
  options.count = context.count("n");
  options.seed = static_cast<std::uint64_t>(context.integer("seed"));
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
  if (hasEdges(options.shape)) cloud = cloud.with(Column::scalars(kEdgeDistance, std::move(shape.edgeDistance)));
  context.set("points", std::move(cloud));
}

void addSample(Registry& registry) { registry.add(sampleSpec(), runSample); }

}  // namespace pcflow::nodes
