// RobustDenoise: the robust smoothing operator Q(r) = r + t n of Mederos,
// Velho and de Figueiredo (2003, Algorithm 3.1), or its first step,
// Fleishman et al.'s bilateral filter, or (method mls) the MLS projection
// with the same spatial weight, so that one pipeline compares all three.
#include <cmath>

#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/geometry/smoothing/mls_projection.hpp"
#include "pcflow/geometry/smoothing/robust_denoise.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/fit_columns.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/origin_column.hpp"

namespace pcflow::nodes {

static NodeSpec robustDenoiseSpec() {
  return NodeSpec("RobustDenoise", "Feature-preserving denoising: each point moves along a robust normal to the "
                                   "plane most of its neighbors fit (Mederos et al. 2003, Algorithm 3.1)")
      .category("smoothing")
      .version(3)
      .input("points", typeOf<PointCloud>())
      .input("neighbors", typeOf<Neighbors>(),
             {.doc = "built on `points`; the paper's: RadiusGraph with `mode: grown`, `k_seed: 8`, radius sigma_w"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"origin", "displacement", "normal", "normal_status"},
               .status = {{.column = "normal_status", .of = {"normal"}}},
               .unoriented = {"normal"},
               .signsFromInput = true,
               .doc = "the moved points; `origin`: the input's `origin` if it has one, else each point's index; "
                      "`displacement`: the total move's length, signed by `normal` (t after one pass); `normal`: "
                      "with the signs of the input's `normal` when it has one (else unoriented), zero where "
                      "undefined; status "
                      "0 stable / 1 unstable / 2 undefined (left where it was)"})
      .param(Param::choice("method", {"mederos", "fleishman", "mls"}).def("mederos").doc(
          "mederos: alternate the normal (Newton on the sphere) and the offset t (the fixed point of eq. 7) until "
          "t settles; fleishman: the robust normal, then one step of eq. 7 from t = 0, which is Fleishman et "
          "al.'s bilateral filter; mls: MLSProject's projection (degree 2) with the kernel h = √2 σ_w, whose "
          "weight exp(−d²/h²) is the spatial weight w above (sigma_g, tolerance, max_iterations and split_starts "
          "do not apply; one pass)"))
      .param(Param::length("sigma_g").def("1 spacing").above(0).doc(
          "σ_g of the Gaussian error norm: neighbors a few σ_g off the plane count as outliers, so smaller keeps "
          "finer features (the paper: h; 0.12 h for the sharp edges of CAD models)"))
      .param(Param::length("sigma_w").def("2 spacing").above(0).doc(
          "σ_w of the Gaussian spatial weight (the paper: 2 h), and the radius of the neighborhoods later passes "
          "grow"))
      .param(Param::length("tolerance").def("0.001 spacing").above(0).doc(
          "mederos: stop once t moves by less than this, in Algorithm 3.1 and in each eq. 7 iteration"))
      .param(Param::integer("max_iterations").def(20).min(1).max(1000).doc(
          "mederos: alternations at most, and eq. 7 steps at most within each"))
      .param(Param::boolean("split_starts").def(false).doc(
          "also start the first normal from the two half-neighborhoods' normals and keep the lowest F: keeps "
          "sharp edges with a small sigma_g (about 0.25 spacing, sigma_w 4 spacing; RobustNormal's split_starts), "
          "changes nothing with the default sigma_g and cost 25-77% more time at 10^6 points of a noisy cube; "
          "false: the paper's n_0 = 0 only"))
      .param(Param::integer("passes").def(1).min(1).max(100).doc(
          "run the whole filter this many times; passes after the first grow fresh neighborhoods on the moved "
          "points (radius sigma_w, steps to `k_seed` nearest neighbors)"))
      .param(Param::integer("k_seed").def(8).min(1).max(1000).doc(
          "passes after the first: the nearest neighbors each growing step may go to (the paper: 8); on a cloud of "
          "at most k_seed points, all the others"))
      .param(Param::integer("max_neighbors").def(0).min(0).max(100000).doc(
          "passes after the first: keep at most this many of each grown neighborhood, the nearest (as RadiusGraph's "
          "max_neighbors, which the first pass's neighbors come from); 0: all"))
      .doc("(n, t) minimises Σ g(n·(q − r) − t) w(|q − r|) over the neighbors q of each point r, with "
           "g(x) = σ_g² (1 − exp(−x² / (2 σ_g²))) and w(d) = exp(−d² / (2 σ_w²)), and r moves to r + t n. Every "
           "point is computed from the positions its pass started with, so the result does not depend on the "
           "order of the points or the thread count. Points with fewer than 3 neighbors, or collinear ones, "
           "stay where they are, with a warning that counts them.");
}

// The moved cloud with the node's columns, whichever method moved it.
// `undefinedWhy`: the warning's reason for the points left where they were.
static PointCloud movedCloud(NodeContext& context, const PointCloud& cloud, std::vector<Vec3> position,
                             std::vector<double> displacement, std::vector<Vec3> normal,
                             const std::vector<FitStatus>& normalStatus, const std::string& undefinedWhy) {
  Column status = fitStatusColumn(context, "normal_status", normalStatus, "normals", undefinedWhy);
  return withOrigin(cloud.withPositions(std::move(position))
                        .with(Column::scalars("displacement", std::move(displacement)))
                        .with(Column::vectors("normal", std::move(normal)))
                        .with(std::move(status)),
                    cloud);
}

static void runMlsMethod(NodeContext& context, const PointCloud& cloud, const Neighbors& neighbors) {
  if (context.integer("passes") != 1)
    throw std::invalid_argument("passes: method mls runs one pass (MLS projection is not iterated); set passes: 1 "
                                "or use method mederos or fleishman");
  const MlsProjectionOptions options{.radius = std::sqrt(2.0) * resolveLength(context, "sigma_w", cloud), .degree = 2};
  const std::span<const Vec3> orientation = cloud.has("normal") ? cloud.vectors("normal") : std::span<const Vec3>();
  MlsProjection projected = mlsProject(cloud.positions(), neighbors, options, orientation, context.progress(cloud.size()));
  if (projected.emptyNeighborhoods)
    context.warn(std::to_string(projected.emptyNeighborhoods) + " of " + std::to_string(cloud.size()) +
                 " points have no neighbors: left where they are");
  context.set("points", movedCloud(context, cloud, std::move(projected.positions), std::move(projected.displacement),
                                   std::move(projected.normal), projected.status,
                                   "those points stayed where they were, their normal is zero: " +
                                       describeUndefined(projected)));
}

static void runRobustDenoise(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const Neighbors& neighbors = neighborsOf(context, cloud);
  if (context.text("method") == "mls") return runMlsMethod(context, cloud, neighbors);
  const RobustDenoiseOptions options{.method = parseDenoiseMethod(context.text("method")),
                                     .sigmaG = resolveLength(context, "sigma_g", cloud),
                                     .sigmaW = resolveLength(context, "sigma_w", cloud),
                                     .tolerance = resolveLength(context, "tolerance", cloud),
                                     .maxIterations = static_cast<int>(context.integer("max_iterations")),
                                     .splitStarts = context.boolean("split_starts"),
                                     .passes = static_cast<int>(context.integer("passes")),
                                     .kSeed = context.count("k_seed"),
                                     .maxNeighbors = context.count("max_neighbors")};
  if (options.passes > 1 && options.maxNeighbors > 0 && options.maxNeighbors < 3)
    throw std::invalid_argument("max_neighbors: " + std::to_string(options.maxNeighbors) +
                                " leaves later passes fewer than the 3 neighbors a plane needs; use 0 (all) or at "
                                "least 3");
  // every pass counts its points, and each rebuild of the neighborhoods too
  const std::size_t work = cloud.size() * static_cast<std::size_t>(2 * options.passes - 1);
  RobustDenoised result = robustDenoise(cloud.positions(), neighbors, options, context.progress(work));
  // the input's own normals give the unoriented robust ones their signs
  if (cloud.has("normal")) orientLike(result.normal, result.displacement, cloud.vectors("normal"));
  for (std::size_t pass = 0; pass + 1 < result.unmoved.size(); ++pass)
    if (result.unmoved[pass])
      context.warn(std::to_string(result.unmoved[pass]) + " of " + std::to_string(cloud.size()) +
                   " points had too few or collinear neighbors in pass " + std::to_string(pass + 1) +
                   " and stayed where they were in it");
  context.set("points", movedCloud(context, cloud, std::move(result.position), std::move(result.displacement),
                                   std::move(result.normal), result.status,
                                   "too few or collinear neighbors: those points stayed where they were, their "
                                   "normal is zero"));
}

void addRobustDenoise(Registry& registry) { registry.add(robustDenoiseSpec(), runRobustDenoise); }

}  // namespace pcflow::nodes
