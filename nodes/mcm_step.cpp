// MCMStep: mean curvature motion of the raw points by the iterated
// projection filter T_r (Digne, Morel et al. 2011, Theorem 2 and §3), with
// every step kept for BackTrack.
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/smoothing/mean_curvature_motion.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/trajectory.hpp"
#include "pcflow/nodes/cloud_measures.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/origin_column.hpp"

namespace pcflow::nodes {

// §5: "a robust estimate is experimentally attained with 30 neighbors"
constexpr double kAutoNeighbors = 30;

static NodeSpec mcmStepSpec() {
  return NodeSpec("MCMStep", "Scale-space smoothing: iterated projection of each point on the weighted regression "
                             "plane of its ball, a discrete mean curvature motion (Digne et al. 2011, Theorem 2)")
      .category("smoothing")
      .version(1)
      .input("points", typeOf<PointCloud>(),
             {.doc = "raw points; with `normal` (optional), `mean_curvature` takes its sign from it"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"origin", "mean_curvature"},
               .doc = "the points at the last step, without the removed ones; every input column kept; `origin` the "
                      "input row (or the input's own `origin`); `mean_curvature` H = −4 (T_r(P) − P)·n / r² from "
                      "the last step's motion (+1/R on a sphere with outward normals), its magnitude when the input "
                      "has no `normal`"})
      .output("trajectory", typeOf<Trajectory>(),
              {.doc = "every point's position at every step, 0 (raw) to `iterations`, and its raw index: what "
                      "BackTrack returns to"})
      .param(Param::length("radius").def("auto").above(0).allowAuto("about 30 neighbors: π r² = 30 spacing²").doc(
          "r of the balls B(p, r); the motion is H r²/4 a step, so larger smooths more"))
      .param(Param::integer("iterations").def(4).min(1).max(1000).doc(
          "projection steps (the paper: 4 were always enough to mesh)"))
      .doc("Each step projects every point p on the regression plane of B(p, r): the plane through the weighted "
           "centroid O with the normal v of least weighted variance, p ← p − ((p − O)·v) v, where each neighbor q "
           "weighs w(q) = 1/#B(q, r) counted on the input (§3: without it, an uneven sampling drifts and clusters "
           "along the surface). Every point of a step is projected from the previous step's positions, so the "
           "result is the same at any thread count. Points with fewer than 3 neighbors in B(p, r) on the input "
           "are removed (outliers, isolated points: fewer than 0.1% in the paper's scans), and a warning counts "
           "them. A point whose neighbors are collinear stays where it is for that step.");
}

static void runMcmStep(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  if (cloud.size() < 4)
    throw std::invalid_argument("the cloud has " + std::to_string(cloud.size()) + (cloud.size() == 1 ? " point" : " points") +
                                ": a regression plane needs a point and 3 neighbors");
  MeanCurvatureMotionOptions options;
  options.radius = resolveLength(context, "radius", cloud,
                                 [&] { return radiusForNeighbors(cloudSpacing(cloud), kAutoNeighbors); });
  options.iterations = context.count("iterations");
  const std::span<const Vec3> orientation = cloud.has("normal") ? cloud.vectors("normal") : std::span<const Vec3>();
  MeanCurvatureMotion motion = meanCurvatureMotion(cloud.positions(), options, orientation,
                                                   context.progress(meanCurvatureMotionWork(cloud.size(), options)));
  if (motion.kept.size() < 3) {
    throw std::invalid_argument("radius " + shortNumber(options.radius) + " leaves " +
                                std::to_string(motion.kept.size()) + " of " + std::to_string(cloud.size()) +
                                " points with 3 neighbors" + spacingClause(cloud, "; ") + "; use a larger radius, or auto");
  }
  if (motion.removed())
    context.warn(std::to_string(motion.removed()) + " of " + std::to_string(cloud.size()) +
                 " points have fewer than 3 neighbors within r = " + shortNumber(options.radius) + ": removed");
  context.note("removed", std::to_string(motion.removed()));
  if (const double diagonal = cloudDiagonal(cloud); options.radius > 0.1 * diagonal)
    context.warn("the radius " + shortNumber(options.radius) + " is " + shortNumber(options.radius / diagonal) +
                 " of the bounding-box diagonal: each ball holds much of the cloud, so the points are pressed onto "
                 "a few planes and the shape is lost; a few spacings is the usual scale (auto: about 30 neighbors)");

  // `origin`: the input's own when it has one (chained smoothers point into the raw cloud)
  const PointCloud kept = motion.removed() ? cloud.selectRows(motion.kept) : cloud;
  PointCloud smoothed = withOrigin(PointCloud(std::make_shared<const std::vector<Vec3>>(std::move(motion.steps.back())),
                                              kept.columns()),
                                   cloud, motion.kept)
                            .with(Column::scalars("mean_curvature", std::move(motion.meanCurvature)));
  motion.steps.pop_back();
  Trajectory trajectory;
  trajectory.radius = options.radius;
  for (auto& step : motion.steps) trajectory.steps.push_back(std::make_shared<const std::vector<Vec3>>(std::move(step)));
  trajectory.steps.push_back(smoothed.sharedPositions());
  for (double index : smoothed.column("origin").values()) trajectory.origin.push_back(static_cast<Index>(index));
  context.set("points", std::move(smoothed));
  context.set("trajectory", std::move(trajectory));
}

void addMcmStep(Registry& registry) { registry.add(mcmStepSpec(), runMcmStep); }

}  // namespace pcflow::nodes
