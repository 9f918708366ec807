// PCAFrame: weighted PCA of each neighborhood (survey eq. 25–28): unoriented
// normal, tangent frame, eigenvalues, surface variation, fit status.
#include "pcflow/geometry/normals/pca_frames.hpp"

#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/fit_columns.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec pcaFrameSpec() {
  return NodeSpec("PCAFrame", "Weighted PCA of each neighborhood: normal, tangents, eigenvalues (survey eq. 25-28)")
      .category("frames")
      .version(1)
      .input("points", typeOf<PointCloud>())
      .input("neighbors", typeOf<Neighbors>(), {.doc = "built on `points` (KNN or RadiusGraph of the same cloud)"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"normal", "surface_variation", "frame_status"},
               .status = {{.column = "frame_status", .of = {"normal", "surface_variation"}}},
               .unoriented = {"normal"},
               .doc = "unoriented unit normal (zero where undefined), λ0/(λ0+λ1+λ2), status 0 stable / 1 unstable / 2 undefined"})
      .output("frames", typeOf<Frames>(), {.doc = "centroid, normal, tangents and eigenvalues per point"})
      .param(Param::choice("kernel", kernelChoices()).def("constant").doc("weight of a neighbor at distance d: Ω(d / radius)"))
      .param(Param::length("radius").def("auto").above(0).allowAuto("each neighborhood's farthest neighbor").doc(
          "kernel support radius"))
      .doc("Fit status: undefined with fewer than 3 weighted neighbors or a degenerate (collinear) spread, "
           "unstable with fewer than 6. Frames are centred at the query point, so clouds far from the origin "
           "give the same normals as centred ones.");
}

static void runPcaFrame(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const Neighbors& neighbors = neighborsOf(context, cloud);
  PcaFrameOptions options;
  options.kernel = parseKernel(context.text("kernel"));
  options.tangentFrames = context.wants("frames");
  // auto: radius 0, which pcaFrames reads as each neighborhood's farthest neighbor
  if (context.length("radius").unit != LengthUnit::automatic) options.radius = resolveLength(context, "radius", cloud);
  PcaFrames fitted = pcaFrames(cloud.positions(), neighbors, options, context.progress(cloud.size()));

  Column status = fitStatusColumn(context, "frame_status", fitted.status, "frames",
                                  "too few or collinear neighbors; their normal is zero");
  // the frames keep their own copy of the normals only when they are built
  context.set("points", cloud.with(Column::vectors("normal", options.tangentFrames ? fitted.normal : std::move(fitted.normal)))
                            .with(Column::scalars("surface_variation", std::move(fitted.surfaceVariation)))
                            .with(std::move(status)));
  if (!options.tangentFrames) return;
  Frames frames;
  frames.centroid = std::move(fitted.centroid);
  frames.normal = std::move(fitted.normal);
  frames.tangent = std::move(fitted.tangent);
  frames.bitangent = std::move(fitted.bitangent);
  frames.eigenvalues = std::move(fitted.eigenvalues);
  frames.status.reserve(fitted.status.size());
  for (FitStatus s : fitted.status) frames.status.push_back(static_cast<std::uint8_t>(s));
  context.set("frames", std::move(frames));
}

void addPcaFrame(Registry& registry) { registry.add(pcaFrameSpec(), runPcaFrame); }

}  // namespace pcflow::nodes
