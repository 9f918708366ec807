// CurvatureEstimator: the survey's differential estimators (Table 1) on each
// point's neighbor list: normal, principal curvatures and directions, H, K.
#include "pcflow/geometry/curvature/curvature_estimation.hpp"

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/cloud_measures.hpp"
#include "pcflow/nodes/fit_columns.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/neighbor_check.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static std::vector<std::string> methodChoices() {
  std::vector<std::string> names;
  for (auto name : curvatureMethodNames()) names.emplace_back(name);
  return names;
}

static NodeSpec curvatureEstimatorSpec() {
  return NodeSpec("CurvatureEstimator",
                  "Normal, principal curvatures and directions, mean and Gauss curvature of each neighborhood "
                  "(the survey's estimators)")
      .category("curvature")
      .version(1)
      .input("points", typeOf<PointCloud>(),
             {.needsFor =
                  [](const ParamValues& params) {
                    const auto method = parseCurvatureMethod(std::get<std::string>(params.at("method")));
                    return needsNormals(method) ? std::vector<std::string>{"normal"}
                                                        : std::vector<std::string>{};
                  },
              .doc = "with `normal` for Mean, NormCov2D/3D, ShapeOperator, APSS, ASO, Varifolds, AvgHexagram, auto (oriented) and "
                     "UnorientedSphere (any sign); when present, every estimate takes the sign of the point's own normal"})
      .input("neighbors", typeOf<Neighbors>(),
             {.optional = true,
              .doc = "each point's neighborhood (KNN or RadiusGraph of `points`); unwired: the ball of `radius` around each point "
                     "(survey §6.4), which `radius` must then give"})
      .output("points", typeOf<PointCloud>(),
              {.adds = {"normal", "kmin", "kmax", "mean_curvature", "gauss_curvature", "dmin", "dmax",
                        "curvature_status"},
               .status = {{.column = "curvature_status",
                           .of = {"kmin", "kmax", "mean_curvature", "gauss_curvature", "dmin", "dmax", "normal"}}},
               .unoriented = {"normal"},
               .signsFromInput = true,
               .doc = "NaN where a method does not estimate a quantity or the fit is undefined; status 0 stable / "
                      "1 unstable / 2 undefined"})
      .param(Param::choice("method", methodChoices()).def("Jet").doc(
          "Mean: local averaging (survey eq. 13-16); Cov2D: covariance of height-weighted offsets (eq. 18-20: "
          "directions; values from the height-weighted moments); NormCov2D, NormCov3D: covariance of the normals "
          "(eq. 21, 17; one computation, unsigned); ShapeOperator: least-squares map from positions to normals "
          "(eq. 22-24); PCA: plane fit, the normal only (eq. 26-28); Monge2: quadric height field over the PCA "
          "plane (eq. 32-34); PCMLS: parabolic cylinder along the quadric's dominant direction, K = 0 (eq. 35-37); "
          "Jet: osculating jet of `degree`, its frame refined once (Cazals-Pouget); WaveJets: the same height "
          "field read in the wavejet basis (eq. 39-43); Sphere: Pratt's algebraic sphere (eq. 44-46); APSS: the "
          "oriented algebraic sphere (Guennebaud-Gross); UnorientedSphere: the sphere whose gradient best aligns "
          "with normals of any sign (Chen et al. 2013); ASO: APSS's field differentiated through its kernel "
          "(eq. 47-50); Quadric3D: a general implicit quadric (Douros-Buxton), read by Goldman's formulas; "
          "Varifolds: weak second fundamental form with the bump kernel's derivative (eq. 55-56); "
          "AvgHexagram: corrected normal current on two averaged triangles (eq. 51-54); auto: the degree-4 jet "
          "where it fits 30 or more neighbors to 1e-3 of the radius (clean data), else the corrected normal "
          "current of four turned hexagrams (see docs/curvature.md)"))
      .param(Param::choice("kernel", kernelChoices({"default"})).def("default").doc(
          "weight Ω(d / radius); default: the survey's experiments (Table 2): constant for Jet and AvgHexagram, bump "
          "for Varifolds, biweight otherwise"))
      .param(Param::length("radius").def("auto").above(0).allowAuto("each neighborhood's farthest neighbor").doc(
          "kernel support radius, and the neighborhood ball when `neighbors` is not wired"))
      .param(Param::integer("mls_iterations").def(0).min(0).max(100).doc(
          "0: evaluate once at each point; n > 0: n times, move the evaluation point to its projection on the "
          "fitted surface (the method's sphere, height field or quadric; the PCA plane for the others) and refit "
          "with the neighbors re-collected there (survey §5.3); the estimate is the last one, at the moved point"))
      .param(Param::integer("degree").def(2).min(1).max(4).doc(
          "Jet and WaveJets (2 to 4): polynomial degree; needs (d+1)(d+2)/2 neighbors (6 for 2, 15 for 4)"))
      .doc("Curvature is positive where the surface bends away from the output normal: with outward normals in, "
           "a sphere of radius R gets H = 1/R. Without input normals, Monge2, Jet and Sphere keep the side of "
           "their own fit (Sphere: H >= 0), so H is a signed value relative to the `normal` they output. "
           "Frames are centred at the query point. Fit status: undefined with too few neighbors for the "
           "method or a degenerate (collinear) neighborhood, unstable with fewer than about twice the minimum.");
}

static void runCurvatureEstimator(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  CurvatureOptions options;
  options.method = parseCurvatureMethod(context.text("method"));
  options.kernel = context.text("kernel") == "default" ? defaultKernel(options.method) : parseKernel(context.text("kernel"));
  if (context.length("radius").unit != LengthUnit::automatic) options.radius = resolveLength(context, "radius", cloud);
  options.degree = static_cast<int>(context.integer("degree"));
  options.mlsIterations = static_cast<int>(context.integer("mls_iterations"));
  NeighborLists balls;
  if (!context.has("neighbors")) {
    if (options.radius == 0)
      throw std::runtime_error("without a `neighbors` input the neighborhoods are balls of `radius`: set radius "
                               "(a length, or `N spacing`), or wire KNN or RadiusGraph into `neighbors`");
    const ProgressFn progress = context.progress(cloud.size(), 0, 0.5);
    balls = radiusAll(*cloudTree(cloud, progress), options.radius, 0, true, progress);
  }
  const NeighborLists& neighbors =
      context.has("neighbors") ? static_cast<const NeighborLists&>(neighborsOf(context, cloud)) : balls;
  const std::span<const Vec3> normals = cloud.has("normal") ? cloud.vectors("normal") : std::span<const Vec3>();
  // the estimates take the progress line's second half when the balls took its first
  CurvatureEstimates e = estimateCurvature(cloud.positions(), normals, neighbors, options,
                                           context.progress(cloud.size(), context.has("neighbors") ? 0 : 0.5, 1));

  Column status = fitStatusColumn(context, "curvature_status", e.status, "estimates",
                                  "too few or degenerate neighbors; their values are NaN");
  PointCloud result = cloud.with(Column::scalars("kmin", std::move(e.kmin)))
                          .with(Column::scalars("kmax", std::move(e.kmax)))
                          .with(Column::scalars("mean_curvature", std::move(e.meanCurvature)))
                          .with(Column::scalars("gauss_curvature", std::move(e.gaussCurvature)))
                          .with(Column::vectors("dmin", std::move(e.dmin)))
                          .with(Column::vectors("dmax", std::move(e.dmax)))
                          .with(std::move(status))
                          .with(Column::vectors("normal", std::move(e.normal)));
  context.set("points", std::move(result));
}

void addCurvatureEstimator(Registry& registry) { registry.add(curvatureEstimatorSpec(), runCurvatureEstimator); }

}  // namespace pcflow::nodes
