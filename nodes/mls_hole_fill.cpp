// MLSHoleFill: each hole HoleDetect found, filled with new points: its ring
// parameterized (FloaterParam), Poisson-disk samples in the hole at the
// ring's density, each lifted to the surface by an MLS bi-quadratic fit.
#include <algorithm>
#include <map>
#include <string>

#include "pcflow/geometry/holes/hole_filling.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec mlsHoleFillSpec() {
  return NodeSpec("MLSHoleFill", "Fills each hole with new points on the MLS surface of its surroundings: the ring "
                                 "parameterized into the plane, Poisson-disk samples at the ring's density, each "
                                 "lifted by a bi-quadratic fit")
      .category("holes")
      .version(1)
      .input("points", typeOf<PointCloud>(),
             {.needs = {"normal", "boundary", "hole_id"},
              .needsOriented = {"normal"},
              .doc = "HoleDetect's points: oriented `normal`, `boundary`, `hole_id` (a hole's number, 1 or more; 0 or "
                     "less: none)"})
      .input("neighbors", typeOf<Neighbors>(), {.doc = "built on `points` (HoleDetect's)"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"filled", "normal", "hole_id"},
               .passes = "points",
               .doc = "the input's points, then the new ones hole by hole, each from its rim inward: `filled` 0 "
                      "for the input's, 1 for new points, whose `normal` is the fit's (oriented like their "
                      "neighbors'), `hole_id` the hole they fill, and 0 in every other column; the input's `origin` "
                      "is dropped (a new point has no raw point)"})
      .output("holes", typeOf<Table>(),
              {.doc = "one row per hole: hole, diameter, rim points, ring points, spacing (of the new points), "
                      "added, max residual (the largest RMS distance of a fit's neighbors from its bi-quadratic), "
                      "stretch and flipped (of the ring's parameterization), problem (why it was not filled, or "
                      "empty)"})
      .param(Param::length("ring_width").def("10 spacing").above(0).doc(
          "the ring parameterized about a hole: the points within this distance of its rim"))
      .param(Param::integer("neighbors").def(24).min(10).max(1000).doc(
          "the MLS fit of each new point: its nearest points, ring and new ones already lifted"))
      .param(Param::integer("seed").def(0).min(0).doc("the Poisson-disk sampling's random seed"))
      .doc("Per hole (the notes' \"MLS Projection - For Hole filling\"; Wang & Oliveira 2003): the points within "
           "`ring_width` of the rim are parameterized into the plane by a least-squares conformal map (FloaterParam "
           "with `boundary: free`, so that the hole keeps its shape); the hole is the region of the plane the ring "
           "encloses and does not cover. Samples are placed there by Poisson-disk sampling (Bridson 2007) at the "
           "ring's own spacing, measured on the surface through the local affine map from the plane, so that the "
           "new points match the rim's density; each is then lifted, from the rim inward, by the MLS projection "
           "with t = 0 (the weighted-PCA plane of its `neighbors` nearest points, a bi-quadratic height over it "
           "evaluated at the sample), every lifted point joining the fits that follow. A hole that cannot be "
           "filled (fewer than 6 rim points, a ring that reaches the outer border or is not a disc, a hole the "
           "ring does not enclose) is reported by a warning and in the table, and the others are filled. Holes "
           "are filled in parallel, each in a fixed order: the same points at any thread count.");
}

static void runMlsHoleFill(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  if (cloud.size() < 3)
    throw std::invalid_argument("the cloud has " + std::to_string(cloud.size()) +
                                (cloud.size() == 1 ? " point" : " points") + ": no surface to fill");
  const Neighbors& neighbors = neighborsOf(context, cloud);
  const std::span<const double> boundary = cloud.scalars("boundary"), holeId = cloud.scalars("hole_id");
  // the rims by the hole ids present (HoleDetect's 1, 2, ...); boundary points of no hole are a border's
  std::map<std::int64_t, std::vector<Index>> byId;
  std::vector<std::uint8_t> border(cloud.size(), 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (holeId[i] >= 1) byId[std::int64_t(holeId[i])].push_back(Index(i));
    else if (boundary[i] != 0) border[i] = 1;
  }
  std::vector<std::int64_t> ids;
  std::vector<std::vector<Index>> rims;
  for (auto& [id, rim] : byId) {
    ids.push_back(id);
    rims.push_back(std::move(rim));
  }
  HoleFillOptions options;
  options.ringWidth = resolveLength(context, "ring_width", cloud);
  options.mlsNeighbors = context.count("neighbors");
  options.seed = std::uint64_t(context.integer("seed"));
  const HoleFilling filling = fillHoles(cloud.positions(), cloud.vectors("normal"), neighbors, rims, options, border,
                                        context.progress(rims.size()));

  Table table({"hole", "diameter", "rim points", "ring points", "spacing", "added", "max residual", "stretch",
               "flipped", "problem"});
  std::size_t filledHoles = 0;
  std::vector<std::string> empty;  // the ids of the rims with no room for a point
  for (std::size_t h = 0; h < filling.holes.size(); ++h) {
    const FilledHole& hole = filling.holes[h];
    table.addRow({double(ids[h]), hole.diameter, double(hole.rimPoints), double(hole.ringPoints), hole.spacing,
                  double(hole.added), hole.maxResidual, hole.stretch, double(hole.flippedTriangles), hole.problem});
    if (hole.added) ++filledHoles;
    if (hole.problem == kNothingToFill) empty.push_back(std::to_string(ids[h]));
    else if (!hole.problem.empty())
      context.warn("hole " + std::to_string(ids[h]) + " (diameter " + shortNumber(hole.diameter) + ", " +
                   std::to_string(hole.rimPoints) + " rim points) not filled: " + hole.problem);
  }
  if (!empty.empty()) {
    std::string list;
    for (std::size_t k = 0; k < std::min<std::size_t>(empty.size(), 10); ++k) list += (k ? ", " : "") + empty[k];
    if (empty.size() > 10) list += ", ...";
    context.warn(std::to_string(empty.size()) + (empty.size() == 1 ? " rim encloses" : " rims enclose") +
                 " no room for a point (gaps of the sampling, not holes): hole " + list + "; nothing added there");
  }
  const std::size_t n = cloud.size(), added = filling.points.size();
  // `filled` 1 on the new points, and on the input's own new points (a cloud filled before)
  std::vector<std::uint8_t> filled(n + added, 1);
  for (std::size_t i = 0; i < n; ++i) filled[i] = cloud.has("filled") && cloud.column("filled").at(i) != 0;
  std::vector<Vec3> normals(cloud.vectors("normal").begin(), cloud.vectors("normal").end());
  normals.insert(normals.end(), filling.normals.begin(), filling.normals.end());
  std::vector<double> newIds(holeId.begin(), holeId.end());
  for (const int h : filling.hole) newIds.push_back(double(ids[std::size_t(h)]));
  // `origin` maps a row to a raw point, which a new point has none of: dropped, so that a smoother
  // downstream (MCMStep, BackTrack) numbers the rows afresh
  PointCloud result = cloud.without("origin").withRowsAppended(filling.points);
  const ColumnType idType = cloud.column("hole_id").type();
  ColumnValues idValues(idType, newIds.size());
  for (std::size_t i = 0; i < newIds.size(); ++i) idValues.set(i, newIds[i]);
  result = result.with(Column::typed("filled", 1, std::move(filled)))
               .with(Column::vectors("normal", std::move(normals)))
               .with(Column::fromValues("hole_id", 1, std::move(idValues)));
  context.note("holes filled", std::to_string(filledHoles) + " of " + std::to_string(filling.holes.size()));
  context.note("points added", std::to_string(added));
  context.set("points", std::move(result));
  context.set("holes", std::move(table));
}

void addMlsHoleFill(Registry& registry) { registry.add(mlsHoleFillSpec(), runMlsHoleFill); }

}  // namespace pcflow::nodes
