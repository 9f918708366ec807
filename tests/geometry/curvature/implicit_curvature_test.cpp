#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/random.hpp"

using pcflow::Mat3;
using pcflow::Random;
using pcflow::SurfaceDifferential;
using pcflow::Vec3;
using pcflow::implicitSurfaceDifferential;

namespace {

constexpr double kPi = 3.141592653589793;

Vec3 randomUnitVector(Random& rng) {
  const double z = rng.uniform(-1, 1), azimuth = rng.uniform(0, 2 * kPi);
  const double ring = std::sqrt(1 - z * z);
  return {ring * std::cos(azimuth), ring * std::sin(azimuth), z};
}

// Goldman 2005, eq. for surfaces: K = -det([[Hs, g], [g^T, 0]]) / |g|^4.
double goldmanGauss(const Vec3& g, const Mat3& hs) {
  Eigen::Matrix4d bordered = Eigen::Matrix4d::Zero();
  bordered.topLeftCorner<3, 3>() = hs;
  bordered.topRightCorner<3, 1>() = g;
  bordered.bottomLeftCorner<1, 3>() = g.transpose();
  return -bordered.determinant() / std::pow(g.squaredNorm(), 2);
}

// Goldman 2005: H_G = (g Hs g^T - |g|^2 tr Hs) / (2 |g|^3), which is -1/R for
// a sphere with outward gradient. pcflow's convention (outward sphere: +1/R)
// is its negative.
double goldmanMeanPcflowSign(const Vec3& g, const Mat3& hs) {
  const double goldman =
      (g.dot(hs * g) - g.squaredNorm() * hs.trace()) / (2 * std::pow(g.norm(), 3));
  return -goldman;
}

// Invariants every result must satisfy, to rounding (all curvatures here are
// O(1), so 1e-13 is ~500 ulps of slack for a handful of products and sums).
void checkFrame(const SurfaceDifferential& d) {
  CHECK(std::abs(d.normal.norm() - 1) < 1e-14);
  CHECK(std::abs(d.dmin.norm() - 1) < 1e-14);
  CHECK(std::abs(d.dmax.norm() - 1) < 1e-14);
  CHECK(std::abs(d.dmin.dot(d.dmax)) < 1e-13);
  CHECK(std::abs(d.dmin.dot(d.normal)) < 1e-13);
  CHECK(std::abs(d.dmax.dot(d.normal)) < 1e-13);
  CHECK((d.normal.cross(d.dmin) - d.dmax).norm() < 1e-13);  // right-handed (dmin, dmax, n)
  CHECK(d.kmin <= d.kmax);
  CHECK(d.meanCurvature == 0.5 * (d.kmin + d.kmax));
  CHECK(d.gaussCurvature == d.kmin * d.kmax);
}

// The torus (|p_xy| - R)^2 + z^2 - r^2 at parameters (u, v).
void torusDerivatives(double R, double r, double u, double v, Vec3& g, Mat3& hs) {
  const Vec3 radial(std::cos(u), std::sin(u), 0);
  const double rho = R + r * std::cos(v);
  const Vec3 p = rho * radial + Vec3(0, 0, r * std::sin(v));
  g = 2 * (rho - R) * radial + Vec3(0, 0, 2 * p.z());
  const Mat3 radialProjector = radial * radial.transpose();
  hs = 2 * radialProjector + 2 * (rho - R) / rho * (Mat3(Vec3(1, 1, 0).asDiagonal()) - radialProjector);
  hs(2, 2) += 2;
}

}  // namespace

TEST_CASE("tangentBasis is an orthonormal right-handed frame for every normal", "[shapes][implicit_curvature]") {
  Random rng(1, 0);
  for (int i = 0; i < 10000; ++i) {
    Vec3 n = randomUnitVector(rng);
    if (i < 6) n = Vec3::Unit(i % 3) * (i < 3 ? 1.0 : -1.0);  // the axes, both signs
    const auto [t1, t2] = pcflow::tangentBasis(n);
    CHECK(std::abs(t1.norm() - 1) < 1e-15 * 4);
    CHECK(std::abs(t2.norm() - 1) < 1e-15 * 4);
    CHECK(std::abs(t1.dot(t2)) < 1e-15 * 4);
    CHECK((t1.cross(t2) - n).norm() < 1e-15 * 4);
  }
  const auto [x, y] = pcflow::tangentBasis(Vec3::UnitZ());
  CHECK(x == Vec3::UnitX());
  CHECK(y == Vec3::UnitY());
}

TEST_CASE("sphere: kmin = kmax = H = +1/R with outward gradient, -1/R inward", "[shapes][implicit_curvature]") {
  // F = |x|^2 - R^2: g = 2p, Hs = 2I, S = P/R; the inward F = R^2 - |x|^2 flips both.
  const double R = 2.5;
  Random rng(2, 0);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p = R * randomUnitVector(rng);
    const SurfaceDifferential outward = implicitSurfaceDifferential(2 * p, 2 * Mat3::Identity());
    checkFrame(outward);
    CHECK((outward.normal - p / R).norm() < 1e-15 * 4);
    CHECK(outward.kmin == Approx(1 / R).epsilon(1e-14));
    CHECK(outward.kmax == Approx(1 / R).epsilon(1e-14));
    CHECK(outward.meanCurvature == Approx(1 / R).epsilon(1e-14));
    CHECK(outward.gaussCurvature == Approx(1 / (R * R)).epsilon(1e-14));
    // Umbilic: the frame is tangentBasis(n), deterministic.
    const auto [t1, t2] = pcflow::tangentBasis(outward.normal);
    CHECK(outward.dmin == t1);
    CHECK(outward.dmax == t2);

    const SurfaceDifferential inward = implicitSurfaceDifferential(-2 * p, -2 * Mat3::Identity());
    checkFrame(inward);
    CHECK((inward.normal + p / R).norm() < 1e-15 * 4);
    CHECK(inward.kmin == Approx(-1 / R).epsilon(1e-14));
    CHECK(inward.kmax == Approx(-1 / R).epsilon(1e-14));
    CHECK(inward.meanCurvature == Approx(-1 / R).epsilon(1e-14));
    CHECK(inward.gaussCurvature == Approx(1 / (R * R)).epsilon(1e-14));
  }
}

TEST_CASE("cylinder: k = 0 along the axis and 1/r around it", "[shapes][implicit_curvature]") {
  // F = x^2 + y^2 - r^2 (axis z): g = 2(x, y, 0), Hs = diag(2, 2, 0);
  // S = diag-part 2/(2r) = 1/r on the circle direction, 0 on the axis.
  const double r = 0.7;
  Random rng(3, 0);
  for (int i = 0; i < 1000; ++i) {
    const double t = rng.uniform(0, 2 * kPi), z = rng.uniform(-1, 1);
    const Vec3 p(r * std::cos(t), r * std::sin(t), z);
    const SurfaceDifferential d =
        implicitSurfaceDifferential(Vec3(2 * p.x(), 2 * p.y(), 0), Mat3(Vec3(2, 2, 0).asDiagonal()));
    checkFrame(d);
    CHECK(std::abs(d.kmin) < 1e-15 * 4);
    CHECK(d.kmax == Approx(1 / r).epsilon(1e-14));
    CHECK(d.meanCurvature == Approx(0.5 / r).epsilon(1e-14));
    CHECK(std::abs(d.gaussCurvature) < 1e-14);
    CHECK(std::abs(d.dmin.dot(Vec3::UnitZ())) > 1 - 1e-14);
    CHECK(std::abs(d.dmax.dot(Vec3(-std::sin(t), std::cos(t), 0))) > 1 - 1e-14);
  }
}

TEST_CASE("saddle z = xy at the origin: k = ±1 with directions at 45°", "[shapes][implicit_curvature]") {
  // F = z - xy: g = (0, 0, 1), Hs = [[0, -1, 0], [-1, 0, 0], [0, 0, 0]].
  // Along (1, 1)/√2 the graph is z = t^2/2, bending towards n = +z: k = -1;
  // along (1, -1)/√2 it is z = -t^2/2, bending away: k = +1. H = 0, K = -1.
  Mat3 hs = Mat3::Zero();
  hs(0, 1) = hs(1, 0) = -1;
  const SurfaceDifferential d = implicitSurfaceDifferential(Vec3::UnitZ(), hs);
  checkFrame(d);
  CHECK(d.normal == Vec3::UnitZ());
  CHECK(d.kmin == Approx(-1).epsilon(1e-15));
  CHECK(d.kmax == Approx(1).epsilon(1e-15));
  CHECK(std::abs(d.meanCurvature) < 1e-15);
  CHECK(d.gaussCurvature == Approx(-1).epsilon(1e-15));
  CHECK(std::abs(d.dmin.dot(Vec3(1, 1, 0).normalized())) == Approx(1).epsilon(1e-15));
  CHECK(std::abs(d.dmax.dot(Vec3(1, -1, 0).normalized())) == Approx(1).epsilon(1e-15));
}

TEST_CASE("ellipsoid at the pole of axis c: kmin = c/a^2, kmax = c/b^2", "[shapes][implicit_curvature]") {
  // Near (0, 0, c): z ≈ c - (c/2)(x^2/a^2 + y^2/b^2), a cap bending away from
  // the outward normal +z with curvatures c/a^2 along x and c/b^2 along y.
  const double a = 1, b = 0.6, c = 0.4;
  const Vec3 inverseSquared(1 / (a * a), 1 / (b * b), 1 / (c * c));
  const SurfaceDifferential d =
      implicitSurfaceDifferential(Vec3(0, 0, 2 / c), Mat3((2 * inverseSquared).asDiagonal()));
  checkFrame(d);
  CHECK(d.normal == Vec3::UnitZ());
  CHECK(d.kmin == Approx(c / (a * a)).epsilon(1e-15));
  CHECK(d.kmax == Approx(c / (b * b)).epsilon(1e-15));
  CHECK(std::abs(d.dmin.x()) == Approx(1).epsilon(1e-15));
  CHECK(std::abs(d.dmax.y()) == Approx(1).epsilon(1e-15));
}

TEST_CASE("Goldman's closed forms for K and H agree on tori, ellipsoids and any F", "[shapes][implicit_curvature]") {
  // The closed forms are exact for every regular point of every F, so the
  // eigen-decomposition must reproduce them to rounding: 1e-12, relative to
  // the curvature where it exceeds 1 (a few thousand ulps).
  Random rng(4, 0);
  const auto check = [](const Vec3& g, const Mat3& hs) {
    const SurfaceDifferential d = implicitSurfaceDifferential(g, hs);
    checkFrame(d);
    CHECK(d.gaussCurvature == Approx(goldmanGauss(g, hs)).epsilon(1e-12).margin(1e-12));
    CHECK(d.meanCurvature == Approx(goldmanMeanPcflowSign(g, hs)).epsilon(1e-12).margin(1e-12));
    // And the directions are eigenvectors of the 3x3 S = P Hs P / |g|.
    const Vec3 n = g.normalized();
    const Mat3 projector = Mat3::Identity() - n * n.transpose();
    const Mat3 shape = projector * hs * projector / g.norm();
    CHECK((shape * d.dmin - d.kmin * d.dmin).norm() < 1e-12);
    CHECK((shape * d.dmax - d.kmax * d.dmax).norm() < 1e-12);
  };
  SECTION("torus R = 1, r = 0.35") {
    for (int i = 0; i < 1000; ++i) {
      Vec3 g;
      Mat3 hs;
      torusDerivatives(1, 0.35, rng.uniform(0, 2 * kPi), rng.uniform(0, 2 * kPi), g, hs);
      check(g, hs);
    }
  }
  SECTION("ellipsoid (1, 0.6, 0.4)") {
    const Vec3 axes(1, 0.6, 0.4);
    const Vec3 inverseSquared = axes.cwiseProduct(axes).cwiseInverse();
    for (int i = 0; i < 1000; ++i) {
      const Vec3 p = axes.cwiseProduct(randomUnitVector(rng));
      check(2 * p.cwiseProduct(inverseSquared), Mat3((2 * inverseSquared).asDiagonal()));
    }
  }
  SECTION("random gradient and symmetric Hessian") {
    for (int i = 0; i < 1000; ++i) {
      const Vec3 g(rng.normal(), rng.normal(), rng.normal());
      Mat3 hs;
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col <= row; ++col) hs(row, col) = hs(col, row) = rng.normal();
      if (g.norm() > 0.5) check(g, hs);  // curvatures ~ |Hs| / |g| stay below ~10
    }
  }
}

TEST_CASE("scaling F by a positive constant changes nothing, negating it flips", "[shapes][implicit_curvature]") {
  Vec3 g;
  Mat3 hs;
  torusDerivatives(1, 0.35, 0.3, 2.0, g, hs);
  const SurfaceDifferential base = implicitSurfaceDifferential(g, hs);
  const SurfaceDifferential scaled = implicitSurfaceDifferential(3.7 * g, 3.7 * hs);
  CHECK((scaled.normal - base.normal).norm() < 1e-15 * 4);
  CHECK(scaled.kmin == Approx(base.kmin).epsilon(1e-14));
  CHECK(scaled.kmax == Approx(base.kmax).epsilon(1e-14));
  CHECK(std::abs(scaled.dmin.dot(base.dmin)) == Approx(1).epsilon(1e-14));

  // -F: the normal flips, S -> -S, so kmin' = -kmax and kmax' = -kmin.
  const SurfaceDifferential negated = implicitSurfaceDifferential(-g, -hs);
  checkFrame(negated);
  CHECK((negated.normal + base.normal).norm() < 1e-15 * 4);
  CHECK(negated.kmin == Approx(-base.kmax).epsilon(1e-14));
  CHECK(negated.kmax == Approx(-base.kmin).epsilon(1e-14));
  CHECK(std::abs(negated.dmin.dot(base.dmax)) == Approx(1).epsilon(1e-14));
}

TEST_CASE("a singular point is rejected", "[shapes][implicit_curvature]") {
  CHECK_THROWS_AS(implicitSurfaceDifferential(Vec3::Zero(), Mat3::Identity()), std::invalid_argument);
  CHECK_THROWS_AS(implicitSurfaceDifferential(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 1), Mat3::Identity()),
                  std::invalid_argument);
}
