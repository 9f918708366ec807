// SurfaceDistance: the distance of every point to the true surface, a Sample
// shape (geometry/sampling/shape_distance.hpp) or a triangle mesh
// (geometry/meshing/mesh_distance.hpp); the column a denoiser is scored by.
#include "pcflow/geometry/meshing/mesh_distance.hpp"
#include "pcflow/geometry/sampling/shape_distance.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/shape_params.hpp"

namespace pcflow::nodes {

static constexpr const char* kSurfaceDistance = "surface_distance";

static NodeSpec surfaceDistanceSpec() {
  NodeSpec spec("SurfaceDistance", "Distance of each point to the true surface: a Sample shape or a triangle mesh");
  spec.category("evaluation")
      .version(1)
      .input("points", typeOf<PointCloud>(), {.doc = "the points to measure, e.g. a denoiser's output"})
      .input("mesh", typeOf<Mesh>(),
             {.optional = true, .doc = "the true surface as triangles (ReadMesh), instead of `shape`"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {kSurfaceDistance}, .doc = "the points, unchanged, with `surface_distance`"})
      .param(shapeParam().optional().doc(
          "the true surface as a Sample shape, with Sample's parameters below (give them the values Sample had)"))
      .param(Param::boolean("signed").def(false).doc(
          "shapes only: negative inside closed shapes and below the open ones (against their normal)"));
  addShapeParams(spec).doc(
      "The exact Euclidean distance from each point to the surface, in the cloud's units, as "
      "`surface_distance` (f64): closed forms for sphere, torus, plane, cube and rounded_box, a closest-point "
      "solve exact to rounding elsewhere; the height fields and the hyperboloid are the patches Sample draws "
      "from, so beyond a patch's border the distance is to the border. With a `mesh`, the distance to the "
      "nearest triangle (an AABB tree over the triangles), unsigned. Exactly one of `shape` and `mesh` names "
      "the surface. A point that is not finite gets NaN, which Compare counts as undefined. Rows and their "
      "order are kept, so the truth columns of the cloud ride along: feed the result to Compare with "
      "`distance: surface_distance`.");
  return spec;
}

static void runSurfaceDistance(NodeContext& context) {
  const PointCloud& points = context.in<PointCloud>("points");
  const bool hasShape = context.hasParam("shape"), hasMesh = context.has("mesh");
  if (hasShape == hasMesh)
    throw std::invalid_argument(hasShape ? "SurfaceDistance takes the surface from `shape` or from `mesh`, not both"
                                         : "SurfaceDistance needs the true surface: set `shape` (a Sample shape, "
                                           "with Sample's parameters) or wire a `mesh`");
  std::vector<double> distances;
  if (hasMesh) {
    if (context.boolean("signed"))
      throw std::invalid_argument("SurfaceDistance: `signed` needs a `shape`; the distance to a mesh is unsigned");
    const Mesh& mesh = context.in<Mesh>("mesh");
    const TriangleMeshDistance surface(mesh.vertices(), mesh.triangles());
    context.note("triangles", std::to_string(surface.triangleCount()));
    distances = surface.distances(points.positions(), context.progress(points.size()));
  } else {
    const SampleOptions options = shapeOptions(context, parseShape(context.text("shape")));
    distances = context.boolean("signed")
                    ? signedDistancesToShape(options, points.positions(), context.progress(points.size()))
                    : distancesToShape(options, points.positions(), context.progress(points.size()));
  }
  context.set("points", points.with(Column::scalars(kSurfaceDistance, std::move(distances))));
}

void addSurfaceDistance(Registry& registry) { registry.add(surfaceDistanceSpec(), runSurfaceDistance); }

}  // namespace pcflow::nodes
