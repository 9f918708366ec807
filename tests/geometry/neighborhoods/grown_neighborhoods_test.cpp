// grownAll against what a growing neighborhood must do: stay in its own
// sheet of a thin slab where the ball crosses, equal the ball on a connected
// grid, keep the nearest, and be the same at any thread count.
#include <catch2/catch.hpp>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>

#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"

using namespace pcflow;

namespace {

// Square grids of step 1 in the planes z = 0 and z = gap, side points a side.
std::vector<Vec3> slab(int side, double gap) {
  std::vector<Vec3> points;
  for (double z : {0.0, gap})
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j) points.emplace_back(i, j, z);
  return points;
}

std::set<Index> asSet(std::span<const Index> list) { return {list.begin(), list.end()}; }

}  // namespace

TEST_CASE("grown neighborhoods stay in their sheet of a thin slab, where the ball crosses", "[neighborhoods]") {
  // Two sheets 5 spacings apart, radius 8 spacings: the ball reaches the other
  // sheet, but no point's 8 nearest neighbors (at most 2 spacings away) do.
  const std::vector<Vec3> points = slab(30, 5);
  const NeighborLists grown = grownAll(points, {.radius = 8, .kSeed = 8});
  const NeighborLists ball = radiusAll(points, 8);
  std::size_t ballCrossing = 0;
  for (std::size_t q = 0; q < points.size(); ++q) {
    for (Index p : grown.of(q)) CHECK(points[p].z() == points[q].z());
    for (Index p : ball.of(q)) ballCrossing += points[p].z() != points[q].z() ? 1 : 0;
  }
  CHECK(ballCrossing > 0);
}

TEST_CASE("grown neighborhoods of a grid equal its balls", "[neighborhoods]") {
  // The grid points of a disk are connected by steps to 8 nearest neighbors
  // inside the disk, so growing reaches all of them.
  const std::vector<Vec3> points = slab(25, 1000);  // the second sheet is far out of reach
  const NeighborLists grown = grownAll(points, {.radius = 4.5, .kSeed = 8});
  const NeighborLists ball = radiusAll(points, 4.5);
  for (std::size_t q = 0; q < points.size(); ++q) {
    INFO(q);
    CHECK(asSet(grown.of(q)) == asSet(ball.of(q)));
    std::vector<double> sq;
    for (Index p : grown.of(q)) sq.push_back((points[p] - points[q]).squaredNorm());
    CHECK(std::is_sorted(sq.begin(), sq.end()));
  }
}

TEST_CASE("grown neighborhoods keep the nearest, leave out the query on request, at any thread count", "[neighborhoods]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<Vec3> points(3000);
  for (Vec3& p : points) p = Vec3(uniform(rng), uniform(rng), 0.01 * uniform(rng));
  const NeighborLists all = grownAll(points, {.radius = 0.08});
  const NeighborLists nearest = grownAll(points, {.radius = 0.08, .maxNeighbors = 5});
  const NeighborLists others = grownAll(points, {.radius = 0.08, .includeSelf = false});
  for (std::size_t q = 0; q < points.size(); ++q) {
    REQUIRE(all.of(q).size() >= 5);
    CHECK(all.of(q)[0] == q);
    CHECK(std::equal(nearest.of(q).begin(), nearest.of(q).end(), all.of(q).begin()));
    CHECK(others.of(q).size() == all.of(q).size() - 1);
    CHECK(asSet(others.of(q)).count(static_cast<Index>(q)) == 0);
  }
  NeighborLists single;
  tbb::task_arena(1).execute([&] { single = grownAll(points, {.radius = 0.08}); });
  CHECK(single.indices == all.indices);
  CHECK(single.offsets == all.offsets);
}

TEST_CASE("grown neighborhoods reject a bad radius and too few points", "[neighborhoods][bad_input]") {
  const std::vector<Vec3> points = slab(3, 1);  // 18 points
  CHECK_THROWS_AS(grownAll(points, {.radius = 0}), std::invalid_argument);
  CHECK_THROWS_AS(grownAll(points, {.radius = std::nan("")}), std::invalid_argument);
  CHECK_THROWS_AS(grownAll(points, {.radius = 1, .kSeed = 18}), std::invalid_argument);
  CHECK_NOTHROW(grownAll(points, {.radius = 1, .kSeed = 17}));
}

TEST_CASE("radiusForNeighbors gives balls of about that many points on a surface", "[neighborhoods][spacing]") {
  // Uniform samples of the unit sphere: the spacing estimate is 0.972 of
  // sqrt(4 pi / n) (spacing_test), so a ball of radiusForNeighbors(s, 30)
  // holds 30 * 0.972^2 = 28.3 others on average, plus the point itself.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<Vec3> points(20000);
  for (Vec3& p : points) {
    const double z = 2 * uniform(rng) - 1, phi = 2 * std::numbers::pi * uniform(rng), rho = std::sqrt(1 - z * z);
    p = Vec3(rho * std::cos(phi), rho * std::sin(phi), z);
  }
  const double radius = radiusForNeighbors(estimateSpacing(points), 30);
  const NeighborLists ball = radiusAll(points, radius);
  const double mean = static_cast<double>(ball.indices.size()) / static_cast<double>(points.size());
  CHECK(mean == Approx(29.3).epsilon(0.03));
}
