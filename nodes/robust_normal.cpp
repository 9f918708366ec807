// RobustNormal: the M-estimator normal of Mederos, Velho and de Figueiredo
// (2003, eqs. 2-5, 8-9), optionally refined by Newton's method on S^2
// (Algorithm 3.2).
#include "pcflow/geometry/normals/robust_normal.hpp"

#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/fit_columns.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec robustNormalSpec() {
  return NodeSpec("RobustNormal", "Robust normals by an M-estimator: iteratively reweighted second moments "
                                  "(Mederos et al. 2003, eq. 5)")
      .category("frames")
      .version(2)
      .input("points", typeOf<PointCloud>())
      .input("neighbors", typeOf<Neighbors>(),
             {.doc = "built on `points`; the paper's: RadiusGraph with `mode: grown`, `k_seed: 8`, radius sigma_w"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"normal", "normal_status"},
               .status = {{.column = "normal_status", .of = {"normal"}}},
               .unoriented = {"normal"},
               .doc = "unoriented unit normal (zero where undefined), status 0 stable / 1 unstable / 2 undefined"})
      .param(Param::length("sigma_g").def("1 spacing").above(0).doc(
          "σ_g of the Gaussian error norm: neighbors a few σ_g off the plane count as outliers (the paper: the "
          "mean spacing h; 0.12 h for the sharp edges of CAD models)"))
      .param(Param::length("sigma_w").def("2 spacing").above(0).doc(
          "σ_w of the Gaussian spatial weight exp(-d² / (2 σ_w²)) (the paper: 2 h)"))
      .param(Param::integer("iterations").def(5).min(1).max(100).doc(
          "solves of M(n_k) n_{k+1} = λ n_{k+1} from n_0 = 0, the first giving the plain second moments' normal; "
          "stops early once the normal turns by less than 1e-10 rad"))
      .param(Param::boolean("split_starts").def(false).doc(
          "also iterate from the normals of the two halves of the neighborhood on either side of the point (split "
          "across the plain moments' middle axis) and keep the lowest F: near a sharp edge the iteration from the "
          "plain moments alone settles between the faces (docs/design-notes.md); false: the paper's n_0 = 0 only"))
      .param(Param::boolean("newton").def(false).doc(
          "then minimise F by Newton's method on the sphere (Algorithm 4.1), damped as docs/design-notes.md says"))
      .doc("The normal n minimises F(n) = Σ g(n·(q − r)) w(|q − r|) over the neighbors q of each point r, with "
           "g(x) = σ_g² (1 − exp(−x² / (2 σ_g²))): the plane through the point that fits most neighbors, "
           "where PCA averages all of them. Its planes pass through the point itself, so a noisy point tilts "
           "its own plane (RobustDenoise moves the plane too). Fit status: undefined with fewer than 3 "
           "neighbors or collinear ones, unstable with fewer than 6.");
}

static void runRobustNormal(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const Neighbors& neighbors = neighborsOf(context, cloud);
  const RobustNormalOptions options{.sigmaG = resolveLength(context, "sigma_g", cloud),
                                    .sigmaW = resolveLength(context, "sigma_w", cloud),
                                    .iterations = static_cast<int>(context.integer("iterations")),
                                    .splitStarts = context.boolean("split_starts"),
                                    .newton = context.boolean("newton")};
  RobustNormals result = robustNormals(cloud.positions(), neighbors, options, context.progress(cloud.size()));
  Column status = fitStatusColumn(context, "normal_status", result.status, "normals",
                                  "too few or collinear neighbors; their normal is zero");
  context.set("points", cloud.with(Column::vectors("normal", std::move(result.normal))).with(std::move(status)));
}

void addRobustNormal(Registry& registry) { registry.add(robustNormalSpec(), runRobustNormal); }

}  // namespace pcflow::nodes
