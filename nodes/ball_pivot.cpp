// BallPivot: a triangle mesh through the points by ball pivoting (Bernardini
// et al. 1999), its holes detected and reported, not filled (Digne et al. §5).
#include <algorithm>
#include <cmath>
#include <string>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/meshing/ball_pivoting.hpp"
#include "pcflow/geometry/meshing/mesh_checks.hpp"
#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/cloud_measures.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

// radii: auto, in spacings (docs/meshing.md says how they were chosen)
const std::vector<double> kAutoRadii = {1.5, 3};

static NodeSpec ballPivotSpec() {
  return NodeSpec("BallPivot", "Triangle mesh through the points by ball pivoting (Bernardini et al. 1999); holes "
                               "are kept and reported")
      .category("meshing")
      .version(1)
      .input("points", typeOf<PointCloud>(),
             {.needs = {"normal"},
              .needsOriented = {"normal"},
              .doc = "with oriented normals (OrientNormals): each triangle is wound and its ball placed on the side "
                     "they face"})
      .output("mesh", typeOf<Mesh>(),
              {.adds = {"origin"},
               .passes = "points",
               .doc = "every input point a vertex, in the input's order, with the input's columns and `origin` (the "
                      "input's own, else its row); points no ball reached are vertices of no triangle"})
      .output("holes", typeOf<Table>(),
              {.doc = "one row per boundary loop, longest first: hole (1, 2, ...), edges, length, diameter (of the "
                      "loop's bounding box); an open surface's outer border is one of them"})
      .param(Param::texts("radii").def(std::vector<std::string>{"auto"}).doc(
          "the ball radii ρ, increasing, each a length (0.002, 2 spacing, 0.001 diagonal); each larger ball "
          "pivots again on the boundary the smaller ones left, then seeds where no triangle reached. auto: 1.5 "
          "and 3 spacings"))
      .doc("A seed triangle is three unused points that a ball of radius ρ touches with no point inside, wound so "
           "that its normal agrees with its corners' normals; the ball then pivots around each edge of the front, "
           "away from its triangle, until it touches a point k, and (b, a, k) joins the mesh unless k's ball holds "
           "another point, faces the other way, or would make the mesh non-manifold. Where no ball pivots the edge "
           "stays a boundary edge. The mesh is edge-manifold and consistently oriented: no edge in more than two "
           "triangles, no duplicate, and two triangles on an edge traverse it in opposite directions. The front "
           "is processed in a fixed order (seeds in the k-d tree's leaf order, pivots in batches applied in queue order), the searches and pivots in parallel: the same "
           "mesh at any thread count.");
}

// Each `radii` item as a length for `cloud`, increasing.
static std::vector<double> ballRadii(NodeContext& context, const PointCloud& cloud) {
  std::vector<std::string> items = context.texts("radii");
  if (items.size() == 1 && items[0] == "auto") {
    items.clear();
    for (double spacings : kAutoRadii) items.push_back(std::to_string(spacings) + " spacing");
  }
  const Param lengthParam = [] {
    Param param = Param::length("radii").above(0);
    param.finalize();
    return param;
  }();
  std::vector<double> radii;
  for (const std::string& item : items) {
    if (item == "auto")
      throw std::invalid_argument("radii: auto stands alone (radii: [auto]); otherwise give lengths: 0.002, "
                                  "2 spacing, 0.001 diagonal");
    Length length;
    try {
      length = std::get<Length>(lengthParam.parse(ParamText{.scalar = item}));
    } catch (const ParamError& e) {
      throw std::invalid_argument("radii: '" + item + "': " + e.what() + " (" + e.hint() + ")");
    }
    radii.push_back(resolveLength(context, length, "radii", cloud));
  }
  for (std::size_t i = 1; i < radii.size(); ++i)
    if (!(radii[i] > radii[i - 1]))
      throw std::invalid_argument("radii must increase: " + items[i - 1] + " then " + items[i]);
  return radii;
}

static Table holesTable(Positions vertices, const std::vector<std::array<Index, 3>>& triangles) {
  Table table({"hole", "edges", "length", "diameter"});
  std::size_t id = 0;
  for (const BoundaryLoop& loop : boundaryLoops(vertices, triangles)) {
    std::vector<Vec3> corners;
    for (Index v : loop.vertices) corners.push_back(vertices[v]);
    table.addRow({static_cast<double>(++id), static_cast<double>(loop.vertices.size()), loop.length,
                  boundingBoxDiagonal(corners)});
  }
  return table;
}

static void runBallPivot(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  if (cloud.size() < 3)
    throw std::invalid_argument("the cloud has " + std::to_string(cloud.size()) +
                                (cloud.size() == 1 ? " point" : " points") + ": a triangle needs 3");
  const std::span<const Vec3> normals = cloud.vectors("normal");
  if (std::none_of(normals.begin(), normals.end(), isUsableNormal))
    throw std::invalid_argument("no point has a usable normal (all are zero or not finite: PCAFrame's undefined "
                                "frames, points on a line?); a triangle needs three points with normals");
  const BallPivotOptions options{.radii = ballRadii(context, cloud)};
  if (const double diagonal = cloudDiagonal(cloud); options.radii.back() > 0.1 * diagonal)
    context.warn("the ball radius " + shortNumber(options.radii.back()) + " is " +
                 shortNumber(options.radii.back() / diagonal) + " of the bounding-box diagonal: such a ball bridges "
                 "over the shape's detail and its neighbor lists grow as the square of it; a few spacings is the usual "
                 "scale (auto: 1.5 and 3)");
  const BallPivotMesh pivoted = ballPivot(cloud.positions(), normals, options,
                                          context.progress(ballPivotWork(cloud.size(), options)));
  if (pivoted.triangles.empty()) {
    throw std::invalid_argument("no ball of radius " + shortNumber(options.radii.back()) +
                                " touches three points with none inside" + spacingClause(cloud, "; ") +
                                ": use larger radii (about 1.5 to 3 spacings), or auto");
  }

  MeshBuildOptions build{.nonManifold = NonManifoldFaces::drop};
  for (const Column& column : cloud.columns()) build.vertexColumns.push_back(column);
  if (!cloud.has("origin")) {
    std::vector<Index> rows(cloud.size());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<Index>(i);
    build.origin = std::move(rows);
  }
  std::size_t dropped = 0;
  const std::vector<Vec3> vertices(cloud.positions().begin(), cloud.positions().end());
  Mesh mesh = Mesh::fromArrays(vertices, pivoted.triangles, std::move(build), &dropped);
  if (dropped)
    context.warn(std::to_string(dropped) + " of " + std::to_string(pivoted.triangles.size()) +
                 " triangles would have joined two fans at a vertex in a way the mesh cannot hold: left out");

  const std::vector<std::array<Index, 3>> triangles = mesh.triangles();
  Table holes = holesTable(cloud.positions(), triangles);
  std::vector<std::uint8_t> corner(cloud.size(), 0);
  for (const auto& triangle : triangles)
    for (Index v : triangle) corner[v] = 1;
  const double usedShare = 100.0 * static_cast<double>(std::count(corner.begin(), corner.end(), 1)) /
                           static_cast<double>(cloud.size());
  char used[64];
  std::snprintf(used, sizeof used, "%.2f%%", usedShare);
  context.note("triangles", std::to_string(triangles.size()));
  context.note("vertices used", used);
  context.note("boundary loops", std::to_string(holes.rows().size()));
  context.set("mesh", std::move(mesh));
  context.set("holes", std::move(holes));
}

void addBallPivot(Registry& registry) { registry.add(ballPivotSpec(), runBallPivot); }

}  // namespace pcflow::nodes
