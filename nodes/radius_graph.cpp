// RadiusGraph: every point's neighbors within a radius, as a ball or grown
// from the point by short steps (Mederos et al. §3).
#include <cstdio>

#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/cloud_measures.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec radiusGraphSpec() {
  return NodeSpec("RadiusGraph", "Every point's neighbors within a radius: a ball, or grown along the surface")
      .category("neighborhoods")
      .version(3)
      .input("points", typeOf<PointCloud>())
      .output("neighbors", typeOf<Neighbors>(),
              {.doc = "each point's neighbors, nearest first (ties by index), tied to these points"})
      .param(Param::length("radius").above(0).allowAuto("the radius holding about `target_neighbors` points: "
                                                        "spacing * sqrt(target_neighbors / pi)")
                 .def("auto")
                 .doc("the ball's radius: absolute, N spacing, N diagonal or auto"))
      .param(Param::integer("target_neighbors").def(30).min(1).max(100000).doc("what `radius: auto` aims at, on average"))
      .param(Param::integer("max_neighbors").def(0).min(0).max(100000).doc(
          "keep at most this many, the nearest; 0: all. grown: the growth goes nearest-first and stops there, so a "
          "capped neighborhood costs the cap, not the ball"))
      .param(Param::choice("mode", {"ball", "grown"}).def("ball").doc(
          "ball: every point within the radius; grown: those reached by steps to k_seed nearest neighbors, "
          "which stops at thin sheets and gaps"))
      .param(Param::integer("k_seed").def(8).min(1).max(1000).doc("grown: the nearest neighbors each step may go to"))
      .param(Param::boolean("include_self").def(true).doc("count the point itself as its first neighbor"))
      .doc("`grown` is the growing neighborhood of Mederos, Velho and de Figueiredo (§3): start from the `k_seed` "
           "nearest neighbors within the radius, then add, breadth-first, the `k_seed` nearest of each added point "
           "that are still within the radius of the query. The radius used is reported in `--explain`.");
}

static void runRadiusGraph(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const double radius = resolveLength(context, "radius", cloud, [&] {
    const double spacing = cloudSpacing(cloud);
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", spacing);
    context.note("spacing", text);
    return radiusForNeighbors(spacing, static_cast<double>(context.count("target_neighbors")));
  });
  const std::size_t maxNeighbors = context.count("max_neighbors");
  const bool includeSelf = context.boolean("include_self");
  const ProgressFn progress = context.progress(cloud.size());
  const std::shared_ptr<const KdTree> tree = cloudTree(cloud, progress);
  NeighborLists lists =
      context.text("mode") == "grown"
          ? grownAll(*tree,
                     {.radius = radius, .kSeed = context.count("k_seed"), .maxNeighbors = maxNeighbors, .includeSelf = includeSelf},
                     progress)
          : radiusAll(*tree, radius, maxNeighbors, includeSelf, progress);
  std::size_t total = 0;
  for (std::size_t i = 0; i < lists.size(); ++i) total += lists.of(i).size();
  if (!cloud.empty()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", static_cast<double>(total) / static_cast<double>(cloud.size()));
    context.note("mean neighbors", text);
  }
  context.set("neighbors", Neighbors{std::move(lists), cloud.positionsDigest()});
}

void addRadiusGraph(Registry& registry) { registry.add(radiusGraphSpec(), runRadiusGraph); }

}  // namespace pcflow::nodes
