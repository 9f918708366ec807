// BackTrack: the mesh built at a coarse scale, carried back to an earlier
// step of the smoothing (Digne et al. §4-5, "back propagation"): the same
// triangles on the points' positions at that step.
#include <algorithm>
#include <limits>
#include <string>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/normals/normal_transport.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/trajectory.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec backTrackSpec() {
  return NodeSpec("BackTrack", "Carry a mesh built on smoothed points back to their positions at an earlier "
                               "step: the raw points by default (Digne et al. 2011, §4-5)")
      .category("meshing")
      .version(1)
      .input("mesh", typeOf<Mesh>(),
             {.needs = {"normal"},
              .needsOriented = {"normal"},
              .doc = "built on the smoothed points (BallPivot of MCMStep's points): its vertices' `origin` name the "
                     "raw points, its `normal` is oriented"})
      .input("trajectory", typeOf<Trajectory>(), {.doc = "MCMStep's: every step's positions"})
      .output("mesh", typeOf<Mesh>(),
              {.adds = {"normal"},
               .doc = "the same triangles and columns, each vertex at its point's position at `to_step`, `normal` "
                      "recomputed there"})
      .param(Param::integer("to_step").def(0).min(0).max(1000).doc(
          "the step to return to: 0 the raw points; the trajectory's last step leaves the positions (only the normals are recomputed)"))
      .doc("Each vertex moves to its point's position at step `to_step`, found through its `origin`; the mesh's "
           "vertices must be the trajectory's last step (an error names the first that is not). The normal is "
           "transported: the PCA normal of the point's ball B(p, r) at that step (r MCMStep's radius), with the "
           "sign that agrees with the vertex's normal at the coarse scale (§4). Where that ball holds no plane the "
           "coarse normal is kept. Moving points back may in theory make two triangles cross where two points "
           "swapped places during the smoothing; the paper found none in about twenty large scans, and this node "
           "does not check.");
}

static void runBackTrack(NodeContext& context) {
  const Mesh& mesh = context.in<Mesh>("mesh");
  const Trajectory& trajectory = context.in<Trajectory>("trajectory");
  const std::size_t step = context.count("to_step");
  if (step >= trajectory.stepCount())
    throw std::invalid_argument("to_step " + std::to_string(step) + ": the trajectory has steps 0 to " +
                                std::to_string(trajectory.stepCount() - 1));
  const std::span<const std::int32_t> origin = mesh.origin();
  if (origin.size() != mesh.vertexCount())
    throw std::invalid_argument("the mesh has no `origin` column: BackTrack needs the mesh BallPivot built on the "
                                "trajectory's points");
  // raw index -> trajectory row, by binary search (origins may be sparse and large)
  std::vector<std::pair<Index, Index>> rows(trajectory.size());
  for (std::size_t row = 0; row < rows.size(); ++row) rows[row] = {trajectory.origin[row], static_cast<Index>(row)};
  std::sort(rows.begin(), rows.end());

  const Positions smoothed = trajectory.at(trajectory.stepCount() - 1);
  const Positions target = trajectory.at(step);
  const std::vector<Vec3> meshVertices = mesh.vertices();
  // the mesh must stand on the trajectory's last step: the same positions
  const double tolerance = 1e-9 * std::max(boundingBoxDiagonal(smoothed), std::numeric_limits<double>::min());
  std::vector<Vec3> vertices(mesh.vertexCount());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const auto raw = static_cast<Index>(origin[v]);
    const auto found = std::lower_bound(rows.begin(), rows.end(), std::pair<Index, Index>{raw, 0});
    if (found == rows.end() || found->first != raw)
      throw std::invalid_argument("mesh vertex " + std::to_string(v) + " stands for point " + std::to_string(raw) +
                                  ", which the trajectory does not hold: wire the mesh built on this MCMStep's points");
    if (!((meshVertices[v] - smoothed[found->second]).norm() <= tolerance))
      throw std::invalid_argument("mesh vertex " + std::to_string(v) + " is not where the trajectory's last step puts "
                                  "point " + std::to_string(raw) + ": the mesh was built on other points than this "
                                  "MCMStep's (wire BallPivot's mesh of MCMStep's points)");
    vertices[v] = target[found->second];
  }
  const std::span<const Vec3> coarse = mesh.findVertexColumn("normal")->vec3();
  TransportedNormals normals = transportNormals(vertices, trajectory.radius, coarse, context.progress(vertices.size()));
  if (normals.kept)
    context.warn(std::to_string(normals.kept) + " of " + std::to_string(vertices.size()) +
                 " vertices have no plane in their ball at step " + std::to_string(step) + ": they keep their coarse normal");

  context.set("mesh", mesh.withVertexPositions(vertices).withVertexColumn(Column::vectors("normal", std::move(normals.normal))));
}

void addBackTrack(Registry& registry) { registry.add(backTrackSpec(), runBackTrack); }

}  // namespace pcflow::nodes
