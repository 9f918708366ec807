// OrientNormals: consistent signs for a cloud's normals, along a minimum
// spanning tree of the neighbor graph (Hoppe et al. 1992), toward a
// viewpoint, or on a copy smoothed by mean curvature motion (Digne et al.).
#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/geometry/normals/scale_space_orientation.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/cloud_measures.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec orientNormalsSpec() {
  return NodeSpec("OrientNormals", "Give a cloud's normals consistent signs: minimum spanning tree, viewpoint, or scale space")
      .category("frames")
      .version(1)
      .input("points", typeOf<PointCloud>(), {.needs = {"normal"}})
      .input("neighbors", typeOf<Neighbors>(),
             {.optional = true, .doc = "mst: the graph the tree grows on, built on `points` (e.g. KNN k = 16)"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"normal"}, .doc = "the cloud with its `normal` signs made consistent"})
      .param(Param::choice("method", {"mst", "viewpoint", "scale_space"}).def("mst").doc(
          "mst: Hoppe et al. 1992, a minimum spanning tree with edge cost 1 - |n_i . n_j|; viewpoint: each normal "
          "turned toward `viewpoint`; scale_space: Digne et al. Algorithms 1-2, propagation on a copy smoothed by "
          "mean curvature motion, carried back to the raw normals"))
      .param(Param::integer("seed").def(-1).min(-1).doc(
          "mst: the point whose sign is kept; -1: the highest point of each connected part, its normal turned to +z"))
      .param(Param::length("radius").above(0).allowAuto("the radius holding about 60 points: spacing * sqrt(60 / pi)")
                 .def("auto")
                 .doc("scale_space: the smoothing and propagation radius"))
      .param(Param::integer("iterations").def(4).min(0).max(1000).doc("scale_space: projection steps (MCM)"))
      .param(Param::real("t").def(0.7).above(0).max(0.999).doc(
          "scale_space: a sign passes on when (mean neighbor normal . n)^2 > t"))
      .param(Param::real("alpha").def(1.5).above(1).max(10).doc(
          "scale_space: radius growth for the points left after propagation"))
      .param(Param::reals("viewpoint").size(3).def(std::vector<double>{0, 0, 0}).doc("viewpoint: the scanner's position"))
      .doc("Normals that are zero or not finite (PCAFrame's undefined frames) are left as they are and counted in a "
           "warning; they are never given a random sign. Each connected part of the neighbor graph is seeded on its "
           "own, and the number of parts is reported in `--explain`.");
}

static void runOrientNormals(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const std::span<const Vec3> normals = cloud.vectors("normal");
  Orientation oriented;
  if (context.text("method") == "mst") {
    if (!context.has("neighbors"))
      throw std::invalid_argument("method mst needs the `neighbors` input (a KNN of the points, say)");
    const std::int64_t seed = context.integer("seed");
    oriented = orientByMst(cloud.positions(), normals, neighborsOf(context, cloud),
                           seed < 0 ? std::nullopt : std::optional<std::size_t>(static_cast<std::size_t>(seed)),
                           context.progress(orientByMstWork(cloud.size())));
    context.note("components", std::to_string(oriented.components));
  } else if (context.text("method") == "scale_space") {
    const double radius = resolveLength(context, "radius", cloud, [&] {
      return radiusForNeighbors(cloudSpacing(cloud), 60);
    });
    const ScaleSpaceOptions options{.radius = radius,
                                    .iterations = context.count("iterations"),
                                    .threshold = context.real("t"),
                                    .alpha = context.real("alpha")};
    oriented = orientByScaleSpace(cloud.positions(), normals, options,
                                  context.progress(orientByScaleSpaceWork(cloud.size(), options)));
    context.note("components", std::to_string(oriented.components));
  } else {
    const std::vector<double>& v = context.reals("viewpoint");
    oriented = orientTowardViewpoint(cloud.positions(), normals, Vec3(v[0], v[1], v[2]));
  }
  context.note("flipped", std::to_string(oriented.flipped));
  if (oriented.unoriented)
    context.warn(std::to_string(oriented.unoriented) + " of " + std::to_string(cloud.size()) +
                 " points have no normal to orient (zero or not finite): left as they are");
  context.set("points", cloud.with(Column::vectors("normal", std::move(oriented.normals))));
}

void addOrientNormals(Registry& registry) { registry.add(orientNormalsSpec(), runOrientNormals); }

}  // namespace pcflow::nodes
