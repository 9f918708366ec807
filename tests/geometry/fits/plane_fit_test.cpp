// PlaneFit (survey eq. 25–28) alone, on configurations with known answers.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "pcflow/geometry/fits/plane_fit.hpp"

using namespace pcflow;

namespace {

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double angleDegrees(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * 180 / std::numbers::pi;
}

FitStatus fitAll(PlaneFit& fit, const Vec3& query, const std::vector<Vec3>& points,
                 double weight = 1.0) {
  fit.init(query);
  for (const Vec3& p : points) fit.add(p, weight);
  return fit.finalize();
}

bool allFinite(const PlaneFit& fit) {
  return fit.normal().allFinite() && fit.tangent().allFinite() && fit.bitangent().allFinite() &&
         fit.centroid().allFinite() && fit.eigenvalues().allFinite() &&
         std::isfinite(fit.surfaceVariation());
}

void requireUndefined(const PlaneFit& fit) {
  REQUIRE(fit.status() == FitStatus::undefined);
  REQUIRE(fit.normal() == Vec3::Zero());
  REQUIRE(fit.tangent() == Vec3::Zero());
  REQUIRE(fit.bitangent() == Vec3::Zero());
  REQUIRE(allFinite(fit));
}

}  // namespace

TEST_CASE("plane fit of points on z = 0 gives (0, 0, 1) and zero variation", "[plane_fit]") {
  // Every q has q.z = 0 exactly, so the covariance's third row and column are
  // exactly zero and e_z is an exact eigenvector of eigenvalue 0.
  std::mt19937_64 rng(1);
  std::vector<Vec3> points;
  for (int i = 0; i < 40; ++i) points.emplace_back(uniform(rng) - 0.5, uniform(rng) - 0.5, 0);
  PlaneFit fit;
  REQUIRE(fitAll(fit, points[0], points) == FitStatus::stable);
  CHECK(std::abs(fit.normal().z()) == Approx(1.0).epsilon(1e-15));
  CHECK(std::abs(fit.normal().x()) <= 1e-15);
  CHECK(std::abs(fit.normal().y()) <= 1e-15);
  CHECK(fit.eigenvalues()[0] <= 1e-17);
  CHECK(fit.surfaceVariation() <= 1e-15);
  CHECK(fit.neighborCount() == 40);
  // The frame is orthonormal and right-handed.
  Mat3 frame;
  frame << fit.normal(), fit.tangent(), fit.bitangent();
  CHECK((frame.transpose() * frame - Mat3::Identity()).norm() <= 1e-14);
  CHECK(frame.determinant() == Approx(1.0).epsilon(1e-14));
  CHECK(fit.tangent().z() == Approx(0).margin(1e-15));
}

TEST_CASE("plane fit eigenvalues and variation on a hand-computed example", "[plane_fit]") {
  // The six points c +- a e_x, c +- b e_y, c +- h e_z with a = 1, b = 2,
  // h = 1/2 have barycenter c and covariance diag(2a^2, 2b^2, 2h^2) / 6 =
  // diag(1/3, 4/3, 1/12): lambda = (1/12, 1/3, 4/3), variation (1/12) /
  // (21/12) = 1/21, normal e_z, tangent e_x, bitangent e_y up to sign.
  // Weighting the two x points by 2 (total weight 8): diag(4/8, 8/8, 1/16):
  // lambda = (1/16, 1/2, 1), variation (1/16) / (25/16) = 1/25.
  const Vec3 c(5, -3, 2);
  const std::vector<Vec3> points = {c + Vec3(1, 0, 0), c - Vec3(1, 0, 0),   c + Vec3(0, 2, 0),
                                    c - Vec3(0, 2, 0), c + Vec3(0, 0, 0.5), c - Vec3(0, 0, 0.5)};
  PlaneFit fit;
  REQUIRE(fitAll(fit, points[2], points) == FitStatus::stable);
  CHECK(fit.centroid().isApprox(c, 1e-15));
  CHECK(fit.eigenvalues()[0] == Approx(1.0 / 12).epsilon(1e-14));
  CHECK(fit.eigenvalues()[1] == Approx(1.0 / 3).epsilon(1e-14));
  CHECK(fit.eigenvalues()[2] == Approx(4.0 / 3).epsilon(1e-14));
  CHECK(fit.surfaceVariation() == Approx(1.0 / 21).epsilon(1e-14));
  CHECK(angleDegrees(fit.normal(), Vec3::UnitZ()) <= 1e-12);
  CHECK(angleDegrees(fit.tangent(), Vec3::UnitX()) <= 1e-12);
  CHECK(angleDegrees(fit.bitangent(), Vec3::UnitY()) <= 1e-12);

  fit.init(points[0]);
  for (std::size_t j = 0; j < points.size(); ++j) fit.add(points[j], j < 2 ? 2.0 : 1.0);
  REQUIRE(fit.finalize() == FitStatus::stable);
  CHECK(fit.weightSum() == 8.0);
  CHECK(fit.eigenvalues()[0] == Approx(1.0 / 16).epsilon(1e-14));
  CHECK(fit.eigenvalues()[1] == Approx(0.5).epsilon(1e-14));
  CHECK(fit.eigenvalues()[2] == Approx(1.0).epsilon(1e-14));
  CHECK(fit.surfaceVariation() == Approx(1.0 / 25).epsilon(1e-14));

  // An off-centre set: the centroid is the weighted mean, in absolute coordinates.
  const std::vector<Vec3> skewed = {Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(0, 4, 0), Vec3(2, 2, 0)};
  fit.init(Vec3(10, 10, 10));
  fit.add(skewed[0], 1);
  fit.add(skewed[1], 3);
  fit.add(skewed[2], 2);
  fit.add(skewed[3], 2);
  fit.finalize();
  // (1*(1,0) + 3*(3,0) + 2*(0,4) + 2*(2,2)) / 8 = (14, 12) / 8
  CHECK(fit.centroid().isApprox(Vec3(1.75, 1.5, 0), 1e-15));
}

TEST_CASE("plane fit on a tilted plane matches its normal to rounding", "[plane_fit]") {
  // Points p = c + x u + y v on the plane through c spanned by orthonormal u,
  // v: the normal is u x v. The inputs carry rounding of 1e-16 relative to
  // their spread of 1, so the normal is good to ~1e-15 rad = 1e-13 degrees.
  const Vec3 u = Vec3(1, 2, 2) / 3;
  const Vec3 v = Vec3(2, 1, -2) / 3;
  const Vec3 n = u.cross(v);
  std::mt19937_64 rng(2);
  std::vector<Vec3> points;
  for (int i = 0; i < 30; ++i)
    points.push_back(Vec3(0.2, -0.1, 0.4) + (uniform(rng) - 0.5) * u + (uniform(rng) - 0.5) * v);
  PlaneFit fit;
  REQUIRE(fitAll(fit, points[3], points, 0.25) == FitStatus::stable);
  CHECK(angleDegrees(fit.normal(), n) <= 1e-11);
  CHECK(fit.surfaceVariation() <= 1e-15);
}

TEST_CASE("plane fit far from the origin gives the normals it gives at the origin",
          "[plane_fit]") {
  // Query-centred sums: p - query is the same vector wherever the cloud is.
  const Vec3 offset(1e6, -2e6, 3e6);
  SECTION("dyadic points: the translation is exact, so the fit is bit-identical") {
    // z = (x + 2y) / 4 with x, y multiples of 1/8: every coordinate has at
    // most 27 significant bits after the offset, so p + offset is exact and so
    // is (p + offset) - (query + offset).
    std::vector<Vec3> points;
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j) points.emplace_back(i / 8.0, j / 8.0, (i / 8.0 + j / 4.0) / 4);
    std::vector<Vec3> moved;
    for (const Vec3& p : points) moved.push_back(p + offset);
    PlaneFit atOrigin, far;
    fitAll(atOrigin, points[10], points);
    fitAll(far, moved[10], moved);
    CHECK(angleDegrees(atOrigin.normal(), far.normal()) <= 1e-6);
    CHECK(atOrigin.normal() == far.normal());
    CHECK(angleDegrees(far.normal(), Vec3(-1, -2, 4)) <= 1e-12);
    // The centroid is query + m: only that last addition rounds, by ulp(3e6) / 2.
    CHECK((far.centroid() - (atOrigin.centroid() + offset)).norm() <= 1e-9);
  }
  SECTION("random points: within 1e-6 degrees") {
    // Translating rounds each coordinate by up to ulp(3e6) / 2 = 2.3e-10, on
    // a neighborhood of spread 1 (non-planar: a paraboloid cap) that tilts the
    // normal by ~2.3e-10 rad = 1.3e-8 degrees; the bound 1e-6 degrees is the
    // requirement. Summing p p^T without centring would carry absolute errors
    // of eps * |p|^2 = 2e-3 on covariance entries of size 0.1: 1e-2 rad.
    std::mt19937_64 rng(3);
    std::vector<Vec3> points;
    for (int i = 0; i < 50; ++i) {
      const double x = uniform(rng) - 0.5, y = uniform(rng) - 0.5;
      points.emplace_back(x, y, 0.3 * x + 0.1 * y + 0.2 * (x * x + y * y));
    }
    std::vector<Vec3> moved;
    for (const Vec3& p : points) moved.push_back(p + offset);
    PlaneFit atOrigin, far;
    fitAll(atOrigin, points[0], points);
    fitAll(far, moved[0], moved);
    CHECK(angleDegrees(atOrigin.normal(), far.normal()) <= 1e-6);

    // The same covariance summed in absolute coordinates misses by far more,
    // which is what this test guards against.
    Vec3 sum = Vec3::Zero();
    Mat3 sumOuter = Mat3::Zero();
    for (const Vec3& p : moved) {
      sum += p;
      sumOuter += p * p.transpose();
    }
    const Vec3 mean = sum / 50.0;
    const Mat3 naive = sumOuter / 50.0 - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Mat3> solver(naive);
    CHECK(angleDegrees(solver.eigenvectors().col(0), atOrigin.normal()) > 1e-3);
  }
}

TEST_CASE("plane fit: collinear, identical and too few points are undefined", "[plane_fit]") {
  PlaneFit fit;
  SECTION("collinear points") {
    // Exactly on a line through (0.1, 0.2, 0.3) along (1, 2, 3): lambda1 is
    // rounding (1e-14 of lambda2 at most), below the 1e-10 threshold.
    std::mt19937_64 rng(4);
    std::vector<Vec3> points;
    for (int i = 0; i < 20; ++i)
      points.push_back(Vec3(0.1, 0.2, 0.3) + uniform(rng) * Vec3(1, 2, 3));
    fitAll(fit, points[0], points);
    requireUndefined(fit);
    CHECK(fit.eigenvalues()[2] > 0);
  }
  SECTION("axis-aligned collinear points") {
    std::vector<Vec3> points;
    for (int i = 0; i < 10; ++i) points.emplace_back(i, 0, 0);
    fitAll(fit, points[4], points);
    requireUndefined(fit);
  }
  SECTION("all identical points") {
    fitAll(fit, Vec3(1, 2, 3), std::vector<Vec3>(12, Vec3(1, 2, 3)));
    requireUndefined(fit);
    CHECK(fit.eigenvalues() == Vec3::Zero());
    CHECK(fit.surfaceVariation() == 0.0);
    CHECK(fit.centroid() == Vec3(1, 2, 3));
  }
  SECTION("1 and 2 neighbors") {
    fitAll(fit, Vec3::Zero(), {Vec3(1, 0, 0)});
    requireUndefined(fit);
    fitAll(fit, Vec3::Zero(), {Vec3(1, 0, 0), Vec3(0, 1, 0)});
    requireUndefined(fit);
    CHECK(fit.centroid().isApprox(Vec3(0.5, 0.5, 0)));
  }
  SECTION("no neighbors, zero weights, non-finite weights") {
    fit.init(Vec3(4, 5, 6));
    fit.finalize();
    requireUndefined(fit);
    CHECK(fit.centroid() == Vec3(4, 5, 6));
    const std::vector<Vec3> square = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0),
                                      Vec3(2, 0, 0), Vec3(0, 2, 0), Vec3(2, 2, 1)};
    fitAll(fit, Vec3::Zero(), square, 0.0);
    requireUndefined(fit);
    CHECK(fit.neighborCount() == 0);
    fit.init(Vec3::Zero());
    for (std::size_t j = 0; j < square.size(); ++j)
      fit.add(square[j], j < 2 ? 1.0 : (j % 2 == 0 ? std::nan("") : -1.0));
    fit.add(square[6], std::numeric_limits<double>::infinity());
    fit.finalize();
    requireUndefined(fit);  // only 2 neighbors count
    CHECK(fit.neighborCount() == 2);
  }
  SECTION("a non-finite point") {
    std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0),
                                Vec3(2, 0, 0), Vec3(0, 2, 0), Vec3(2, 2, 1)};
    points[3].y() = std::nan("");
    fitAll(fit, points[0], points);
    requireUndefined(fit);
  }
}

TEST_CASE("plane fit with 3 to 5 neighbors is unstable, with 6 stable", "[plane_fit]") {
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0),
                                    Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(1, 2, 0)};
  PlaneFit fit;
  for (std::size_t count = 3; count <= 6; ++count) {
    fitAll(fit, points[0], std::vector<Vec3>(points.begin(), points.begin() + count));
    CHECK(fit.status() == (count < 6 ? FitStatus::unstable : FitStatus::stable));
    CHECK(fit.neighborCount() == count);
    // All of them lie on z = 0, so even the unstable fits are exact here.
    CHECK(angleDegrees(fit.normal(), Vec3::UnitZ()) <= 1e-12);
  }
}

TEST_CASE("plane fit uses the QL eigensolver: computeDirect loses thin strips", "[plane_fit]") {
  // A scan-line strip: 16 points of a plane spread 1 along one direction and
  // 1e-3 across, randomly rotated. The normal is known exactly (R e_z); the
  // inputs' rounding bounds its error at ~1e-16 / 1e-3 rad = 6e-12 degrees.
  // Measured worst case over 2000 strips: compute() 2e-8 degrees,
  // computeDirect() 0.024 degrees (its closed-form roots carry an absolute
  // error of eps * lambda2 into lambda1 = 1e-6 lambda2).
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  double worstFit = 0, worstDirect = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Quaterniond rotation(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    rotation.normalize();
    const Mat3 r = rotation.toRotationMatrix();
    std::vector<Vec3> points;
    for (int i = 0; i < 16; ++i)
      points.push_back(r * Vec3(2 * uniform(rng) - 1, 1e-3 * (2 * uniform(rng) - 1), 0) +
                       Vec3(0.3, 0.2, 0.1));
    PlaneFit fit;
    REQUIRE(fitAll(fit, points[0], points) == FitStatus::stable);
    worstFit = std::max(worstFit, angleDegrees(fit.normal(), r.col(2)));

    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : points) mean += p;
    mean /= 16.0;
    Mat3 covariance = Mat3::Zero();
    for (const Vec3& p : points) covariance += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Mat3> direct;
    direct.computeDirect(covariance / 16.0);
    worstDirect = std::max(worstDirect, angleDegrees(direct.eigenvectors().col(0), r.col(2)));
  }
  CHECK(worstFit <= 1e-6);
  CHECK(worstDirect > 1e-4);
}
