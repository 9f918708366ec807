// ShapeOperatorFit (survey eq. 22-24) alone: exact on a sphere and a
// cylinder, where n_i - n is linear in p_i - x; collinear offsets are
// undefined.
#include <catch2/catch.hpp>

#include <cmath>

#include "pcflow/geometry/fits/shape_operator_fit.hpp"
#include "pcflow/geometry/random.hpp"

using namespace pcflow;

TEST_CASE("shape operator fit: a cylinder's kmin = 0 along its axis, kmax = 1/R around it", "[fits][shape_operator]") {
  // Cylinder x^2 + y^2 = R^2, outward normals (x, y, 0) / R. Around the query
  // (R, 0, 0) the normal change is exactly linear in the offset's y: the
  // least-squares map is exact, kmax = 1/R along y, kmin = 0 along z.
  const double radius = 0.4;
  ShapeOperatorFit fit;
  fit.init(Vec3(radius, 0, 0), Vec3::UnitX());
  for (int i = 0; i < 40; ++i) {
    Random rng(1, static_cast<std::uint64_t>(i));
    const double angle = rng.uniform(-0.2, 0.2), z = rng.uniform(-0.05, 0.05);
    const Vec3 n(std::cos(angle), std::sin(angle), 0);
    fit.add(radius * n + Vec3(0, 0, z), n, 1.0);
  }
  REQUIRE(fit.finalize() == FitStatus::stable);
  const SurfaceDifferential d = fit.differential();
  // the offsets' tangential parts are (R sin a, z), the normal changes
  // (sin a, 0) in that basis: W = diag(1/R, 0) up to rounding
  CHECK(d.kmax == Approx(1 / radius).margin(1e-12));
  CHECK(std::abs(d.kmin) < 1e-12);
  CHECK(std::abs(d.dmax.y()) == Approx(1).margin(1e-12));
  CHECK(std::abs(d.dmin.z()) == Approx(1).margin(1e-12));
  CHECK(d.normal == Vec3::UnitX());
}

TEST_CASE("shape operator fit: a sphere's H = 1/R, signed by the normals, collinear offsets are undefined", "[fits][shape_operator]") {
  for (double sign : {1.0, -1.0}) {
    ShapeOperatorFit fit;
    fit.init(Vec3(0, 0, 2), sign * Vec3::UnitZ());
    for (int i = 0; i < 30; ++i) {
      Random rng(2, static_cast<std::uint64_t>(i));
      const Vec3 n = Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 1).normalized();
      fit.add(2 * n, sign * n, 1.0);  // sphere of radius 2
    }
    REQUIRE(fit.finalize() == FitStatus::stable);
    CHECK(fit.differential().meanCurvature == Approx(sign * 0.5).margin(1e-12));
    CHECK(fit.differential().gaussCurvature == Approx(0.25).margin(1e-12));
  }
  ShapeOperatorFit line;
  line.init(Vec3::Zero(), Vec3::UnitZ());
  for (int i = 0; i < 10; ++i) line.add(Vec3(0.1 * i, 0.05 * i, 0), Vec3::UnitZ(), 1.0);
  CHECK(line.finalize() == FitStatus::undefined);
}
