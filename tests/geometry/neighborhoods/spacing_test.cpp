// estimateSpacing against what s = sqrt(area / n) and pi r_6^2 = 6 s^2 predict.
#include <catch2/catch.hpp>
#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "pcflow/geometry/neighborhoods/spacing.hpp"

using namespace pcflow;

namespace {

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::vector<Vec3> uniformSquare(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> points(n);
  for (Vec3& p : points) p = Vec3(uniform(rng), uniform(rng), 0);
  return points;
}

// Uniform on the unit sphere: z uniform in [-1, 1], azimuth uniform
// (Archimedes' hat-box theorem).
std::vector<Vec3> uniformSphere(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> points(n);
  for (Vec3& p : points) {
    const double z = 2 * uniform(rng) - 1;
    const double phi = 2 * std::numbers::pi * uniform(rng);
    const double rho = std::sqrt(1 - z * z);
    p = Vec3(rho * std::cos(phi), rho * std::sin(phi), z);
  }
  return points;
}

// The median of pi r_6^2 / s^2 for uniform random samples: r_6^2 pi density
// is Gamma(6, 1) (the 6th arrival of a planar Poisson process), median 5.6702.
const double gammaMedianFactor = std::sqrt(5.670161 / 6.0);  // 0.97211

}  // namespace

TEST_CASE("spacing of a square grid of step h is sqrt(pi/3) h", "[spacing]") {
  // Interior points: 4 neighbors at h, 4 at sqrt(2) h, so r_6 = sqrt(2) h and
  // s = sqrt(2) h sqrt(pi/6) = sqrt(pi/3) h = 1.02333 h. Boundary points
  // (r_6 = 2 h or sqrt(5) h) are 2% of a 200 x 200 grid, so the median is an
  // interior value; the coordinates i h carry rounding of 1e-16 relative.
  const double h = 0.01;
  for (const Vec3& origin : {Vec3(0, 0, 0), Vec3(-3.5, 12.25, 7)}) {
    std::vector<Vec3> grid;
    for (int i = 0; i < 200; ++i)
      for (int j = 0; j < 200; ++j) grid.push_back(origin + Vec3(i * h, j * h, 0));
    CHECK(estimateSpacing(grid) == Approx(std::sqrt(std::numbers::pi / 3) * h).epsilon(1e-12));
  }
  // The same grid tilted out of the coordinate planes.
  const Vec3 u = Vec3(1, 2, 2) / 3;
  const Vec3 v = Vec3(2, 1, -2) / 3;  // orthonormal to u
  std::vector<Vec3> tilted;
  for (int i = 0; i < 150; ++i)
    for (int j = 0; j < 150; ++j) tilted.push_back(i * h * u + j * h * v);
  CHECK(estimateSpacing(tilted) == Approx(std::sqrt(std::numbers::pi / 3) * h).epsilon(1e-12));
}

TEST_CASE("spacing of uniform samples of the unit square is about sqrt(1/n)", "[spacing]") {
  // Expected s = 0.9721 sqrt(1/n) (Gamma median, see above), raised by the
  // boundary: points within r_6 of an edge see a half-empty disk; measured
  // over 20 seeds at n = 20000: 0.9730 .. 0.9788 (mean 0.9760). The sample
  // median of 20000 values of s_i (coefficient of variation 0.20 for
  // sqrt(Gamma(6))) has a standard deviation of 1.25 * 0.20 / sqrt(20000) =
  // 0.18%, so the tolerance is the 0.4% boundary bias plus 5 sigma (0.9%),
  // rounded up to 1.5%.
  const std::size_t n = 20000;
  for (std::uint64_t seed : {1, 2, 3}) {
    const double s = estimateSpacing(uniformSquare(n, seed));
    CHECK(s / std::sqrt(1.0 / n) == Approx(gammaMedianFactor).epsilon(0.015));
  }
}

TEST_CASE("spacing of uniform samples of the unit sphere is about sqrt(4 pi / n)", "[spacing]") {
  // No boundary: 0.9721 sqrt(4 pi / n) up to the 0.18% statistical spread
  // and a curvature effect of order (r_6 / R)^2 = 1e-4; measured over 20
  // seeds: 0.9690 .. 0.9754. Tolerance 5 sigma = 0.9%, rounded to 1%.
  const std::size_t n = 20000;
  for (std::uint64_t seed : {4, 5, 6}) {
    const double s = estimateSpacing(uniformSphere(n, seed));
    CHECK(s / std::sqrt(4 * std::numbers::pi / n) == Approx(gammaMedianFactor).epsilon(0.01));
  }
}

TEST_CASE("spacing of a thinned cloud (maxPoints) is scaled back to the full density", "[spacing]") {
  // Every 4th of 80000 uniform sphere samples is still uniform, at a quarter
  // of the density: its s is twice the full cloud's, and the scale
  // sqrt(20000 / 80000) brings it back to 0.9721 sqrt(4 pi / n), within the
  // thinned estimate's own 1% (see above).
  const std::size_t n = 80000;
  const std::vector<Vec3> sphere = uniformSphere(n, 7);
  const double thinned = estimateSpacing(sphere, {.maxPoints = 20000});
  CHECK(thinned / std::sqrt(4 * std::numbers::pi / n) == Approx(gammaMedianFactor).epsilon(0.01));
  CHECK(thinned != estimateSpacing(sphere));  // it did thin
  CHECK(estimateSpacing(sphere, {.maxPoints = n}) == estimateSpacing(sphere));
}

TEST_CASE("spacing ignores duplicated points", "[spacing]") {
  // 20% of the points duplicated (some several times), appended or
  // interleaved: the distinct positions are the same, so s is the same
  // double. (Counting duplicates would lower s by 1 - 1/sqrt(1.2) = 8.7%.)
  const std::size_t n = 20000;
  const std::vector<Vec3> clean = uniformSquare(n, 7);
  const double s = estimateSpacing(clean);
  std::mt19937_64 rng(8);
  std::vector<Vec3> appended = clean;
  for (std::size_t j = 0; j < n / 5; ++j) appended.push_back(clean[rng() % n]);
  std::vector<Vec3> interleaved;
  for (std::size_t j = 0; j < n; ++j) {
    interleaved.push_back(clean[j]);
    if (j % 5 == 0) interleaved.push_back(clean[j]);
  }
  CHECK(estimateSpacing(appended) == s);
  CHECK(estimateSpacing(interleaved) == s);
  CHECK(std::abs(estimateSpacing(appended) / s - 1) < 0.1);
}

TEST_CASE("spacing moves little with 5% far outliers", "[spacing]") {
  // 1000 outliers spread over a box 100 times the square's size: each one
  // gets a huge s_i, so the median moves from the inliers' 50% quantile to
  // their 50/95 = 52.6% quantile: about +0.066 standard deviations of s_i,
  // i.e. +1.3% (measured over 10 seeds: +1.0% .. +1.4%). Bound: < 10% as
  // required, and in (0, 2.5%) as predicted, with 5 sigma of the 0.18% noise
  // (two medians) on top.
  const std::size_t n = 20000;
  std::vector<Vec3> points = uniformSquare(n, 9);
  const double s = estimateSpacing(points);
  std::mt19937_64 rng(10);
  for (std::size_t j = 0; j < n / 20; ++j)
    points.emplace_back(100 * uniform(rng) - 50, 100 * uniform(rng) - 50, 100 * uniform(rng) - 50);
  const double change = estimateSpacing(points) / s - 1;
  CHECK(std::abs(change) < 0.1);
  CHECK(change > 0);
  CHECK(change < 0.025);
}

TEST_CASE("spacing with few samples, and at any thread count, is deterministic", "[spacing]") {
  const std::vector<Vec3> points = uniformSphere(50000, 11);
  double one = 0, two = 0;
  tbb::task_arena(1).execute([&] { one = estimateSpacing(points); });
  tbb::task_arena(2).execute([&] { two = estimateSpacing(points); });
  CHECK(one == two);
  // 2000 strided samples instead of 20000: the same estimate within the
  // larger noise of a 2000-sample median (0.57%, 5 sigma = 3%).
  const double coarse = estimateSpacing(points, {.maxSamples = 2000});
  CHECK(coarse == Approx(one).epsilon(0.03));
  // k = 12: the Gamma(12) median 11.668 gives 0.9861 sqrt(4 pi / n).
  CHECK(estimateSpacing(points, {.k = 12}) / std::sqrt(4 * std::numbers::pi / 50000.0) ==
        Approx(std::sqrt(11.6684 / 12)).epsilon(0.01));
}

TEST_CASE("spacing rejects too few points and identical points", "[spacing]") {
  try {
    estimateSpacing(uniformSquare(6, 12));
    FAIL("6 points were accepted");
  } catch (const std::invalid_argument& error) {
    CHECK(std::string(error.what()) ==
          "estimateSpacing: k = 6 needs at least 7 points (k neighbors plus the point itself); "
          "the cloud has 6");
  }
  CHECK_NOTHROW(estimateSpacing(uniformSquare(7, 12)));
  try {
    estimateSpacing(std::vector<Vec3>(100, Vec3(1, 2, 3)));
    FAIL("identical points were accepted");
  } catch (const std::invalid_argument& error) {
    CHECK(std::string(error.what()).find("all 100 points are at the same position") !=
          std::string::npos);
  }
  // 100 points on 5 distinct positions: fewer than k + 1 = 7.
  std::vector<Vec3> few;
  for (int i = 0; i < 100; ++i) few.emplace_back(i % 5, 0, 0);
  CHECK_THROWS_AS(estimateSpacing(few), std::invalid_argument);
  CHECK_THROWS_AS(estimateSpacing(uniformSquare(100, 13), {.k = 0}), std::invalid_argument);
  CHECK_THROWS_AS(estimateSpacing(uniformSquare(100, 13), {.maxSamples = 0}),
                  std::invalid_argument);
}
