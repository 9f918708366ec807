// MLSProject: the two-step MLS projection of the MLS smoothing notes (Alexa
// et al. 2003): a reference plane by Newton's method on E(n, t), then a
// polynomial height over it, evaluated at the point's foot.
#include "pcflow/geometry/smoothing/mls_projection.hpp"

#include <string>

#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/fit_columns.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/origin_column.hpp"

namespace pcflow::nodes {

static NodeSpec mlsProjectSpec() {
  return NodeSpec("MLSProject", "Projection onto the moving least-squares surface: reference plane, then a polynomial "
                                "height over it (Alexa et al. 2003, the MLS smoothing notes)")
      .category("smoothing")
      .version(2)
      .input("points", typeOf<PointCloud>(),
             {.doc = "with `normal` (optional): the output normals take its signs, so outward normals stay outward"})
      .input("neighbors", typeOf<Neighbors>(), {.doc = "built on `points` (KNN or RadiusGraph of the same cloud)"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"origin", "displacement", "normal", "mls_status"},
               .status = {{.column = "mls_status", .of = {"displacement", "normal"}}},
               .unoriented = {"normal"},
               .signsFromInput = true,
               .doc = "the projected points; `origin` the input row (or the input's own `origin`), `displacement` the "
                      "signed length of the move, positive along `normal`, `normal` the fitted polynomial's unit "
                      "normal (zero where undefined); status 0 stable / 1 unstable / 2 undefined"})
      .param(Param::length("radius").def("auto").above(0).allowAuto("each neighborhood's farthest neighbor").doc(
          "h of the Gaussian weight θ(d) = exp(-d²/h²); any width, however large"))
      .param(Param::integer("degree").def(2).min(1).max(2).doc(
          "the height polynomial's degree: 1 (a plane, biased inward on curved surfaces by about 0.2 h² × "
          "curvature) or 2 (a quadric, no such bias)"))
      .doc("Step 1 finds the plane (n, t) through q = r + t n that minimises Σ (n·(p_i − r − t n))² θ(‖p_i − q‖), "
           "from t = 0 and the weighted PCA normal, by Newton's method on the sphere of normals and t (damped where "
           "the Hessian is not positive definite). Step 2 fits the height g(x, y) over that plane by least squares "
           "weighted by θ(‖p_i − q‖); the point moves to q + g(0, 0) n, along n. Every point is projected from the "
           "input positions, never from points already moved, so the result is the same at any thread count. "
           "Any radius works: the fit runs in units of min(h, the farthest neighbor), so a radius far beyond the "
           "neighborhood gives the unweighted least-squares fit. No point moves farther than that reach (the ball "
           "its neighbors lie in), and none by a fit whose height has a noise gain sqrt(Σ l_j²) ≥ 1, where "
           "g(0, 0) = Σ l_j h_j: such a near-interpolating fit (a quadric through 6 to 8 neighbors) would not "
           "reduce the point's noise, so the point stays. Status: undefined (the point stays, `displacement` 0, "
           "`normal` zero) for those, with fewer distinct neighbors than the polynomial's coefficients (3, 6), a "
           "degenerate neighborhood (on a line, or footprints on a conic for degree 2), a radius so small that too "
           "few neighbors carry weight, or an empty list; the warning counts each cause and says what to change. "
           "Unstable with fewer than twice the coefficients, when fewer neighbors than the coefficients carry weight "
           "in effect ((Σθ)² / Σθ², a radius narrower than the neighborhood), or when Newton did not converge in "
           "20 steps.");
}

static void runMlsProject(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const Neighbors& neighbors = neighborsOf(context, cloud);
  MlsProjectionOptions options;
  // auto: radius 0, which mlsProject reads as each neighborhood's farthest neighbor
  if (context.length("radius").unit != LengthUnit::automatic) options.radius = resolveLength(context, "radius", cloud);
  options.degree = static_cast<int>(context.integer("degree"));
  const std::span<const Vec3> orientation = cloud.has("normal") ? cloud.vectors("normal") : std::span<const Vec3>();
  MlsProjection projected = mlsProject(cloud.positions(), neighbors, options, orientation, context.progress(cloud.size()));

  if (projected.emptyNeighborhoods)
    context.warn(std::to_string(projected.emptyNeighborhoods) + " of " + std::to_string(cloud.size()) +
                 " points have no neighbors: left where they are");
  Column status = fitStatusColumn(context, "mls_status", projected.status, "projections",
                                  "those points stay, their normal is zero: " + describeUndefined(projected));
  context.set("points", withOrigin(cloud.withPositions(std::move(projected.positions))
                                       .with(Column::scalars("displacement", std::move(projected.displacement)))
                                       .with(Column::vectors("normal", std::move(projected.normal)))
                                       .with(std::move(status)),
                                   cloud));
}

void addMlsProject(Registry& registry) { registry.add(mlsProjectSpec(), runMlsProject); }

}  // namespace pcflow::nodes
