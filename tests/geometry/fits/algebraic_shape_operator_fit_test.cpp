// AlgebraicShapeOperatorFit (ASO, survey eq. 47-50) alone: exact on a sphere
// for every kernel, near and far from the origin; its gradient and Hessian
// are the derivatives of the refitted field (central differences in long
// double, every smooth kernel, a noisy torus patch); a plane gives H = K = 0
// exactly; on a torus it converges to the exact curvatures; degenerate
// inputs are undefined.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "pcflow/geometry/fits/algebraic_shape_operator_fit.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;

namespace {

constexpr double kPi = 3.141592653589793;

using LongFit = BasicAlgebraicShapeOperatorFit<long double>;

struct OrientedCloud {
  std::vector<Vec3> points, normals;
};

// n points of the sphere (centre, R) within the cap of angular radius
// `angle` around `axis`, with their outward normals (sphere_fit_test's patch).
OrientedCloud sphereCap(const Vec3& centre, double radius, const Vec3& axis, double angle, int n, std::uint64_t seed) {
  OrientedCloud cloud;
  const Vec3 a = axis.normalized();
  const auto [t1, t2] = tangentBasis(a);
  for (int i = 0; i < n; ++i) {
    Random rng(seed, static_cast<std::uint64_t>(i));
    const double cosTheta = rng.uniform(std::cos(angle), 1), phi = rng.uniform(0, 2 * kPi);
    const double sinTheta = std::sqrt(1 - cosTheta * cosTheta);
    const Vec3 d = cosTheta * a + sinTheta * (std::cos(phi) * t1 + std::sin(phi) * t2);
    cloud.points.push_back(centre + radius * d);
    cloud.normals.push_back(d);
  }
  return cloud;
}

AlgebraicShapeOperatorFit fitAt(const OrientedCloud& cloud, const Vec3& query, double radius, Kernel kernel,
                                const Vec3& offset = Vec3::Zero()) {
  AlgebraicShapeOperatorFit fit;
  fit.init(query + offset, radius, kernel);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) fit.add(cloud.points[i] + offset, cloud.normals[i]);
  fit.finalize();
  return fit;
}

LongFit longFitAt(const OrientedCloud& cloud, const LongFit::Vector& query, long double radius, Kernel kernel) {
  LongFit fit;
  fit.init(query, radius, kernel);
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    fit.add(cloud.points[i].cast<long double>(), cloud.normals[i].cast<long double>());
  fit.finalize();
  return fit;
}

// The torus samples within 1.5 r of sample `queryIndex` (the first with
// K < 0: a saddle, far from any sphere), positions moved by 0.02 r and
// normals by about 0.1 rad of Gaussian noise, the query's own sample kept
// exact so that a neighbor sits at the query.
OrientedCloud noisyTorusPatch(const SampledShape& torus, std::size_t queryIndex, double radius) {
  OrientedCloud cloud;
  for (std::size_t i = 0; i < torus.positions.size(); ++i) {
    if ((torus.positions[i] - torus.positions[queryIndex]).norm() > 1.5 * radius) continue;
    Random rng(7, i);
    Vec3 p = torus.positions[i], n = torus.normal[i];
    if (i != queryIndex) {
      p += 0.02 * radius * Vec3(rng.normal(), rng.normal(), rng.normal());
      n = (n + 0.1 * Vec3(rng.normal(), rng.normal(), rng.normal())).normalized();
    }
    cloud.points.push_back(p);
    cloud.normals.push_back(n);
  }
  return cloud;
}

std::size_t firstSaddle(const SampledShape& shape) {
  std::size_t i = 0;
  while (shape.gaussCurvature[i] > -0.5) ++i;
  return i;
}

}  // namespace

TEST_CASE("algebraic shape operator: a sphere's normal and H = kmin = kmax = 1/R are exact, far from the origin too",
          "[fits][aso]") {
  // With exact outward unit normals APSS fits the sphere exactly at every
  // evaluation point y, whatever the weights: f(y) = lambda(y) f*(y) with
  // f* = (|y - c|^2 - R^2) / 2R (here even lambda = 1: u_q = 1/2R, u_l = -c/R,
  // u_c = (|c|^2 - R^2)/2R is what the closed form gives for n = (p - c)/R).
  // At a point x of the sphere f*(x) = 0, so grad f = lambda grad f* and
  // Hess f = lambda Hess f* + grad lambda grad f*^T + grad f* grad lambda^T,
  // whose last two terms P^T . P removes (P^T grad f* = 0): W = P^T Hess f* P /
  // |grad f*| = I / R exactly. The error is rounding: of O(1) sums near the
  // origin, 1e-15 measured, bound 1e-12 relative; at 1e6 the inputs' last
  // 1e-10 absolute digits, over r = 0.2, are 5e-10 in the fit's frame,
  // amplified by 1/spread (about 1e2): measured 1e-8, bound 1e-6.
  const double sphereRadius = 0.5, radius = 0.2;
  const Vec3 axis(1, 2, -0.5);
  const OrientedCloud cap = sphereCap(Vec3::Zero(), sphereRadius, axis, 0.6, 400, 1);
  const Vec3 query = sphereRadius * axis.normalized();
  for (Kernel kernel : {Kernel::constant, Kernel::gaussian, Kernel::biweight, Kernel::wendland, Kernel::bump}) {
    for (const Vec3& offset : {Vec3(0, 0, 0), Vec3(1e6, -2e6, 5e5)}) {
      INFO("kernel " << kernelName(kernel) << ", offset " << offset.transpose());
      const double tolerance = offset.norm() > 0 ? 1e-6 : 1e-12;
      const AlgebraicShapeOperatorFit fit = fitAt(cap, query, radius, kernel, offset);
      REQUIRE(fit.status() == FitStatus::stable);
      const SurfaceDifferential& d = fit.differential();
      CHECK(std::abs(d.normal.dot(axis.normalized()) - 1) < tolerance);
      CHECK(std::abs(d.kmin - 1 / sphereRadius) < tolerance / sphereRadius);
      CHECK(std::abs(d.kmax - 1 / sphereRadius) < tolerance / sphereRadius);
      CHECK(std::abs(d.meanCurvature - 1 / sphereRadius) < tolerance / sphereRadius);
      CHECK(std::abs(d.gaussCurvature - 1 / (sphereRadius * sphereRadius)) < tolerance / (sphereRadius * sphereRadius));
      CHECK(std::abs(fit.potential()) < tolerance * radius);
    }
  }

  // lambda = 1 at every y: off the sphere the level set through x is the
  // concentric sphere of radius R + delta, f(x) = ((R + delta)^2 - R^2) / 2R.
  const double delta = 0.03;
  const AlgebraicShapeOperatorFit off = fitAt(cap, query * (1 + delta / sphereRadius), radius, Kernel::biweight);
  REQUIRE(off.status() == FitStatus::stable);
  CHECK(std::abs(off.differential().meanCurvature - 1 / (sphereRadius + delta)) < 1e-12);
  CHECK(std::abs(off.differential().gaussCurvature - std::pow(sphereRadius + delta, -2)) < 1e-12);
  CHECK(std::abs(off.potential() - (2 * sphereRadius * delta + delta * delta) / (2 * sphereRadius)) < 1e-12);

  // inward normals: the field and its curvature change sign
  OrientedCloud inward = cap;
  for (Vec3& n : inward.normals) n = -n;
  const AlgebraicShapeOperatorFit flipped = fitAt(inward, query, radius, Kernel::biweight);
  REQUIRE(flipped.status() == FitStatus::stable);
  CHECK(std::abs(flipped.differential().meanCurvature + 1 / sphereRadius) < 1e-12);
  CHECK(std::abs(flipped.differential().normal.dot(axis.normalized()) + 1) < 1e-12);
}

TEST_CASE("algebraic shape operator: gradient and Hessian are the refitted field's central differences, every kernel",
          "[fits][aso]") {
  // Eq. 47-48 differentiate u(y) through the weights. Refitting at x +- h e_k
  // and differencing the potential f(x +- h e_k) (resp. the gradient) checks
  // the gradient (resp. each Hessian column), in long double, on a noisy
  // torus saddle where no term vanishes by symmetry. Queries: a sample (a
  // neighbor at t = 0, the Omega''(0) I branch) and a point off the surface.
  // Samples within 1e-4 r of the support's boundary are dropped: there the
  // truncated Gaussian steps and the biweight's Omega'' jumps, and a step of
  // h = 1e-6 r must not move any neighbor across it.
  // Tolerance: truncation (h/r)^2 / 6 times derivatives varying on the scale
  // r, 1e-13 relative; rounding, the potential's ~1e-17 relative error
  // (long double eps = 1.1e-19, a few hundred operations) over 2h/r = 2e-6,
  // 1e-11. Measured: <= 2e-13 (gradient), <= 1e-12 relative (Hessian), so
  // 1e-10 and 1e-9 leave a margin of 100 or more; a wrong exponent in a kernel
  // derivative moves the Hessian by more than 1e-2. Wendland's
  // Omega = 1 - 10 t^2 + 20 t^3 - ... is only C^2 at t = 0 (the |d|^3 term),
  // so with a neighbor at the query the central difference of the gradient
  // is O(h) off (Omega'''(0+) = 120, times that neighbor's share of the
  // weight): measured 4e-9 relative, bound 1e-7.
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = 20000, .seed = 1});
  const std::size_t queryIndex = firstSaddle(torus);
  const double radius = 0.25;
  const OrientedCloud patch = noisyTorusPatch(torus, queryIndex, radius);
  const long double h = 1e-6L * radius;
  for (const Vec3& shift : {Vec3(0, 0, 0), Vec3(0.01, -0.02, 0.015)}) {
    const LongFit::Vector query = (torus.positions[queryIndex] + shift).cast<long double>();
    OrientedCloud cloud;
    for (std::size_t i = 0; i < patch.points.size(); ++i) {
      const long double t = (patch.points[i].cast<long double>() - query).norm() / radius;
      if (std::abs(t - 1) < 1e-4L) continue;
      cloud.points.push_back(patch.points[i]);
      cloud.normals.push_back(patch.normals[i]);
    }
    for (Kernel kernel : {Kernel::gaussian, Kernel::biweight, Kernel::wendland, Kernel::bump}) {
      INFO("kernel " << kernelName(kernel) << ", query shifted by " << shift.transpose());
      const LongFit fit = longFitAt(cloud, query, radius, kernel);
      REQUIRE(fit.status() == FitStatus::stable);
      const long double hessianNorm = fit.hessian().norm();
      const long double hessianTolerance = kernel == Kernel::wendland && shift.norm() == 0 ? 1e-7L : 1e-9L;
      for (int k = 0; k < 3; ++k) {
        const LongFit::Vector step = h * LongFit::Vector::Unit(k);
        const LongFit plus = longFitAt(cloud, query + step, radius, kernel);
        const LongFit minus = longFitAt(cloud, query - step, radius, kernel);
        const long double gradientError = (plus.potential() - minus.potential()) / (2 * h) - fit.gradient()[k];
        const LongFit::Vector column = (plus.gradient() - minus.gradient()) / (2 * h);
        const long double hessianError = (column - fit.hessian().col(k)).norm() / hessianNorm;
        INFO("axis " << k << ": gradient error " << static_cast<double>(gradientError) << ", relative Hessian error "
                     << static_cast<double>(hessianError));
        CHECK(std::abs(gradientError) < 1e-10L);
        CHECK(hessianError < hessianTolerance);
      }
    }
  }
}

TEST_CASE("algebraic shape operator: the same answer 1e6 away from the origin", "[fits][aso]") {
  // The noisy torus saddle shifted by ~2e6: the sums are taken in the
  // query's frame, so only the inputs' rounding changes (1e-10 absolute, 4e-10
  // over r = 0.25, amplified by the closed form's ~1e2 conditioning): 1e-6
  // relative.
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = 20000, .seed = 1});
  const std::size_t queryIndex = firstSaddle(torus);
  const double radius = 0.25;
  const OrientedCloud patch = noisyTorusPatch(torus, queryIndex, radius);
  const Vec3 query = torus.positions[queryIndex] + Vec3(0.01, -0.02, 0.015);
  const AlgebraicShapeOperatorFit near = fitAt(patch, query, radius, Kernel::biweight);
  const AlgebraicShapeOperatorFit far = fitAt(patch, query, radius, Kernel::biweight, Vec3(1e6, -2e6, 5e5));
  REQUIRE(near.status() == FitStatus::stable);
  REQUIRE(far.status() == FitStatus::stable);
  const double curvatureScale = std::abs(near.differential().kmin) + std::abs(near.differential().kmax);
  CHECK(std::abs(far.differential().normal.dot(near.differential().normal) - 1) < 1e-6);
  CHECK(std::abs(far.differential().kmin - near.differential().kmin) < 1e-6 * curvatureScale);
  CHECK(std::abs(far.differential().kmax - near.differential().kmax) < 1e-6 * curvatureScale);
  CHECK(std::abs(far.potential() - near.potential()) < 1e-6 * radius);
}

TEST_CASE("algebraic shape operator: a plane has H = K = 0", "[fits][aso]") {
  // The plane z = 0 with normal +z, the query on it: q_z = 0 and n = e_z at
  // every neighbor, so the jets of sum w q.n, sum w q_z, sum w n_x, sum w n_y
  // are exactly 0, hence u_q, u_c, u_l,x, u_l,y are exactly 0 at every y and
  // Hess f = grad u_l,z e_z^T + e_z grad u_l,z^T has no tangential entry:
  // H = K = 0 in floating point, not just to rounding.
  OrientedCloud plane;
  for (int i = 0; i < 60; ++i) {
    Random rng(3, static_cast<std::uint64_t>(i));
    plane.points.emplace_back(rng.uniform(-0.12, 0.12), rng.uniform(-0.12, 0.12), 0);
    plane.normals.push_back(Vec3::UnitZ());
  }
  for (Kernel kernel : {Kernel::biweight, Kernel::wendland, Kernel::gaussian, Kernel::bump}) {
    INFO("kernel " << kernelName(kernel));
    const AlgebraicShapeOperatorFit fit = fitAt(plane, plane.points[0], 0.1, kernel);
    REQUIRE(fit.status() == FitStatus::stable);
    CHECK(fit.differential().normal == Vec3::UnitZ());
    CHECK(fit.differential().kmin == 0);
    CHECK(fit.differential().kmax == 0);
    CHECK(fit.differential().gaussCurvature == 0);
  }
  // Tilted: the same cancellations hold to the rounding of O(1) sums, 1e-15 /
  // r. 3e6 away the positions are rounded to half an ulp of 3e6, 2.3e-10, a
  // noise across the plane whose curvature is about 2.3e-10 / r^2 = 2.3e-8
  // (measured 1.1e-8): 1e-7.
  const Mat3 rotation = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  for (const Vec3& offset : {Vec3(0, 0, 0), Vec3(1e6, 2e6, -3e6)}) {
    INFO("offset " << offset.transpose());
    OrientedCloud tilted;
    for (std::size_t i = 0; i < plane.points.size(); ++i) {
      tilted.points.push_back(rotation * plane.points[i] + offset);
      tilted.normals.push_back(rotation * plane.normals[i]);
    }
    const double tolerance = offset.norm() > 0 ? 1e-7 : 1e-12;
    const AlgebraicShapeOperatorFit fit = fitAt(tilted, tilted.points[5], 0.1, Kernel::biweight);
    REQUIRE(fit.status() == FitStatus::stable);
    CHECK(std::abs(fit.differential().normal.dot(rotation * Vec3::UnitZ()) - 1) < 1e-12);
    CHECK(std::abs(fit.differential().kmin) < tolerance);
    CHECK(std::abs(fit.differential().kmax) < tolerance);
  }
}

TEST_CASE("algebraic shape operator: converges to a torus's exact curvatures", "[fits][aso]") {
  // Torus R = 1, r = 0.35 (kmin, kmax in [-1.9, 2.9]), 400000 samples
  // uniform by area (no noise), biweight, the first 50 samples as queries.
  // The error is the fit's bias, which shrinks with r, plus the sampling's
  // randomness, which grows as the neighbors get fewer. Measured RMS over
  // these 50 queries: r = 0.4 (15000 neighbors): H 4.8e-3, kmin/kmax 6.7e-3,
  // normal 1.4e-3 rad; r = 0.2 (3700): 2.8e-3, 3.2e-3, 1.8e-4 rad. (Over 200
  // queries r = 0.1 gives 5.7e-3, 7.1e-3 with 900 neighbors, sampling-limited:
  // 1.6M samples give 2.1e-3, 2.5e-3 there.) Bounds: about twice the
  // measured, and the smaller radius at least as good as the larger one.
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = 400000, .seed = 3});
  const std::size_t queryCount = 50;
  double previous = std::numeric_limits<double>::infinity();
  for (const double radius : {0.4, 0.2}) {
    double squaredH = 0, squaredK = 0, squaredAngle = 0;
    for (std::size_t q = 0; q < queryCount; ++q) {
      AlgebraicShapeOperatorFit fit;
      fit.init(torus.positions[q], radius);
      for (std::size_t i = 0; i < torus.positions.size(); ++i) fit.add(torus.positions[i], torus.normal[i]);
      REQUIRE(fit.finalize() == FitStatus::stable);
      const SurfaceDifferential& d = fit.differential();
      squaredH += std::pow(d.meanCurvature - torus.meanCurvature[q], 2);
      squaredK += 0.5 * (std::pow(d.kmin - torus.kmin[q], 2) + std::pow(d.kmax - torus.kmax[q], 2));
      squaredAngle += std::pow(std::acos(std::min(1.0, d.normal.dot(torus.normal[q]))), 2);
    }
    const double rmsH = std::sqrt(squaredH / queryCount), rmsK = std::sqrt(squaredK / queryCount);
    const double rmsAngle = std::sqrt(squaredAngle / queryCount);
    INFO("r = " << radius << ": RMS error H " << rmsH << ", kmin/kmax " << rmsK << ", normal " << rmsAngle << " rad");
    CHECK(rmsH < (radius > 0.3 ? 8e-3 : 6e-3));
    CHECK(rmsK < (radius > 0.3 ? 1.1e-2 : 7e-3));
    CHECK(rmsAngle < (radius > 0.3 ? 3e-3 : 5e-4));
    CHECK(rmsK <= previous);
    previous = rmsK;
  }
}

TEST_CASE("algebraic shape operator: degenerate inputs are undefined, few neighbors unstable", "[fits][aso]") {
  const OrientedCloud cap = sphereCap(Vec3(0.1, -0.2, 0.3), 0.5, Vec3(0, 0, 1), 0.5, 200, 5);
  const Vec3 query(0.1, -0.2, 0.8);
  AlgebraicShapeOperatorFit fit;

  fit.init(query, 0.2);
  for (std::size_t i = 0; i < 3; ++i) fit.add(cap.points[i], cap.normals[i]);
  CHECK(fit.finalize() == FitStatus::undefined);
  CHECK(fit.differential().normal == Vec3::Zero());
  fit.init(query, 1.0);  // a wider support: these 5 are all inside
  for (std::size_t i = 0; i < 5; ++i) fit.add(cap.points[i], cap.normals[i]);
  CHECK(fit.finalize() == FitStatus::unstable);

  fit.init(query, 0.2);
  for (int i = 0; i < 10; ++i) fit.add(query, Vec3::UnitZ());
  CHECK(fit.finalize() == FitStatus::undefined);  // all at one place

  fit.init(query + Vec3(1, 0, 0), 0.2);
  for (std::size_t i = 0; i < cap.points.size(); ++i) fit.add(cap.points[i], cap.normals[i]);
  CHECK(fit.finalize() == FitStatus::undefined);  // every neighbor beyond the support

  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.init(Vec3(nan, 0, 0), 0.2);
  for (std::size_t i = 0; i < cap.points.size(); ++i) fit.add(cap.points[i], cap.normals[i]);
  CHECK(fit.finalize() == FitStatus::undefined);

  // non-finite neighbors and normals are ignored: the cap's exact answer stays
  fit.init(query, 0.2);
  for (std::size_t i = 0; i < cap.points.size(); ++i) fit.add(cap.points[i], cap.normals[i]);
  fit.add(Vec3(nan, 0, 0), Vec3::UnitZ());
  fit.add(query, Vec3(nan, nan, nan));
  REQUIRE(fit.finalize() == FitStatus::stable);
  CHECK(std::abs(fit.differential().meanCurvature - 2) < 1e-12);

  // the query at the centre of a sphere of radius r/2: f = (|y - c|^2 - R^2)/2R
  // has grad f = 0 there, no normal (rounding leaves 1e-16, under 1e-8)
  const OrientedCloud sphere = sphereCap(Vec3(0.3, 0.1, -0.2), 0.1, Vec3(0, 0, 1), kPi, 200, 6);
  fit.init(Vec3(0.3, 0.1, -0.2), 0.2);
  for (std::size_t i = 0; i < sphere.points.size(); ++i) fit.add(sphere.points[i], sphere.normals[i]);
  CHECK(fit.finalize() == FitStatus::undefined);

  CHECK_THROWS_AS(fit.init(query, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(fit.init(query, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(fit.init(query, std::numeric_limits<double>::infinity()), std::invalid_argument);
  CHECK_THROWS_AS(fit.init(query, nan), std::invalid_argument);
}
