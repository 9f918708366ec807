// HoleDetect: the holes of a cloud (boundary points by the largest angular
// gap of their neighbors, joined into rims) or of a mesh (its boundary
// loops); rims wider than max_hole_diameter are borders, not holes.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "pcflow/geometry/holes/hole_detection.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/render/mesh.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/cloud_measures.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

// auto max_hole_diameter: a third of the bounding-box diagonal
constexpr double kAutoDiameterShare = 1.0 / 3;

static NodeSpec holeDetectSpec() {
  return NodeSpec("HoleDetect", "Holes of a cloud (boundary points by the largest angular gap of their neighbors) or "
                                "of a mesh (its boundary loops), each rim a group; an outer border is not a hole")
      .category("holes")
      .version(1)
      .input("points", typeOf<PointCloud>(),
             {.needs = {"normal"}, .optional = true, .doc = "with `normal` (any signs), and `neighbors` built on it"})
      .input("neighbors", typeOf<Neighbors>(),
             {.optional = true, .doc = "built on `points`: KNN with k = 32 or more (see the doc below)"})
      .input("mesh", typeOf<Mesh>(),
             {.optional = true, .doc = "instead of `points`: a mesh, whose boundary loops are the rims"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"boundary", "hole_id", "normal"},
               .passes = "points",
               .unoriented = {"normal"},
               .signsFromInput = true,
               .doc = "the points (a mesh's vertices of some triangle, with its vertex columns and area-weighted "
                      "`normal` where it has none), `boundary` 1 on every rim and border, `hole_id` the hole's "
                      "number (1, 2, ...; 0 off the holes and on borders). `normal` keeps the signs the input's had: "
                      "oriented after OrientNormals, not after PCAFrame alone; a mesh's, from its winding, count as "
                      "unoriented for the load-time check, which cannot see the winding"})
      .output("holes", typeOf<Table>(),
              {.doc = "one row per rim: hole (its `hole_id`, 0 for a border), kind (hole or border), points, "
                      "diameter (the largest distance between two of its points); holes first, widest first"})
      .param(Param::real("angle").def(115.0).min(1).max(359).doc(
          "degrees: a point is on a boundary when its neighbors leave an empty sector wider than this about it, "
          "in its tangent plane (a border point sees about 180°)"))
      .param(Param::real("weak_angle").def(110.0).min(1).max(359).doc(
          "degrees: a point whose empty sector is wider than this is on a boundary too when it is linked to one "
          "wider than `angle` (hysteresis: rims stay whole); `angle` where it is larger (a note says so)"))
      .param(Param::length("max_hole_diameter").def("auto").above(0).allowAuto("a third of the bounding-box diagonal")
                 .doc("rims wider than this are borders (an open surface's outer edge, a scan's silhouette), not holes"))
      .param(Param::integer("min_points").def(6).min(1).max(1000000).doc(
          "rims of fewer boundary points are dropped: a few points where the sampling thins are not a hole"))
      .doc("Points: the neighbors of each point other than itself, projected on the plane orthogonal to its "
           "normal, sorted by angle; the point is on a boundary when the largest angle between consecutive ones "
           "exceeds `angle` (Linsen & Prautzsch 2001; Bendels et al. 2006). Boundary points that list one another "
           "are one rim. A random sampling has empty sectors of its own: on 50,000 random points of a sphere with "
           "five holes of radius 3, 6 and 10 spacings, the defaults with 32 neighbors find the five (the smallest "
           "rim of 12 points) and groups of at most 4 points where the sampling thins, which `min_points` drops; "
           "16 neighbors flag 7% of the points: give this node KNN k = 32. A rim of a round "
           "hole of radius R sees 2 acos(ρ / 2R) with neighbors within ρ: 116° for R = 3 spacings and k = 32, so "
           "smaller holes need a smaller `weak_angle`, or fewer neighbors. Mesh: each boundary loop is a rim, in "
           "order along it; `angle` is not used. The same result at any thread count.");
}

static Table holesTable(const HoleDetection& found) {
  Table table({"hole", "kind", "points", "diameter"});
  int id = 0;
  for (const DetectedHole& hole : found.holes)
    table.addRow({hole.border ? 0.0 : double(++id), std::string(hole.border ? "border" : "hole"),
                  double(hole.rim.size()), hole.diameter});
  return table;
}

static void runHoleDetect(NodeContext& context) {
  const bool meshWired = context.has("mesh");
  if (meshWired == context.has("points"))
    throw std::invalid_argument(meshWired ? "wire `points` or `mesh`, not both"
                                          : "nothing to look at: wire `points` (with `neighbors`) or `mesh`");
  if (meshWired && context.has("neighbors"))
    throw std::invalid_argument("`neighbors` goes with `points`; a mesh's rims are its boundary loops");
  PointCloud cloud;
  std::vector<std::array<Index, 3>> triangles;
  if (meshWired) {
    const Mesh& mesh = context.in<Mesh>("mesh");
    triangles = mesh.triangles();
    cloud = PointCloud(mesh.vertices());
    for (const Column& column : mesh.vertexColumns()) cloud = cloud.with(column);
    // vertices of no triangle are not on the surface: they would sit in its holes
    std::vector<Index> used, renumber(cloud.size(), KdTree::noIndex);
    for (const auto& triangle : triangles)
      for (const Index v : triangle) renumber[v] = 0;
    for (Index v = 0; v < cloud.size(); ++v)
      if (renumber[v] == 0) {
        renumber[v] = Index(used.size());
        used.push_back(v);
      }
    if (used.size() < cloud.size()) {
      context.note("vertices of no triangle", std::to_string(cloud.size() - used.size()) + ": left out");
      cloud = cloud.selectRows(used);
      for (auto& triangle : triangles)
        for (Index& v : triangle) v = renumber[v];
    }
    if (!cloud.has("normal")) cloud = cloud.with(Column::vectors("normal", meshVertexNormals(cloud.positions(), triangles)));
  } else {
    if (!context.has("neighbors"))
      throw std::invalid_argument("`points` needs its `neighbors` (KNN k = 32 on the same cloud)");
    cloud = context.in<PointCloud>("points");
  }
  if (cloud.size() < 3)
    throw std::invalid_argument("the cloud has " + std::to_string(cloud.size()) +
                                (cloud.size() == 1 ? " point" : " points") + ": a hole needs a surface around it");
  if (!(cloudDiagonal(cloud) > 0))
    throw std::invalid_argument("the " + std::to_string(cloud.size()) +
                                " points are all at one position: no surface, no holes");
  HoleDetectionOptions options;
  options.angleThreshold = context.real("angle") * std::numbers::pi / 180;
  double weak = context.real("weak_angle");
  if (weak > context.real("angle")) {
    context.note("weak_angle", shortNumber(context.real("angle")) + " (angle, below " + shortNumber(weak) + ")");
    weak = context.real("angle");
  }
  options.weakAngleThreshold = weak * std::numbers::pi / 180;
  options.maxHoleDiameter =
      resolveLength(context, "max_hole_diameter", cloud, [&] { return kAutoDiameterShare * cloudDiagonal(cloud); });
  options.minPoints = context.count("min_points");
  const HoleDetection found =
      meshWired ? detectMeshHoles(cloud.positions(), triangles, options)
                : detectHoles(cloud.positions(), cloud.vectors("normal"), neighborsOf(context, cloud), options,
                              context.progress(cloud.size()));

  std::vector<std::int32_t> holeId(cloud.size(), 0);
  int id = 0;
  for (const DetectedHole& hole : found.holes) {
    ++id;
    if (hole.border) continue;
    for (const Index i : hole.rim) holeId[i] = id;
  }
  const std::size_t holes = found.holeCount(), borders = found.holes.size() - holes;
  const auto onRims = std::size_t(std::count(found.boundary.begin(), found.boundary.end(), 1));
  if (!meshWired && 10 * onRims > cloud.size()) {
    const Neighbors& lists = neighborsOf(context, cloud);
    const double mean = double(lists.indices.size()) / double(cloud.size());
    context.warn(std::to_string(onRims) + " of " + std::to_string(cloud.size()) +
                 " points are on a boundary: with " + shortNumber(mean) + " neighbors a point and `angle` " +
                 shortNumber(context.real("angle")) + "°, the sampling's own gaps pass the test; give HoleDetect "
                 "KNN k = 32 or more and an angle of about 115° (the defaults), or check that the normals fit the "
                 "points");
  }
  context.note("holes", std::to_string(holes));
  context.note("borders", std::to_string(borders));
  context.set("points", cloud.with(Column::typed("boundary", 1, found.boundary))
                            .with(Column::typed("hole_id", 1, std::move(holeId))));
  context.set("holes", holesTable(found));
}

void addHoleDetect(Registry& registry) { registry.add(holeDetectSpec(), runHoleDetect); }

}  // namespace pcflow::nodes
