// Sample: analytic shapes, or a triangle mesh, sampled uniformly by area,
// with exact ground truth in the `truth.*` columns (docs/attributes.md),
// apart from any estimate.
#include <sstream>
#include <string>
#include <vector>

#include "pcflow/geometry/sampling/mesh_sampling.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/shape_params.hpp"

namespace pcflow::nodes {

static constexpr const char* kEdgeDistance = "truth.edge_distance";
static constexpr std::string_view kMeshShape = "mesh";

// The analytic shapes' ground truth beyond the normal.
static const std::vector<std::string> kShapeTruth = {"truth.kmin", "truth.kmax", "truth.mean_curvature",
                                                     "truth.gauss_curvature", "truth.dmin", "truth.dmax"};

// Every Sample shape, and `mesh` for the wired mesh.
static Param sampleShapeParam() {
  const Param analytic = shapeParam();
  std::vector<std::string> names = analytic.choices();
  names.emplace_back(kMeshShape);
  return Param::choice("shape", std::move(names))
      .def("sphere")
      .doc(analytic.docText() + "; mesh the triangles wired to `mesh` (e.g. from ReadMesh)");
}

// The columns beyond `normal` and `truth.normal` that `shape` gives (none for an unknown name: the choice's error).
static std::vector<std::string> truthColumns(std::string_view shape) {
  if (shape == kMeshShape) return {kEdgeDistance};
  for (const std::string_view known : shapeNames())
    if (shape == known) {
      std::vector<std::string> columns = kShapeTruth;
      if (hasEdges(parseShape(known))) columns.emplace_back(kEdgeDistance);
      return columns;
    }
  return {};
}

static NodeSpec sampleSpec() {
  NodeSpec spec("Sample",
                "Points sampled uniformly by area on an analytic shape or a triangle mesh, with exact ground truth");
  spec.category("sources")
      .version(3)
      .input("mesh", typeOf<Mesh>(),
             {.optional = true, .doc = "the triangles to sample with `shape: mesh`, e.g. from ReadMesh"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"normal", "truth.normal"},
               .doc = "positions with their exact normal as `truth.normal` and again as `normal`, input data for "
                      "the nodes that read normals; the analytic shapes add their principal curvatures and "
                      "directions as `truth.*`; the cube, the rounded box and a mesh add `truth.edge_distance`"})
      .param(sampleShapeParam())
      .param(Param::integer("n").def(10000).min(1).max(1e9).doc("number of points"))
      .param(Param::integer("seed").def(0).min(0).doc("random seed: the same seed gives the same points"))
      .param(Param::real("sharp_angle")
                 .def(MeshSampleOptions{}.edges.sharpAngleDegrees)
                 .above(0)
                 .max(180)
                 .doc("mesh: an edge is sharp where the normals of its two faces differ by more than this, in "
                      "degrees (90 on a cube's edges)"))
      .param(Param::boolean("sharp_boundary")
                 .def(MeshSampleOptions{}.edges.sharpBoundary)
                 .doc("mesh: whether the mesh's boundary edges (of one face) count as sharp"));
  addShapeParams(spec)
      // truth.edge_distance exists for the shapes with edges only, the curvature for the analytic shapes only.
      .probeColumns("points",
                    [](const ParamValues& params, const auto&) -> std::optional<std::vector<std::string>> {
                      const auto shape = params.find("shape");
                      const auto* name = shape == params.end() ? nullptr : std::get_if<std::string>(&shape->second);
                      return name ? truthColumns(*name) : std::vector<std::string>{};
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
           "exact distance of any point to the shape.\n\n"
           "With `shape: mesh` it samples the triangles wired to `mesh`, as Open3D's `sample_points_uniformly` "
           "does: each point on a face drawn with probability proportional to its area, with that face's unit "
           "normal as `normal` and `truth.normal` (oriented as the face is wound) and, as "
           "`truth.edge_distance`, the exact distance to the nearest sharp edge: an edge where the normals of its "
           "two faces differ by more than `sharp_angle` (a pair wound against each other is compared as if "
           "wound alike), or where three faces meet. Boundary edges count only with `sharp_boundary`. A mesh "
           "with no sharp edge gives an infinite distance, with a warning. Faces of zero area get no points. The "
           "mesh gives no curvature columns. SurfaceDistance with the same `mesh` measures any point against it. "
           "`shape: mesh` and a wired `mesh` go together: one without the other is an error.");
  return spec;
}

static void runMeshSample(NodeContext& context) {
  const Mesh& mesh = context.in<Mesh>("mesh");
  const MeshSampleOptions options{.count = context.count("n"),
                                  .seed = static_cast<std::uint64_t>(context.integer("seed")),
                                  .edges = {.sharpAngleDegrees = context.real("sharp_angle"),
                                            .sharpBoundary = context.boolean("sharp_boundary")}};
  SampledMesh samples = sampleMesh(mesh.vertices(), mesh.triangles(), options, context.progress(options.count));
  context.note("sharp_edges", std::to_string(samples.sharpEdgeCount));
  if (samples.sharpEdgeCount == 0)
    context.warn((std::ostringstream() << "the mesh has no sharp edge at sharp_angle " << options.edges.sharpAngleDegrees
                                       << ": truth.edge_distance is infinite everywhere")
                     .str());
  PointCloud cloud(std::move(samples.positions));
  const Column normal = Column::vectors("truth.normal", std::move(samples.normal));
  context.set("points", cloud.with(normal)
                            .with(normal.renamed("normal"))  // one buffer, two roles
                            .with(Column::scalars(kEdgeDistance, std::move(samples.edgeDistance))));
}

static void runSample(NodeContext& context) {
  const bool meshShape = context.text("shape") == kMeshShape, meshWired = context.has("mesh");
  if (meshShape && !meshWired)
    throw std::invalid_argument("Sample: `shape: mesh` samples the mesh wired to its `mesh` input, and none is wired "
                                "(wire a ReadMesh to it)");
  if (meshWired && !meshShape)
    throw std::invalid_argument("Sample: a `mesh` is wired but `shape` is " + context.text("shape") +
                                "; set `shape: mesh` to sample the mesh, or unwire it");
  if (meshShape) return runMeshSample(context);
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
