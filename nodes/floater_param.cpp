// FloaterParam: a disc-like patch mapped into the plane by Floater's
// meshless parameterization (Floater & Reimers 2001) or by least-squares
// conformal maps (Lévy et al. 2002), with its L2 stretch and flips.
#include "pcflow/geometry/holes/floater_parameterization.hpp"

#include <string>

#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static FloaterWeights parseWeights(const std::string& name) {
  if (name == "uniform") return FloaterWeights::uniform;
  if (name == "inverse_distance") return FloaterWeights::inverseDistance;
  if (name == "harmonic") return FloaterWeights::harmonic;
  return FloaterWeights::shapePreserving;  // the choice admits no other name
}

static NodeSpec floaterParamSpec() {
  return NodeSpec("FloaterParam", "Parameterize a disc-like patch into the plane: boundary on a circle, each other "
                                  "point a convex combination of its neighbors (Floater & Reimers 2001), or a "
                                  "least-squares conformal map (Lévy et al. 2002)")
      .category("holes")
      .version(1)
      .input("points", typeOf<PointCloud>(),
             {.needs = {"boundary"},
              .doc = "a disc-like patch; `boundary` nonzero on boundary points: the largest group of them connected "
                     "through `neighbors` is the outer loop, the others (a hole's rim) stay interior"})
      .input("neighbors", typeOf<Neighbors>(), {.doc = "built on `points` (KNN k = 10 to 16, say)"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"uv"},
               .doc = "the patch with `uv` (f64, width 2): the unit disc for `boundary: circle`, the outer loop on "
                      "its circle"})
      .output("disc", typeOf<PointCloud>(),
              {.adds = {"uv"},
               .passes = "points",
               .doc = "the same points laid out at (u, v, 0), every column kept: Render it beside `points`, "
                      "coloured alike, to see the map"})
      .output("distortion", typeOf<Table>(),
              {.doc = "one row: stretch (Sander et al. 2001 L2 stretch, 1 = isometry up to scale), "
                      "flipped_triangles, triangles (of the local triangulation the two are measured on), "
                      "negative_weights (harmonic: replaced by uniform ones), unsurrounded (points on the hull of "
                      "their neighborhood: rims)"})
      .param(Param::choice("weights", {"uniform", "inverse_distance", "shape_preserving", "harmonic"})
                 .def("shape_preserving")
                 .doc("the convex-combination weights: 1/k; ∝ 1/distance; Floater 1997 shape-preserving (mean "
                      "barycentric coordinates in the geodesic polar map; a planar patch is reproduced); cotangent "
                      "weights on the local Delaunay triangulation, negative ones replaced by uniform ones"))
      .param(Param::choice("boundary", {"circle", "free"}).def("circle").doc(
          "circle: the outer loop on the unit circle, chord-length spaced; free: least-squares conformal map with "
          "two loop points pinned (the first, at (0, 0), and the farthest from it, at (its distance, 0)); "
          "`weights` is then unused"))
      .doc("The outer loop is ordered by angle about its centroid in the patch's PCA plane, so it must be "
           "star-shaped there (a rim seen along the patch's mean normal), and should be one point deep: every "
           "point of it goes on the circle, so the triangles between the points of a deeper band fold there "
           "(counted in flipped_triangles; Crop's rim band in the picture shows it). Each point's tangent plane is the PCA "
           "plane of it and its neighbors; its star, the Delaunay neighbors in that plane, gives the "
           "shape-preserving and harmonic weights and the triangles the distortion is measured on (each triangle "
           "once). The interior is one sparse LU solve, the weights are computed in parallel: the same `uv` at any "
           "thread count.");
}

// The boundary points, grouped by the neighbor lists (made symmetric); the
// largest group (the first found among equals), in index order.
static std::vector<Index> outerBoundary(const PointCloud& cloud, const NeighborLists& neighbors) {
  const std::size_t n = cloud.size();
  const Column& flags = cloud.column("boundary");
  std::vector<bool> flagged(n);
  for (std::size_t i = 0; i < n; ++i) flagged[i] = flags.at(i) != 0;
  std::vector<std::vector<Index>> links(n);
  for (std::size_t i = 0; i < n; ++i)
    if (flagged[i])
      for (Index j : neighbors.of(i))
        if (j != i && flagged[j]) {
          links[i].push_back(j);
          links[j].push_back(static_cast<Index>(i));
        }
  std::vector<bool> seen(n, false);
  std::vector<Index> largest;
  for (std::size_t start = 0; start < n; ++start) {
    if (!flagged[start] || seen[start]) continue;
    std::vector<Index> group{static_cast<Index>(start)};
    seen[start] = true;
    for (std::size_t head = 0; head < group.size(); ++head)
      for (Index j : links[group[head]])
        if (!seen[j]) {
          seen[j] = true;
          group.push_back(j);
        }
    if (group.size() > largest.size()) largest = std::move(group);
  }
  std::sort(largest.begin(), largest.end());
  return largest;
}

static void runFloaterParam(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const Neighbors& neighbors = neighborsOf(context, cloud);
  const std::vector<Index> boundary = outerBoundary(cloud, neighbors);
  if (boundary.empty())
    throw std::invalid_argument("no point has a nonzero `boundary` flag; flag the patch's outer boundary (HoleDetect "
                                "does) so that it can go on the circle");
  if (boundary.size() < 3)
    throw std::invalid_argument("the largest connected group of boundary points has " + std::to_string(boundary.size()) +
                                (boundary.size() == 1 ? " point" : " points") +
                                "; the outer loop needs at least 3 (are the neighbor lists linking the boundary "
                                "points to each other?)");
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) flagged += cloud.column("boundary").at(i) != 0;
  if (flagged > boundary.size())
    context.warn(std::to_string(flagged - boundary.size()) + " of the " + std::to_string(flagged) +
                 " boundary points are not linked to the outer loop through the neighbor lists (a hole's rim, or "
                 "the loop broken by too few neighbors): they stay interior; the loop has " +
                 std::to_string(boundary.size()));
  const std::vector<Index> loop = orderBoundaryLoop(cloud.positions(), boundary);
  const FloaterOptions options{.weights = parseWeights(context.text("weights")),
                               .boundary = context.text("boundary") == "free" ? FloaterBoundary::free
                                                                              : FloaterBoundary::circle};
  FloaterParameterization result = floaterParameterize(cloud.positions(), neighbors, loop, options);

  if (result.flippedTriangles)
    context.warn(std::to_string(result.flippedTriangles) + " of " + std::to_string(result.triangles.size()) +
                 " local triangles are flipped in uv: the patch is not disc-like there, or its neighbor lists reach "
                 "across a fold");
  context.note("outer loop", std::to_string(loop.size()) + " points");
  context.note("stretch", shortNumber(result.stretch));
  Table distortion({"stretch", "flipped_triangles", "triangles", "negative_weights", "unsurrounded"});
  distortion.addRow({result.stretch, static_cast<double>(result.flippedTriangles),
                     static_cast<double>(result.triangles.size()), static_cast<double>(result.negativeWeights),
                     static_cast<double>(result.unsurroundedPoints)});
  std::vector<double> uv;
  uv.reserve(2 * result.uv.size());
  for (const Eigen::Vector2d& p : result.uv) {
    uv.push_back(p.x());
    uv.push_back(p.y());
  }
  std::vector<Vec3> flat;
  flat.reserve(result.uv.size());
  for (const Eigen::Vector2d& p : result.uv) flat.emplace_back(p.x(), p.y(), 0);
  const PointCloud mapped = cloud.with(Column::typed("uv", 2, std::move(uv)));
  context.set("disc", mapped.withPositions(std::move(flat)));
  context.set("points", mapped);
  context.set("distortion", std::move(distortion));
}

void addFloaterParam(Registry& registry) { registry.add(floaterParamSpec(), runFloaterParam); }

}  // namespace pcflow::nodes
