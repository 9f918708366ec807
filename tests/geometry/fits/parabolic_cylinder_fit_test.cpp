// ParabolicCylinderFit (survey eq. 35-37) alone: a parabolic cylinder is
// recovered exactly, K = 0, H that of the implicit surface.
#include <catch2/catch.hpp>

#include <cmath>

#include "pcflow/geometry/fits/parabolic_cylinder_fit.hpp"
#include "pcflow/geometry/random.hpp"

using namespace pcflow;

TEST_CASE("parabolic cylinder fit: exact on z = a (u1 . q)^2 + l . q, K = 0", "[fits][parabolic_cylinder]") {
  const Eigen::Vector2d u1(0.6, 0.8);
  auto f = [&](double x, double y) { const double s = u1.x() * x + u1.y() * y; return 0.7 * s * s + 0.1 * x; };
  CHECK(dominantDirection(Eigen::Vector3d(2 * 0.7 * 0.36, 2 * 0.7 * 0.48, 2 * 0.7 * 0.64)).cwiseAbs().isApprox(u1));
  ParabolicCylinderFit fit;
  fit.init(Vec3::Zero(), {}, u1, 0.1);
  for (int i = 0; i < 40; ++i) {
    Random rng(1, static_cast<std::uint64_t>(i));
    const double x = rng.uniform(-0.1, 0.1), y = rng.uniform(-0.1, 0.1);
    fit.add(Vec3(x, y, f(x, y)), 1.0);
  }
  REQUIRE(fit.finalize() == FitStatus::stable);
  const SurfaceDifferential d = fit.differential();
  // F = z - f: gradient (-0.1, 0, 1) at the origin, Hessian -1.4 u1 u1^T
  Mat3 hessian = Mat3::Zero();
  hessian.topLeftCorner<2, 2>() = -1.4 * u1 * u1.transpose();
  const SurfaceDifferential truth = implicitSurfaceDifferential(Vec3(-0.1, 0, 1), hessian);
  CHECK(std::abs(d.gaussCurvature) < 1e-12);
  CHECK(d.meanCurvature == Approx(truth.meanCurvature).margin(1e-10));
  CHECK(d.normal.dot(truth.normal) == Approx(1).margin(1e-12));

  fit.init(Vec3::Zero(), {}, u1, 0.1);
  for (int i = 0; i < 3; ++i) fit.add(Vec3(0.01 * i, 0.02, 0), 1.0);
  CHECK(fit.finalize() == FitStatus::undefined);
}
