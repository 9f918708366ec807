// HeightFieldFit (survey eq. 30-34, 38) alone: exact polynomial surfaces are
// recovered exactly, a frame tilted against the surface still gives the
// surface's own curvature, and degenerate neighborhoods are undefined.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "pcflow/geometry/fits/height_field_fit.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/random.hpp"

using namespace pcflow;

namespace {

// n points of the height field z = f(x, y) over the disk of radius r around (x0, y0).
template <class F>
std::vector<Vec3> diskSamples(F f, double x0, double y0, double r, int n, std::uint64_t seed) {
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    Random rng(seed, static_cast<std::uint64_t>(i));
    const double rho = r * std::sqrt(rng.uniform()), phi = rng.uniform(0, 2 * 3.141592653589793);
    const double x = x0 + rho * std::cos(phi), y = y0 + rho * std::sin(phi);
    points.emplace_back(x, y, f(x, y));
  }
  return points;
}

FitStatus fitAll(HeightFieldFit& fit, const Vec3& query, const std::vector<Vec3>& points, int degree,
                 const TangentFrame& frame = {}) {
  fit.init(query, frame, {.degree = degree, .scale = 0.1});
  for (const Vec3& p : points) fit.add(p, 1.0);
  return fit.finalize();
}

void requireSame(const SurfaceDifferential& estimate, const SurfaceDifferential& truth, double tolerance) {
  CHECK(estimate.normal.dot(truth.normal) == Approx(1).margin(tolerance));
  CHECK(estimate.kmin == Approx(truth.kmin).margin(tolerance));
  CHECK(estimate.kmax == Approx(truth.kmax).margin(tolerance));
  CHECK(estimate.meanCurvature == Approx(truth.meanCurvature).margin(tolerance));
  CHECK(estimate.gaussCurvature == Approx(truth.gaussCurvature).margin(tolerance));
  CHECK(std::abs(estimate.dmax.dot(truth.dmax)) == Approx(1).margin(tolerance));
}

}  // namespace

TEST_CASE("height field fit recovers a quadric exactly, at the query, in a frame tilted against it", "[fits][height_field]") {
  // z = (x^2 + 3 y^2) / 2 + x y / 4 is a polynomial of degree 2 in the world
  // frame moved to any query, so the degree-2 fit is exact (to rounding). At
  // (0.3, -0.2) the surface normal leans 0.3 rad off the frame's z: the
  // readout must use the fitted surface's normal and I^-1 II, which the
  // implicit ground truth of F = z - f checks.
  auto f = [](double x, double y) { return 0.5 * (x * x + 3 * y * y) + 0.25 * x * y; };
  const double x0 = 0.3, y0 = -0.2;
  const Vec3 query(x0, y0, f(x0, y0));
  const auto points = diskSamples(f, x0, y0, 0.1, 60, 1);
  const Vec3 gradient(-(x0 + 0.25 * y0), -(3 * y0 + 0.25 * x0), 1);
  Mat3 hessian = Mat3::Zero();
  hessian << -1, -0.25, 0, -0.25, -3, 0, 0, 0, 0;
  const SurfaceDifferential truth = implicitSurfaceDifferential(gradient, hessian);
  for (int degree : {2, 3, 4}) {
    INFO("degree " << degree);
    HeightFieldFit fit;
    REQUIRE(fitAll(fit, query, points, degree) == FitStatus::stable);
    CHECK(std::abs(fit.height()) < 1e-12);
    requireSame(fit.differential(), truth, 1e-8);
  }
}

TEST_CASE("height field fit of a sphere cap: the jet converges to 1 / R", "[fits][height_field]") {
  // The cap z = sqrt(R^2 - x^2 - y^2) over a disk of radius r is even in x
  // and y, so the first term a degree-2 fit misses is quartic: it moves the
  // fitted second derivatives by O(r^2) (1e-2 at R = 1, r = 0.1); degree 4
  // misses the sextic term, O(r^4) = 1e-4.
  auto f = [](double x, double y) { return std::sqrt(1 - x * x - y * y); };
  const auto points = diskSamples(f, 0, 0, 0.1, 200, 2);
  const Vec3 query(0, 0, 1);
  HeightFieldFit fit;
  REQUIRE(fitAll(fit, query, points, 2) == FitStatus::stable);
  CHECK(fit.differential().meanCurvature == Approx(1).margin(2e-2));
  REQUIRE(fitAll(fit, query, points, 4) == FitStatus::stable);
  CHECK(fit.differential().meanCurvature == Approx(1).margin(1e-4));
  CHECK(fit.differential().gaussCurvature == Approx(1).margin(2e-4));
  CHECK(fit.differential().normal.z() == Approx(1).margin(1e-9));
}

TEST_CASE("height field fit of a plane: zero curvature, its normal, too few or collinear points are undefined", "[fits][height_field]") {
  auto plane = [](double x, double y) { return 0.2 * x - 0.1 * y; };
  const auto points = diskSamples(plane, 0, 0, 0.1, 30, 3);
  HeightFieldFit fit;
  REQUIRE(fitAll(fit, Vec3::Zero(), points, 2) == FitStatus::stable);
  const SurfaceDifferential d = fit.differential();
  CHECK(std::abs(d.kmin) < 1e-9);
  CHECK(std::abs(d.kmax) < 1e-9);
  CHECK(d.normal.dot(Vec3(-0.2, 0.1, 1).normalized()) == Approx(1).margin(1e-12));

  const std::vector<Vec3> five(points.begin(), points.begin() + 5);
  CHECK(fitAll(fit, Vec3::Zero(), five, 2) == FitStatus::undefined);  // 6 coefficients
  CHECK(fitAll(fit, Vec3::Zero(), std::vector<Vec3>(points.begin(), points.begin() + 8), 2) == FitStatus::unstable);

  std::vector<Vec3> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(0.01 * i, 0.02 * i, 0);
  CHECK(fitAll(fit, Vec3::Zero(), line, 2) == FitStatus::undefined);
  CHECK_THROWS_AS(fit.init(Vec3::Zero(), {}, {.degree = 5}), std::invalid_argument);
}
