// The two-step MLS projection (Alexa et al. 2003, as in the MLS smoothing
// notes) against analytic truth: planes z = 0 and spheres |p| = R.
#include <catch2/catch.hpp>
#include <tbb/task_arena.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "pcflow/geometry/fits/height_field_fit.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/smoothing/mls_projection.hpp"
#include "support/clouds.hpp"

using namespace pcflow;
using pcflow::test::fibonacciSphere;

namespace {

// Each point moved along the sphere's normal by N(0, sigma^2).
std::vector<Vec3> radialNoise(std::vector<Vec3> points, double sigma, std::uint64_t seed) {
  for (std::size_t i = 0; i < points.size(); ++i) points[i] += sigma * Random(seed, i).normal() * points[i].normalized();
  return points;
}

// A side x side grid of step `step` in z = 0, each point jittered in x and y
// by up to 0.3 step, and by N(0, sigma^2) in z.
std::vector<Vec3> noisyPlane(int side, double step, double sigma, std::uint64_t seed) {
  std::vector<Vec3> points;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      Random rng(seed, points.size());
      const double jx = 0.6 * rng.uniform() - 0.3;
      const double jy = 0.6 * rng.uniform() - 0.3;
      points.emplace_back((i + jx) * step, (j + jy) * step, sigma * rng.normal());
    }
  return points;
}

std::vector<Vec3> gather(Positions points, std::span<const Index> indices) {
  std::vector<Vec3> neighbors;
  for (Index j : indices) neighbors.push_back(points[j]);
  return neighbors;
}

double rms(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum / double(values.size()));
}

double mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return sum / double(values.size());
}

// The standard deviation, per unit noise, of the value at the origin of a
// weighted least-squares polynomial of `degree` in (x, y) fitted to heights
// with independent noise: sqrt(sum l_j^2), where the fit's value is
// sum l_j z_j, l_j = w_j e_0^T (Phi^T W Phi)^-1 phi_j (Gauss-Markov). Taken
// in the true frame (z up, centred at the query's footprint) with the MLS
// weights theta = exp(-d^2 / h^2), h the neighborhood's farthest neighbor.
double heightNoiseGain(const std::vector<Vec3>& neighbors, const Vec3& query, int degree) {
  double h2 = 0;
  for (const Vec3& p : neighbors) h2 = std::max(h2, (p - query).squaredNorm());
  const int count = degree == 1 ? 3 : 6;
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<Eigen::Matrix<double, 6, 1>> basis;
  std::vector<double> weights;
  for (const Vec3& p : neighbors) {
    const double x = (p.x() - query.x()) / std::sqrt(h2), y = (p.y() - query.y()) / std::sqrt(h2);
    Eigen::Matrix<double, 6, 1> phi;
    phi << 1, x, y, x * x, x * y, y * y;
    const double w = std::exp(-(x * x + y * y));
    normal.topLeftCorner(count, count) += w * phi.head(count) * phi.head(count).transpose();
    basis.push_back(phi);
    weights.push_back(w);
  }
  const Eigen::MatrixXd inverse = normal.topLeftCorner(count, count).inverse();
  double sum = 0;
  for (std::size_t j = 0; j < basis.size(); ++j) {
    const double l = weights[j] * inverse.row(0).dot(basis[j].head(count));
    sum += l * l;
  }
  return std::sqrt(sum);
}

std::size_t countStatus(const MlsProjection& result, FitStatus status) {
  return static_cast<std::size_t>(std::count(result.status.begin(), result.status.end(), status));
}

}  // namespace

TEST_CASE("MLS projection of a plane with noise along its normal leaves the least-squares residual",
          "[mls_projection]") {
  // 100 x 100 points of spacing 0.01 in z = 0 with N(0, 0.001^2) along z and
  // k = 16. For noise small against h (0.1 spacing against about 2.5), the
  // projection's height is, to first order in the noise, the weighted
  // least-squares value at the origin of the degree's polynomial over the
  // true plane: zero mean and a standard deviation sigma * gain_i
  // (heightNoiseGain, computed from the same neighborhoods). So the RMS of
  // the projected heights is sigma * sqrt(mean gain_i^2), up to the sampling
  // error of an RMS over 10^4 correlated points (neighbors share noise:
  // about 1/sqrt(2 * 10^4 / 16) = 4% relative) and second-order terms of
  // order sigma / h = 4%: within 15%. The mean height is within 5 standard
  // errors of the projected values' mean (sigma * gain / sqrt(10^4 / 16)).
  const double sigma = 0.001;
  const std::vector<Vec3> points = noisyPlane(100, 0.01, sigma, 7);
  const NeighborLists neighbors = knnAll(points, {.k = 16});
  for (int degree : {1, 2}) {
    const MlsProjection result = mlsProject(points, neighbors, {.degree = degree});
    REQUIRE(countStatus(result, FitStatus::stable) == points.size());
    std::vector<double> heights, gains;
    for (std::size_t i = 0; i < points.size(); ++i) {
      heights.push_back(result.positions[i].z());
      gains.push_back(heightNoiseGain(gather(points, neighbors.of(i)), points[i], degree));
      // the move is along step 1's normal, the displacement its signed length
      REQUIRE(std::abs(std::abs(result.displacement[i]) - (result.positions[i] - points[i]).norm()) < 1e-15);
    }
    const double expected = sigma * rms(gains);
    INFO("degree " << degree << ": RMS height " << rms(heights) << ", expected " << expected << ", input "
                   << sigma);
    CHECK(rms(heights) == Approx(expected).epsilon(0.15));
    CHECK(std::abs(mean(heights)) < 5 * expected / std::sqrt(double(points.size()) / 16));
    // smoothing: far below the input's sigma (gains about 0.3 and 0.5)
    CHECK(rms(heights) < 0.6 * sigma);
  }
}

TEST_CASE("MLS projection of a noisy sphere: degree 2 removes the curvature bias of a plane fit",
          "[mls_projection]") {
  // Unit sphere, 20000 points (spacing s = sqrt(4 pi / n) = 0.025), k = 32:
  // h, the farthest neighbor, is about s sqrt(32 / pi) = 0.080. Noise along
  // the normal, sigma = 0.001. A plane fit's value at the origin is the
  // weighted mean of the cap's heights -rho^2 / (2R): for a uniform disk of
  // radius h and theta = exp(-rho^2/h^2), mean rho^2 = h^2 (1 - 2/e) /
  // (1 - 1/e) = 0.418 h^2, so degree 1 lands about 0.209 h^2 / R = 1.3e-3
  // inside (Digne et al. 2011, Theorem 2: the plane's bias is H r^2 / 4 for
  // a uniform disk) - more than the noise it removes. Degree 2 fits the
  // cap's parabola: its bias is below h^4 / (8 R^3) = 5e-6 (the zero-noise
  // test), and what is left is the fit's noise, about 0.5 sigma (see the
  // plane test). Distances are | |p| - R |, exact.
  const double radius = 1;
  const std::vector<Vec3> points = radialNoise(fibonacciSphere(20000, radius), 0.001, 3);
  const NeighborLists neighbors = knnAll(points, {.k = 32});
  double meanSquaredH = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    meanSquaredH += (points[neighbors.of(i).back()] - points[i]).squaredNorm() / double(points.size());
  const double bias = 0.209 * meanSquaredH / radius;

  std::vector<double> before, planar, quadric;
  const MlsProjection one = mlsProject(points, neighbors, {.degree = 1});
  const MlsProjection two = mlsProject(points, neighbors, {.degree = 2});
  REQUIRE(countStatus(one, FitStatus::stable) == points.size());
  REQUIRE(countStatus(two, FitStatus::stable) == points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    before.push_back(points[i].norm() - radius);
    planar.push_back(one.positions[i].norm() - radius);
    quadric.push_back(two.positions[i].norm() - radius);
  }
  INFO("RMS distance: input " << rms(before) << ", degree 1 " << rms(planar) << ", degree 2 " << rms(quadric)
                              << "; mean signed: degree 1 " << mean(planar) << " (predicted " << -bias
                              << "), degree 2 " << mean(quadric));
  // degree 1: inside by the predicted bias, to the 20% that the disk model
  // of a k-neighborhood (not a uniform disk of radius h) allows
  CHECK(mean(planar) == Approx(-bias).epsilon(0.2));
  CHECK(rms(planar) > rms(before));
  // degree 2: no bias beyond 2% of the plane's, and much closer
  CHECK(std::abs(mean(quadric)) < 0.02 * bias);
  CHECK(rms(quadric) < 0.5 * rms(before));
  CHECK(rms(quadric) < 0.33 * rms(planar));
}

TEST_CASE("MLS projection without noise: a plane stays put, a sphere moves by its quartic term only",
          "[mls_projection]") {
  SECTION("plane") {
    // exact heights 0: E = 0 at the true plane, g = 0; only rounding moves a
    // point (1e-9 of the spacing bounds it, the test)
    const std::vector<Vec3> points = noisyPlane(60, 0.01, 0, 5);
    const NeighborLists neighbors = knnAll(points, {.k = 16});
    for (int degree : {1, 2}) {
      const MlsProjection result = mlsProject(points, neighbors, {.degree = degree});
      for (std::size_t i = 0; i < points.size(); ++i) {
        REQUIRE(result.status[i] == FitStatus::stable);
        REQUIRE((result.positions[i] - points[i]).norm() < 1e-9 * 0.01);
        REQUIRE(std::abs(result.normal[i].z()) == Approx(1).margin(1e-12));
      }
    }
  }
  SECTION("sphere") {
    // On the sphere |p| = R the cap's height is -(rho^2/(2R) + rho^4/(8R^3)
    // + ...): a quadratic fits the first term exactly, and what is left of
    // the quartic at the origin is a fraction of its largest value in the
    // neighborhood, h^4 / (8 R^3) (for a uniform disk, the least-squares
    // line through u^2 on [0, h^2] misses u = 0 by h^4 / 6, so 1/6 of it).
    // So no point moves by more than h_i^4 / (8 R^3), h_i its farthest
    // neighbor (spacing 0.05, h about 2.3 spacing = 0.11): about 2.5e-6 here,
    // against a bias of 0.209 h^2 / R = 1.3e-3 for degree 1. Measured: 0.17
    // of it at worst, as the uniform disk's 1/6 says; checked against 1/4.
    const double radius = 2;
    const std::vector<Vec3> points = fibonacciSphere(20000, radius);
    const NeighborLists neighbors = knnAll(points, {.k = 16});
    const MlsProjection result = mlsProject(points, neighbors, {.degree = 2});
    double worstRatio = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      REQUIRE(result.status[i] == FitStatus::stable);
      const double h = (points[neighbors.of(i).back()] - points[i]).norm();
      const double bound = std::pow(h, 4) / (8 * std::pow(radius, 3));
      worstRatio = std::max(worstRatio, (result.positions[i] - points[i]).norm() / bound);
      // the normal of the fitted quadric is the sphere's, to the same order
      REQUIRE(result.normal[i].cross(points[i].normalized()).norm() < 1e-5);
    }
    INFO("largest move over h^4 / (8 R^3): " << worstRatio);
    CHECK(worstRatio <= 0.25);
  }
}

TEST_CASE("MLS step 1 minimises E: lower than at the PCA start, zero gradient, few Newton steps",
          "[mls_projection]") {
  // On a noisy sphere the PCA plane at t = 0 is not E's minimum: theta
  // depends on q = r + t n, and t = 0 is not stationary. At the minimum the
  // gradient of E in (t / h, n) vanishes. It is measured by central
  // differences of mlsPlaneEnergy with steps of 1e-5 (of h for t, radians
  // for n), whose truncation and rounding errors are about 1e-10 E. Newton
  // stops when its next step is below 1e-9, so the gradient left is below
  // |Hessian| 1e-9, and the Hessian is of order 2 E / e^2 with e the
  // neighbors' distances to the plane over h (about 0.2 here): 50 E. So the
  // gradient is below 1e-6 E; at the PCA start it is 1e-3 E or more at most
  // points. Newton converges quadratically from the PCA start: a handful of
  // steps (measured: 2.8 on average, 4 at worst).
  const double radius = 1;
  const std::vector<Vec3> points = radialNoise(fibonacciSphere(5000, radius), 0.01, 11);
  const NeighborLists neighbors = knnAll(points, {.k = 16});
  int worstIterations = 0;
  double iterationSum = 0;
  const std::size_t tested = 500;
  std::size_t steepStarts = 0;
  for (std::size_t i = 0; i < tested; ++i) {
    const std::vector<Vec3> nbrs = gather(points, neighbors.of(i));
    const Vec3& r = points[i];
    const double h = (nbrs.back() - r).norm();
    const MlsReferencePlane start = mlsReferencePlane(nbrs, r, h, {.maxIterations = 0});
    const MlsReferencePlane plane = mlsReferencePlane(nbrs, r, h);
    REQUIRE(start.offset == 0);
    REQUIRE(plane.converged);
    REQUIRE(plane.status == FitStatus::stable);
    worstIterations = std::max(worstIterations, plane.iterations);
    iterationSum += plane.iterations;

    auto gradient = [&](const Vec3& n, double t) {
      // tangent directions of n (any orthonormal pair)
      const Vec3 ex = n.unitOrthogonal(), ey = n.cross(ex);
      const double step = 1e-5;
      auto energy = [&](double ux, double uy, double dt) {
        return mlsPlaneEnergy(nbrs, r, (n + ux * ex + uy * ey).normalized(), t + dt * h, h);
      };
      return Vec3((energy(step, 0, 0) - energy(-step, 0, 0)) / (2 * step),
                  (energy(0, step, 0) - energy(0, -step, 0)) / (2 * step),
                  (energy(0, 0, step) - energy(0, 0, -step)) / (2 * step));
    };
    const double startEnergy = mlsPlaneEnergy(nbrs, r, start.normal, start.offset, h);
    const double endEnergy = mlsPlaneEnergy(nbrs, r, plane.normal, plane.offset, h);
    const double startGradient = gradient(start.normal, start.offset).norm();
    const double endGradient = gradient(plane.normal, plane.offset).norm();
    INFO("point " << i << ": E " << startEnergy << " -> " << endEnergy << ", gradient " << startGradient << " -> "
                  << endGradient);
    REQUIRE(endEnergy < startEnergy);
    REQUIRE(endGradient < 1e-6 * endEnergy);
    REQUIRE(std::abs(plane.offset) < h);
    steepStarts += startGradient > 1e-3 * startEnergy;
  }
  INFO("Newton steps: mean " << iterationSum / double(tested) << ", worst " << worstIterations);
  CHECK(worstIterations <= 6);
  CHECK(steepStarts > tested * 9 / 10);
}

TEST_CASE("MLS projection is identical at 1 and 2 threads", "[mls_projection]") {
  const std::vector<Vec3> points = radialNoise(fibonacciSphere(30000, 1), 0.005, 2);
  const NeighborLists neighbors = knnAll(points, {.k = 16});
  MlsProjection one, two;
  tbb::task_arena(1).execute([&] { one = mlsProject(points, neighbors); });
  tbb::task_arena(2).execute([&] { two = mlsProject(points, neighbors); });
  CHECK(one.positions == two.positions);
  CHECK(one.displacement == two.displacement);
  CHECK(one.normal == two.normal);
  CHECK(one.status == two.status);
}

TEST_CASE("MLS projection turns normals and displacements to the orientation given", "[mls_projection]") {
  // Outward orientation: every normal outward, and a point pushed out by
  // the noise comes back in, so its displacement is negative: about the
  // signed move R - |p|, to within the smoothed noise.
  const std::vector<Vec3> points = radialNoise(fibonacciSphere(5000, 1), 0.01, 4);
  const NeighborLists neighbors = knnAll(points, {.k = 16});
  const MlsProjection result = mlsProject(points, neighbors, {}, points);
  double agreement = 0, norm = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    REQUIRE(result.normal[i].dot(points[i]) > 0);
    // the move is along step 1's normal, close to the output one: same sign
    const Vec3 move = result.positions[i] - points[i];
    REQUIRE(std::abs(result.displacement[i]) == Approx(move.norm()).margin(1e-15));
    REQUIRE(result.displacement[i] * move.dot(result.normal[i]) >= 0);
    agreement += result.displacement[i] * (1 - points[i].norm());
    norm += std::pow(1 - points[i].norm(), 2);
  }
  CHECK(agreement > 0.5 * norm);
}

TEST_CASE("MLS projection: degenerate and empty neighborhoods are undefined, unmoved, never NaN",
          "[mls_projection]") {
  // 30 points on a line, then 8 points each with an empty list, then a
  // 10 x 10 grid whose lists hold 4 points (fewer than degree 2's 6
  // coefficients, enough for degree 1's 3).
  std::vector<Vec3> points;
  for (int i = 0; i < 30; ++i) points.emplace_back(0.1 * i, 0.2 * i, -0.05 * i);
  for (int i = 0; i < 8; ++i) points.emplace_back(5 + i, 5, 5);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) points.emplace_back(20 + 0.1 * i, 0.1 * j, 0.001 * ((i * 7 + j * 3) % 5));
  const NeighborLists knn = knnAll(points, {.k = 4});
  NeighborLists lists;
  lists.offsets.push_back(0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i < 30 || i >= 38)
      for (Index j : knn.of(i)) lists.indices.push_back(j);
    lists.offsets.push_back(lists.indices.size());
  }
  const MlsProjection quadric = mlsProject(points, lists, {.degree = 2});
  CHECK(quadric.emptyNeighborhoods == 8);
  for (std::size_t i = 0; i < points.size(); ++i) {
    INFO("point " << i);
    REQUIRE(quadric.status[i] == FitStatus::undefined);
    REQUIRE(quadric.positions[i] == points[i]);
    REQUIRE(quadric.normal[i] == Vec3::Zero());
    REQUIRE(quadric.displacement[i] == 0);
  }
  // degree 1 fits the grid's 4-point lists (unstable: fewer than 6)
  const MlsProjection plane = mlsProject(points, lists, {.degree = 1});
  for (std::size_t i = 38; i < points.size(); ++i) {
    REQUIRE(plane.status[i] == FitStatus::unstable);
    REQUIRE(plane.positions[i].allFinite());
    REQUIRE(std::abs(plane.normal[i].z()) > 0.9);
  }
}

TEST_CASE("MLS projection rejects bad input with a message that says what is wrong", "[mls_projection][bad_input]") {
  const std::vector<Vec3> points = fibonacciSphere(100, 1);
  const NeighborLists neighbors = knnAll(points, {.k = 8});
  CHECK_THROWS_WITH(mlsProject(points, neighbors, {.radius = -1}), Catch::Contains("radius"));
  CHECK_THROWS_WITH(mlsProject(points, neighbors, {.radius = std::nan("")}), Catch::Contains("radius"));
  CHECK_THROWS_WITH(mlsProject(points, neighbors, {.radius = std::numeric_limits<double>::infinity()}),
                    Catch::Contains("radius"));
  CHECK_THROWS_WITH(mlsProject(points, neighbors, {.degree = 3}), Catch::Contains("degree must be 1 or 2"));
  CHECK_THROWS_WITH(mlsProject(points, neighbors, {.tolerance = 0}), Catch::Contains("tolerance"));
  CHECK_THROWS_WITH(mlsProject(points, neighbors, {.maxIterations = -1}), Catch::Contains("iteration"));

  const std::vector<Vec3> two(points.begin(), points.begin() + 2);
  CHECK_THROWS_WITH(mlsProject(two, knnAll(two, {.k = 1})), Catch::Contains("at least 3"));
  std::vector<Vec3> withNan = points;
  withNan[42].y() = std::nan("");
  CHECK_THROWS_WITH(mlsProject(withNan, neighbors), Catch::Contains("point 42 has a non-finite coordinate"));

  const std::vector<Vec3> fewer(points.begin(), points.begin() + 50);
  CHECK_THROWS_WITH(mlsProject(fewer, neighbors), Catch::Contains("neighbor lists are for 100 points"));
  NeighborLists broken = neighbors;
  broken.indices[17] = 100;
  CHECK_THROWS_WITH(mlsProject(points, broken), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(mlsProject(points, neighbors, {}, fewer), Catch::Contains("orientation"));
  CHECK_THROWS_WITH(mlsReferencePlane(points, points[0], 0), Catch::Contains("kernel width"));

  std::atomic<std::size_t> done{0};
  mlsProject(points, neighbors, {}, {}, [&](std::size_t items) { done += items; });
  CHECK(done == 100);
  // a listener that throws cancels: the exception reaches the caller
  CHECK_THROWS_WITH(mlsProject(points, neighbors, {}, {}, [](std::size_t) { throw std::runtime_error("cancelled"); }),
                    "cancelled");
}

TEST_CASE("MLS height noise gain equals the Gauss-Markov gain of the weighted fit", "[mls_projection]") {
  // the true frame of a noisy plane (z up), centred at a point's footprint
  const std::vector<Vec3> points = noisyPlane(12, 0.1, 0.01, 5);
  const NeighborLists knn = knnAll(points, {.k = 14});
  for (Index i : {0, 40, 77}) {
    const std::vector<Vec3> neighbors = gather(points, knn.of(i));
    const Vec3 query(points[i].x(), points[i].y(), 0);
    double h2 = 0;
    for (const Vec3& p : neighbors) h2 = std::max(h2, (p - query).squaredNorm());
    for (int degree : {1, 2}) {
      HeightFieldFit fit;
      fit.init(query, TangentFrame{}, {.degree = degree, .scale = std::sqrt(h2)});
      std::vector<double> weights;
      for (const Vec3& p : neighbors) {
        const double x = p.x() - query.x(), y = p.y() - query.y();
        weights.push_back(std::exp(-(x * x + y * y) / h2));
        fit.add(p, weights.back());
      }
      REQUIRE(fit.finalize() != FitStatus::undefined);
      CHECK(fit.heightNoiseGain(neighbors, weights) == Approx(heightNoiseGain(neighbors, query, degree)).epsilon(1e-9));
      // weights <= 1: the bound holds
      CHECK(fit.heightNoiseGain(neighbors, weights) <= fit.heightNoiseGainBound());
    }
  }
}

TEST_CASE("MLS projection with 6 to 8 neighbors moves no point beyond its farthest one and leaves the noisier fits",
          "[mls_projection]") {
  // KNN without the point itself: with 6 neighbors a quadric interpolates
  // them and its value at the point can be anything (the old code moved
  // points 250 spacings); each point must stay within the ball its
  // neighbors lie in, and the cloud must come out no noisier than it went in.
  const std::size_t n = 5000;
  const double spacing = std::sqrt(4 * std::numbers::pi / double(n));
  const std::vector<Vec3> points = radialNoise(fibonacciSphere(n, 1), 0.2 * spacing, 11);
  for (std::size_t k : {6, 7, 8}) {
    INFO("k = " << k);
    const NeighborLists knn = knnAll(points, {.k = k, .includeSelf = false});
    const MlsProjection result = mlsProject(points, knn, {.degree = 2});
    std::vector<double> before, after;
    std::size_t undefined = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double farthest = 0;
      for (Index j : knn.of(i)) farthest = std::max(farthest, (points[j] - points[i]).norm());
      REQUIRE(std::abs(result.displacement[i]) <= farthest);
      REQUIRE((result.positions[i] - points[i]).norm() <= farthest * (1 + 1e-12));
      if (result.status[i] == FitStatus::undefined) {
        ++undefined;
        REQUIRE(result.positions[i] == points[i]);
      }
      before.push_back(points[i].norm() - 1);
      after.push_back(result.positions[i].norm() - 1);
    }
    CHECK(rms(after) <= rms(before));
    // every undefined point has its cause: mostly the fit's noise gain, a
    // few (k = 6) footprints on a conic, which 6 points nearly always are
    // close to
    std::size_t counted = 0;
    for (std::size_t count : result.undefinedBy) counted += count;
    CHECK(counted == undefined);
    CHECK(result.undefinedBy[static_cast<std::size_t>(MlsUndefinedCause::noNoiseReduction)] > undefined / 2);
  }
}

TEST_CASE("MLS projection with a kernel far wider than the neighborhood is the unweighted least-squares fit",
          "[mls_projection]") {
  // all theta 1: step 1's minimum is the total least-squares plane through
  // the neighbors' centroid, t = n.(centroid - r) (the old code scaled by h,
  // and at h = 1e300 every offset underflowed: no plane)
  const std::vector<Vec3> points = noisyPlane(30, 0.1, 0.01, 3);
  const NeighborLists knn = knnAll(points, {.k = 16});
  for (Index i : {0, 100, 465}) {
    const std::vector<Vec3> neighbors = gather(points, knn.of(i));
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : neighbors) centroid += p / double(neighbors.size());
    Mat3 scatter = Mat3::Zero();
    for (const Vec3& p : neighbors) scatter += (p - centroid) * (p - centroid).transpose();
    const Vec3 normal = Eigen::SelfAdjointEigenSolver<Mat3>(scatter).eigenvectors().col(0);
    for (double h : {1e3, 1e300}) {
      INFO("point " << i << ", h = " << h);
      const MlsReferencePlane plane = mlsReferencePlane(neighbors, points[i], h);
      REQUIRE(plane.status == FitStatus::stable);
      CHECK(std::abs(plane.normal.dot(normal)) == Approx(1).epsilon(1e-12));
      CHECK(plane.offset == Approx(plane.normal.dot(centroid - points[i])).margin(1e-12));
    }
  }
  // a radius of 3 diagonals or 1e300 projects every point, and smooths
  std::vector<double> before, wide, widest;
  const MlsProjection threeDiagonals = mlsProject(points, knnAll(points, {.k = 16}), {.radius = 3 * 3 * std::sqrt(2.0)});
  const MlsProjection huge = mlsProject(points, knnAll(points, {.k = 16}), {.radius = 1e300});
  for (std::size_t i = 0; i < points.size(); ++i) {
    REQUIRE(threeDiagonals.status[i] == FitStatus::stable);
    REQUIRE(huge.status[i] == FitStatus::stable);
    before.push_back(points[i].z());
    wide.push_back(threeDiagonals.positions[i].z());
    widest.push_back(huge.positions[i].z());
  }
  CHECK(rms(wide) < 0.7 * rms(before));
  CHECK(rms(widest) == Approx(rms(wide)).epsilon(1e-6));
}

TEST_CASE("MLS projection with a kernel far narrower than the spacing says so", "[mls_projection]") {
  const std::vector<Vec3> points = noisyPlane(10, 0.1, 0.01, 3);
  const NeighborLists knn = knnAll(points, {.k = 16});
  for (double h : {1e-3, 1e-300}) {
    const MlsProjection narrow = mlsProject(points, knn, {.radius = h});
    CHECK(narrow.undefinedBy[static_cast<std::size_t>(MlsUndefinedCause::narrowKernel)] == points.size());
    for (std::size_t i = 0; i < points.size(); ++i) REQUIRE(narrow.positions[i] == points[i]);
  }
}

TEST_CASE("MLS projection of duplicated points: copies project alike, too few distinct neighbors are named",
          "[mls_projection]") {
  // every point of a wavy grid three times
  std::vector<Vec3> points;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int copy = 0; copy < 3; ++copy) points.emplace_back(0.1 * i, 0.1 * j, 0.01 * std::sin(1.3 * i + 0.7 * j));
  const MlsProjection result = mlsProject(points, knnAll(points, {.k = 24}));
  std::size_t undefined = 0;
  for (std::size_t i = 0; i < points.size(); i += 3) {
    REQUIRE(result.positions[i].allFinite());
    REQUIRE(result.positions[i + 1] == result.positions[i]);
    REQUIRE(result.positions[i + 2] == result.positions[i]);
    undefined += result.status[i] == FitStatus::undefined;
  }
  // a few border points see 8 positions on two grid lines only: no quadric
  CHECK(undefined < 10);
  CHECK(result.undefinedBy[static_cast<std::size_t>(MlsUndefinedCause::degenerate)] == 3 * undefined);
  // 6 neighbors: the point's 3 copies and 3 copies of one other, fewer
  // distinct positions than a plane's 3
  const MlsProjection few = mlsProject(points, knnAll(points, {.k = 6}));
  CHECK(few.undefinedBy[static_cast<std::size_t>(MlsUndefinedCause::tooFewNeighbors)] == points.size());
  // every point at one position
  const std::vector<Vec3> same(10, Vec3(1, 2, 3));
  const MlsProjection one = mlsProject(same, knnAll(same, {.k = 5}));
  CHECK(one.undefinedBy[static_cast<std::size_t>(MlsUndefinedCause::degenerate)] == same.size());
}

TEST_CASE("MLS projection of degree 2 on footprints along a conic is undefined, degree 1 fits them",
          "[mls_projection]") {
  // a planar circle: its points' footprints satisfy x^2 + y^2 = 1, so no
  // quadric height is unique
  std::vector<Vec3> circle;
  for (int i = 0; i < 60; ++i) circle.emplace_back(std::cos(0.1 * i), std::sin(0.1 * i), 0);
  const NeighborLists knn = knnAll(circle, {.k = 10});
  const MlsProjection quadric = mlsProject(circle, knn, {.degree = 2});
  CHECK(quadric.undefinedBy[static_cast<std::size_t>(MlsUndefinedCause::degenerate)] == circle.size());
  const MlsProjection plane = mlsProject(circle, knn, {.degree = 1});
  for (std::size_t i = 0; i < circle.size(); ++i) {
    REQUIRE(plane.status[i] != FitStatus::undefined);
    REQUIRE(plane.positions[i].allFinite());
  }
}

TEST_CASE("MLS projection with a kernel narrower than the neighborhood is unstable, never stable", "[mls_projection]") {
  // h = half the spacing: beyond the point itself, the nearest neighbors
  // weigh e^-4 and the others nothing, fewer in effect than the quadric's
  // 6 coefficients; such fits tilted normals by more than 45 degrees while
  // reported stable. With h the farthest neighbor (auto) they are stable.
  const double step = 0.1;
  const std::vector<Vec3> points = noisyPlane(40, step, 0.2 * step, 11);
  const NeighborLists lists = knnAll(points, {.k = 16});
  const MlsProjection narrow = mlsProject(points, lists, {.radius = 0.5 * step, .degree = 2});
  const MlsProjection wide = mlsProject(points, lists, {.radius = 0, .degree = 2});
  std::size_t narrowStable = 0, wideStable = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    narrowStable += narrow.status[i] == FitStatus::stable;
    wideStable += wide.status[i] == FitStatus::stable;
  }
  CHECK(narrowStable == 0);
  CHECK(wideStable == points.size());
}
