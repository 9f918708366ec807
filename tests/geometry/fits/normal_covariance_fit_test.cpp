// NormalCovarianceFit (survey eq. 17, 21) alone: exact magnitudes on a
// cylinder and a sphere, where the normals are linear in the positions.
#include <catch2/catch.hpp>

#include <cmath>

#include "pcflow/geometry/fits/normal_covariance_fit.hpp"
#include "pcflow/geometry/random.hpp"

using namespace pcflow;

TEST_CASE("normal covariance fit: |k| of a cylinder, on an anisotropic patch, and unsigned", "[fits][normal_covariance]") {
  // Cylinder of radius R around z, outward normals (x, y, 0) / R, sampled
  // on a patch 4 times longer along z than around: C is far from isotropic,
  // and S C S = V still has S = diag(1/R, 0) as its solution.
  const double radius = 0.4;
  for (double sign : {1.0, -1.0}) {
    NormalCovarianceFit fit;
    fit.init(Vec3(radius, 0, 0), sign * Vec3::UnitX());
    for (int i = 0; i < 60; ++i) {
      Random rng(1, static_cast<std::uint64_t>(i));
      const double angle = rng.uniform(-0.05, 0.05), z = rng.uniform(-0.08, 0.08);
      const Vec3 n(std::cos(angle), std::sin(angle), 0);
      fit.add(radius * n + Vec3(0, 0, z), sign * n, 1.0);
    }
    REQUIRE(fit.finalize() == FitStatus::stable);
    const SurfaceDifferential d = fit.differential();
    // the normals' tangential parts are sin(a), the offsets R sin(a): exact,
    // but the square root turns the rounding of the zero eigenvalue (1e-16
    // of the others) into 1e-8 of them: kmin is 0 to 1e-6
    CHECK(d.kmax == Approx(1 / radius).margin(1e-9));
    CHECK(std::abs(d.kmin) < 1e-6);
    CHECK(std::abs(d.dmax.y()) == Approx(1).margin(1e-9));
  }
}

TEST_CASE("normal covariance fit: collinear offsets are undefined", "[fits][normal_covariance]") {
  NormalCovarianceFit fit;
  fit.init(Vec3::Zero(), Vec3::UnitZ());
  for (int i = 0; i < 10; ++i) fit.add(Vec3(0.1 * i, 0, 0), Vec3(0.01 * i, 0, 1).normalized(), 1.0);
  CHECK(fit.finalize() == FitStatus::undefined);
}
