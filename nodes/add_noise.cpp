// AddNoise: the survey's perturbation models (§6.2) — position noise, normal
// noise, normal flips, outliers. The ground truth (`truth.*`) is left untouched.
#include "pcflow/geometry/sampling/noise.hpp"

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec addNoiseSpec() {
  return NodeSpec("AddNoise", "Perturb positions and normals with the survey's noise models (§6.2)")
      .category("attributes")
      .version(1)
      .input("points", typeOf<PointCloud>())
      .output("points", typeOf<PointCloud>(),
              {.adds = {"outlier"}, .doc = "perturbed positions (and normal); `outlier` is 1 for outliers"})
      .param(Param::length("position_sigma", LengthUnit::diagonal).def("0").min(0).doc(
          "standard deviation of the Gaussian added to each coordinate; a bare number is a fraction of the "
          "bounding-box diagonal"))
      .param(Param::choice("direction", {"isotropic", "normal"}).def("isotropic").doc(
          "isotropic: the Gaussian is added to each coordinate; normal: one Gaussian times the point's unit "
          "normal (`normal`, or `truth.normal` when the cloud has no `normal`), the noise of a depth sensor"))
      .param(Param::real("normal_sigma").def(0.0).min(0).doc(
          "standard deviation of the Gaussian added to each coordinate of the unit normal, then renormalised"))
      .param(Param::real("flip_probability").def(0.0).min(0).max(1).doc("probability that a normal is negated"))
      .param(Param::real("outlier_probability").def(0.0).min(0).max(1).doc("probability that a point becomes an outlier"))
      .param(Param::length("outlier_sigma", LengthUnit::diagonal).def("0.05").min(0).doc(
          "standard deviation of the extra displacement of outliers; a bare number is a fraction of the diagonal"))
      .param(Param::integer("seed").def(0).min(0).doc("random seed"))
      .doc("Only the positions and the `normal` column change; every other column, `truth.normal` and the "
           "rest of Sample's `truth.*` among them, keeps describing the unperturbed point, so Compare can "
           "measure against it.");
}

static void runAddNoise(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  if (cloud.empty()) throw std::runtime_error("the input cloud is empty");
  NoiseOptions options;
  options.positionSigma = resolveLength(context, "position_sigma", cloud);
  options.positionDirection = parseNoiseDirection(context.text("direction"));
  options.normalSigma = context.real("normal_sigma");
  options.flipProbability = context.real("flip_probability");
  options.outlierProbability = context.real("outlier_probability");
  options.outlierSigma = resolveLength(context, "outlier_sigma", cloud);
  options.seed = static_cast<std::uint64_t>(context.integer("seed"));
  const bool perturbsNormals = options.normalSigma > 0 || options.flipProbability > 0;
  if (perturbsNormals && !cloud.has("normal"))
    throw std::runtime_error("normal_sigma and flip_probability need a `normal` column; the cloud has none");
  const bool alongNormal = options.positionDirection == NoiseDirection::normal && options.positionSigma > 0;
  const char* normalColumn = cloud.has("normal") ? "normal" : "truth.normal";
  if (alongNormal && !cloud.has(normalColumn))
    throw std::runtime_error("direction: normal needs a `normal` or `truth.normal` column; the cloud has neither");
  // the normals perturbed (perturbsNormals: always `normal`) are those the noise moves along
  const std::span<const Vec3> normals =
      perturbsNormals || alongNormal ? cloud.vectors(normalColumn) : std::span<const Vec3>();
  NoiseResult noisy = addNoise(cloud.positions(), normals, options, context.progress(cloud.size()));

  std::vector<std::uint8_t> outlier(noisy.isOutlier.begin(), noisy.isOutlier.end());
  PointCloud result =
      cloud.withPositions(std::move(noisy.positions)).with(Column::typed("outlier", 1, std::move(outlier)));
  if (perturbsNormals) result = result.with(Column::vectors("normal", std::move(noisy.normals)));
  context.set("points", std::move(result));
}

void addAddNoise(Registry& registry) { registry.add(addNoiseSpec(), runAddNoise); }

}  // namespace pcflow::nodes
