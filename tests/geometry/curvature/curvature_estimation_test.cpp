// estimateCurvature against the exact curvature of sampled shapes: every
// sphere-type method gives H = 1/R on a sphere to 1e-6, a plane gives 0,
// the polynomial fits converge on a torus, signs follow the input normals.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "pcflow/geometry/curvature/curvature_estimation.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/sampling/noise.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;

namespace {

double rmsError(const std::vector<double>& estimate, const std::vector<double>& truth) {
  double sum = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) sum += (estimate[i] - truth[i]) * (estimate[i] - truth[i]);
  return std::sqrt(sum / static_cast<double>(truth.size()));
}

std::size_t countStatus(const CurvatureEstimates& e, FitStatus status) {
  return static_cast<std::size_t>(std::count(e.status.begin(), e.status.end(), status));
}

}  // namespace

TEST_CASE("curvature on a sphere: sphere fits exact, polynomial fits close, signs from the normals", "[curvature]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 20000, .seed = 1, .radius = 0.5});
  const NeighborLists knn = knnAll(sphere.positions, {.k = 30});
  const std::vector<double> truth(sphere.positions.size(), 2.0);  // 1 / R, outward normals
  struct Case {
    CurvatureMethod method;
    int degree;
    double tolerance;  // RMS of H - 1/R
  };
  // Sphere and APSS fit the sampled sphere exactly (rounding only). A
  // 30-neighbor disk on R = 0.5 has radius about 0.02 (sqrt(30/20000 * area / pi)):
  // Monge2 misses the quartic term, O(r^2 / R^3) ~ 4e-3 relative to H = 2;
  // the degree-4 jet O(r^4) ~ 1e-6. Mean is biased by the neighborhood's
  // asymmetry: a k-nearest neighborhood's barycentre is off the query along
  // the surface by |q̄_t|, of mean square (r^2 / 2) / k_eff, and n̄ tilts by
  // |q̄_t| / R toward it, which leaks |q̄_t|^2 / R into the height; relative
  // to H r^2 / 4 that is 2 / k_eff: 7% for k = 30 uniform weights, about 13%
  // with the biweight's effective k_eff ~ k / 2. Measured 11%.
  // ShapeOperator and the normal covariances are exact too: on a sphere
  // n_i - n = (p_i - x) / R exactly, in any tangent frame.
  for (const Case& c : {Case{CurvatureMethod::sphere, 2, 1e-6}, Case{CurvatureMethod::apss, 2, 1e-6},
                        Case{CurvatureMethod::shapeOperator, 2, 1e-6}, Case{CurvatureMethod::unorientedSphere, 2, 1e-6},
                        Case{CurvatureMethod::normCov2D, 2, 1e-6}, Case{CurvatureMethod::normCov3D, 2, 1e-6},
                        Case{CurvatureMethod::jet, 4, 1e-4}, Case{CurvatureMethod::jet, 2, 2e-2},
                        Case{CurvatureMethod::monge2, 2, 2e-2}, Case{CurvatureMethod::mean, 2, 0.15}}) {
    INFO(curvatureMethodName(c.method) << " degree " << c.degree);
    const CurvatureEstimates e = estimateCurvature(sphere.positions, sphere.normal, knn,
                                                   {.method = c.method, .kernel = defaultKernel(c.method), .degree = c.degree});
    CHECK(countStatus(e, FitStatus::stable) == sphere.positions.size());
    CHECK(rmsError(e.meanCurvature, truth) < c.tolerance * 2);
    for (std::size_t i = 0; i < sphere.positions.size(); i += 997) CHECK(e.normal[i].dot(sphere.normal[i]) > 0.999);
  }
  // without normals, the sphere fit keeps u_q >= 0: H = +1/R for a sphere seen from outside
  const CurvatureEstimates unsigned_ = estimateCurvature(sphere.positions, {}, knn, {.method = CurvatureMethod::sphere});
  CHECK(rmsError(unsigned_.meanCurvature, truth) < 2e-6);
  // inward normals turn every estimate
  std::vector<Vec3> inward(sphere.normal.size());
  for (std::size_t i = 0; i < inward.size(); ++i) inward[i] = -sphere.normal[i];
  const CurvatureEstimates turned = estimateCurvature(sphere.positions, inward, knn, {.method = CurvatureMethod::jet, .degree = 4});
  CHECK(rmsError(turned.meanCurvature, std::vector<double>(truth.size(), -2.0)) < 2e-4);
  // normals of random signs: UnorientedSphere still finds |H| = 1/R, each
  // point's sign that of its own normal
  std::vector<Vec3> mixed(sphere.normal);
  std::vector<double> signedTruth(truth);
  for (std::size_t i = 0; i < mixed.size(); i += 3) {
    mixed[i] = -mixed[i];
    signedTruth[i] = -signedTruth[i];
  }
  const CurvatureEstimates unoriented =
      estimateCurvature(sphere.positions, mixed, knn, {.method = CurvatureMethod::unorientedSphere});
  CHECK(rmsError(unoriented.meanCurvature, signedTruth) < 2e-6);
}

TEST_CASE("curvature on a torus: the degree-4 jet follows kmin and kmax, directions included", "[curvature]") {
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = 50000, .seed = 2});
  const NeighborLists knn = knnAll(torus.positions, {.k = 40});
  const CurvatureEstimates e =
      estimateCurvature(torus.positions, torus.normal, knn, {.method = CurvatureMethod::jet, .kernel = Kernel::constant, .degree = 4});
  // The torus's curvatures span [-1.9, 2.9]; a degree-4 jet over 40 neighbors
  // (disk radius about 0.04) is accurate to O(r^3 k^4), ~1e-3.
  CHECK(rmsError(e.kmin, torus.kmin) < 5e-3);
  CHECK(rmsError(e.kmax, torus.kmax) < 5e-3);
  CHECK(rmsError(e.gaussCurvature, torus.gaussCurvature) < 1e-2);
  double worstDirection = 0;
  for (std::size_t i = 0; i < torus.positions.size(); ++i)
    worstDirection = std::max(worstDirection, 1 - std::abs(e.dmax[i].dot(torus.dmax[i])));
  CHECK(worstDirection < 1e-3);  // the torus is nowhere umbilic: |kmax - kmin| >= 1/0.35 - 1/1.35
}

TEST_CASE("curvature on a plane is zero, what a method does not estimate is NaN, bad input is a clear error", "[curvature][bad_input]") {
  const SampledShape plane = sampleShape({.shape = Shape::plane, .count = 3000, .seed = 3});
  const NeighborLists knn = knnAll(plane.positions, {.k = 20});
  for (CurvatureMethod method : {CurvatureMethod::monge2, CurvatureMethod::jet, CurvatureMethod::sphere,
                                 CurvatureMethod::apss, CurvatureMethod::mean, CurvatureMethod::shapeOperator,
                                 CurvatureMethod::unorientedSphere, CurvatureMethod::normCov2D, CurvatureMethod::pcmls}) {
    INFO(curvatureMethodName(method));
    const CurvatureEstimates e = estimateCurvature(plane.positions, plane.normal, knn, {.method = method, .degree = 3});
    for (double h : e.meanCurvature) CHECK(std::abs(h) < 1e-9);
  }
  const CurvatureEstimates pca = estimateCurvature(plane.positions, {}, knn, {.method = CurvatureMethod::pca});
  CHECK(std::isnan(pca.meanCurvature[0]));
  CHECK(std::abs(pca.normal[0].z()) == Approx(1));
  const CurvatureEstimates mean = estimateCurvature(plane.positions, plane.normal, knn, {.method = CurvatureMethod::mean});
  CHECK(std::isnan(mean.kmin[0]));
  CHECK(std::isnan(mean.dmax[0].x()));

  CHECK_THROWS_WITH(estimateCurvature(plane.positions, {}, knn, {.method = CurvatureMethod::apss}),
                    Catch::Contains("needs input normals, oriented"));
  CHECK_THROWS_WITH(estimateCurvature(plane.positions, {}, knn, {.method = CurvatureMethod::jet, .degree = 5}),
                    Catch::Contains("degree must be 1 to 4"));
  CHECK_THROWS_WITH(parseCurvatureMethod("Jets"), Catch::Contains("Monge2"));
  // collinear neighborhoods: undefined, NaN, never a number
  std::vector<Vec3> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(0.01 * i, 0, 0);
  const CurvatureEstimates onLine = estimateCurvature(line, {}, knnAll(line, {.k = 10}), {.method = CurvatureMethod::sphere});
  CHECK(countStatus(onLine, FitStatus::undefined) == line.size());
  CHECK(std::isnan(onLine.meanCurvature[7]));
}

TEST_CASE("curvature on a saddle: negative K everywhere, kmin < 0 < kmax, from the jet and the sphere fits' limits", "[curvature]") {
  // z = (x^2 - y^2) / 2 over [-1, 1]^2: K = -1 / (1 + x^2 + y^2)^2 < 0, a
  // point of every kind of sign mix; the degree-4 jet over 30 neighbors
  // (disk radius about 0.04) is accurate to O(r^3), ~1e-4 here. A sphere fit
  // cannot represent K < 0 (kmin = kmax), which the test states.
  const SampledShape saddle = sampleShape({.shape = Shape::saddle, .count = 20000, .seed = 4});
  const NeighborLists knn = knnAll(saddle.positions, {.k = 30});
  const CurvatureEstimates jet =
      estimateCurvature(saddle.positions, saddle.normal, knn, {.method = CurvatureMethod::jet, .kernel = Kernel::constant, .degree = 4});
  std::vector<double> interiorK, interiorTruth;  // away from the square's border, where neighborhoods are one-sided
  for (std::size_t i = 0; i < saddle.positions.size(); ++i)
    if (std::abs(saddle.positions[i].x()) < 0.9 && std::abs(saddle.positions[i].y()) < 0.9) {
      interiorK.push_back(jet.gaussCurvature[i]);
      interiorTruth.push_back(saddle.gaussCurvature[i]);
      CHECK(jet.kmin[i] < 0);
      CHECK(jet.kmax[i] > 0);
    }
  CHECK(rmsError(interiorK, interiorTruth) < 1e-2);
  const CurvatureEstimates sphere = estimateCurvature(saddle.positions, saddle.normal, knn, {.method = CurvatureMethod::apss});
  CHECK(sphere.gaussCurvature[0] >= 0);
}

TEST_CASE("mls iterations: exact stays exact on a sphere, and a noisy sphere is not made worse", "[curvature][mls]") {
  // On the noise-free sphere the projection of a sample is itself (to
  // rounding) and the re-collected ball is the same ball: mls_iterations
  // changes nothing, the sphere fits stay exact.
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 20000, .seed = 1, .radius = 0.5});
  const NeighborLists balls = radiusAll(sphere.positions, 0.1);
  const std::vector<double> truth(sphere.positions.size(), 2.0);
  for (CurvatureMethod method : {CurvatureMethod::sphere, CurvatureMethod::apss}) {
    const CurvatureEstimates moved = estimateCurvature(sphere.positions, sphere.normal, balls,
                                                       {.method = method, .radius = 0.1, .mlsIterations = 2});
    CHECK(rmsError(moved.meanCurvature, truth) < 1e-6);
  }
  // Radial noise of up to 2% of R, a different value at each point: the ball
  // of a noisy point is off-centre; after projection it is centred on the
  // fitted sphere. That recentring cannot remove the noise of the data the
  // fit reads, so the error barely moves (measured: Sphere 0.696 -> 0.691,
  // Jet 0.602 -> 0.599 RMS on H = 2); the check is that it never gets worse
  // by more than 2%, and that the points really were moved (estimates differ).
  std::vector<Vec3> noisy = sphere.positions;
  for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i] *= 1 + 0.02 * std::sin(37.0 * static_cast<double>(i));
  const NeighborLists noisyBalls = radiusAll(noisy, 0.1);
  for (CurvatureMethod method : {CurvatureMethod::sphere, CurvatureMethod::jet}) {
    INFO(curvatureMethodName(method));
    const CurvatureEstimates once = estimateCurvature(noisy, sphere.normal, noisyBalls, {.method = method, .radius = 0.1});
    const CurvatureEstimates moved =
        estimateCurvature(noisy, sphere.normal, noisyBalls, {.method = method, .radius = 0.1, .mlsIterations = 3});
    CHECK(rmsError(moved.meanCurvature, truth) < 1.02 * rmsError(once.meanCurvature, truth));
    CHECK(rmsError(moved.meanCurvature, once.meanCurvature) > 1e-3);
  }
  CHECK_THROWS_AS(estimateCurvature(noisy, {}, noisyBalls, {.method = CurvatureMethod::sphere, .mlsIterations = -1}),
                  std::invalid_argument);
}

TEST_CASE("auto: the degree-4 jet on clean data, turned hexagrams under noise", "[curvature][auto]") {
  // Noise-free, a degree-4 jet leaves residuals far under 1e-3 r on a torus
  // (measured here: at most 4.4e-5 r, over 30 effective neighbors at every
  // point), so auto is exactly the
  // biweight jet of degree 4. With position noise sigma = 0.01 = 0.1 r the
  // residual is ~sigma, far above the threshold: auto is the corrected
  // normal current, which beats the jet there by an order of magnitude
  // (measured on the benchmark: 0.034 against 2.7 RMS on this torus).
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = 20000, .seed = 1});
  const NeighborLists balls = radiusAll(torus.positions, 0.15);
  const CurvatureEstimates automatic =
      estimateCurvature(torus.positions, torus.normal, balls, {.method = CurvatureMethod::automatic, .radius = 0.15});
  const CurvatureEstimates jet = estimateCurvature(
      torus.positions, torus.normal, balls,
      {.method = CurvatureMethod::jet, .kernel = Kernel::biweight, .radius = 0.15, .degree = 4});
  CHECK(automatic.meanCurvature == jet.meanCurvature);
  // measured 1.25e-3 (20,000 points, about 100 per ball): the bound leaves 2.5x
  CHECK(rmsError(automatic.meanCurvature, torus.meanCurvature) < 3e-3);

  const NoiseResult noisy = addNoise(torus.positions, torus.normal, {.positionSigma = 0.01, .seed = 2});
  const NeighborLists noisyBalls = radiusAll(noisy.positions, 0.15);
  const CurvatureEstimates robust =
      estimateCurvature(noisy.positions, noisy.normals, noisyBalls, {.method = CurvatureMethod::automatic, .radius = 0.15});
  const CurvatureEstimates noisyJet = estimateCurvature(
      noisy.positions, noisy.normals, noisyBalls,
      {.method = CurvatureMethod::jet, .kernel = Kernel::biweight, .radius = 0.15, .degree = 4});
  const double robustError = rmsError(robust.meanCurvature, torus.meanCurvature);
  INFO("auto " << robustError << ", jet " << rmsError(noisyJet.meanCurvature, torus.meanCurvature));
  CHECK(10 * robustError < rmsError(noisyJet.meanCurvature, torus.meanCurvature));
  CHECK_THROWS_AS(estimateCurvature(torus.positions, {}, balls, {.method = CurvatureMethod::automatic}),
                  std::invalid_argument);
}
