// KNN: the k nearest neighbors of every point (exact, ties broken by index).
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"

#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/cloud_measures.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec knnSpec() {
  return NodeSpec("KNN", "The k nearest neighbors of every point")
      .category("neighborhoods")
      .version(2)
      .input("points", typeOf<PointCloud>())
      .output("neighbors", typeOf<Neighbors>(),
              {.doc = "each point's k neighbors, nearest first (ties by index), tied to these points"})
      .param(Param::integer("k").def(16).min(1).max(100000).doc("neighbors per point; must be smaller than the cloud"))
      .param(Param::boolean("include_self").def(true).doc(
          "count the point itself as its first neighbor, as CGAL, PCL and Open3D do"));
}

static void runKnn(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  KnnOptions options;
  options.k = context.count("k");
  options.includeSelf = context.boolean("include_self");
  const ProgressFn progress = context.progress(cloud.size());
  context.set("neighbors", Neighbors{knnAll(*cloudTree(cloud, progress), options, progress), cloud.positionsDigest()});
}

void addKnn(Registry& registry) { registry.add(knnSpec(), runKnn); }

}  // namespace pcflow::nodes
