// Ground truth for every query is brute force: all n squared distances,
// computed as dx*dx + dy*dy + dz*dz like the tree does, sorted by
// (squared distance, index). Comparisons are exact (==), not toleranced: the
// tree must return the same indices in the same order and the same doubles.
// Integer grids make most distances exact ties, with indices shuffled so that
// the index order says nothing about positions; a result set that breaks
// ties by arrival order, or that lets nanoflann's `dist < worst` test reject
// an equal candidate with a smaller index, fails these.
#include <catch2/catch.hpp>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"

using namespace pcflow;

namespace {

double sqDist(const Vec3& a, const Vec3& b) {
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// Uniform in [0, 1) from the top 53 bits: the same numbers on every platform.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::vector<Vec3> randomCube(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> points(n);
  for (Vec3& p : points) p = Vec3(uniform(rng), uniform(rng), uniform(rng));
  return points;
}

// nx * ny * nz integer points, `copies` times each, in a random order.
std::vector<Vec3> shuffledGrid(int nx, int ny, int nz, int copies, std::uint64_t seed) {
  std::vector<Vec3> points;
  for (int c = 0; c < copies; ++c)
    for (int x = 0; x < nx; ++x)
      for (int y = 0; y < ny; ++y)
        for (int z = 0; z < nz; ++z) points.emplace_back(x, y, z);
  std::mt19937_64 rng(seed);
  std::shuffle(points.begin(), points.end(), rng);
  return points;
}

using Hits = std::vector<std::pair<double, Index>>;

// Every point with its squared distance to `query`, sorted by (distance, index).
Hits bruteForce(const std::vector<Vec3>& points, const Vec3& query, Index excluded) {
  Hits hits;
  for (std::size_t j = 0; j < points.size(); ++j)
    if (j != excluded) hits.emplace_back(sqDist(points[j], query), static_cast<Index>(j));
  std::sort(hits.begin(), hits.end());
  return hits;
}

// A single query's results (KdTree::knn, radius): indices with their squared distances.
Hits asHits(std::span<const Index> indices, std::span<const double> sqDists) {
  Hits hits;
  for (std::size_t j = 0; j < indices.size(); ++j) hits.emplace_back(sqDists[j], indices[j]);
  return hits;
}

// Point i's list with the squared distances the lists no longer store,
// recomputed as the search computed them.
Hits asHits(const std::vector<Vec3>& points, const NeighborLists& lists, std::size_t i) {
  Hits hits;
  for (Index j : lists.of(i)) hits.emplace_back(sqDist(points[j], points[i]), j);
  return hits;
}

void requireKnnMatchesBruteForce(const std::vector<Vec3>& points, std::size_t k, bool includeSelf) {
  const NeighborLists lists = knnAll(points, {.k = k, .includeSelf = includeSelf});
  REQUIRE(lists.size() == points.size());
  REQUIRE(lists.offsets.back() == points.size() * k);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Hits expected = bruteForce(points, points[i], includeSelf ? KdTree::noIndex : Index(i));
    expected.resize(k);
    if (asHits(points, lists, i) != expected) ++mismatches;
  }
  CHECK(mismatches == 0);
}

void requireRadiusMatchesBruteForce(const std::vector<Vec3>& points, double radius,
                                    std::size_t maxNeighbors, bool includeSelf) {
  const NeighborLists lists = radiusAll(points, radius, maxNeighbors, includeSelf);
  REQUIRE(lists.size() == points.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Hits all = bruteForce(points, points[i], includeSelf ? KdTree::noIndex : Index(i));
    Hits expected;
    for (const auto& hit : all)
      if (hit.first <= radius * radius) expected.push_back(hit);
    if (maxNeighbors != 0 && expected.size() > maxNeighbors) expected.resize(maxNeighbors);
    if (asHits(points, lists, i) != expected) ++mismatches;
  }
  CHECK(mismatches == 0);
}

bool sameLists(const NeighborLists& a, const NeighborLists& b) {
  return a.offsets == b.offsets && a.indices == b.indices;
}

}  // namespace

TEST_CASE("knnAll equals brute force on random clouds", "[knn]") {
  const std::vector<Vec3> points = randomCube(1500, 1);
  for (std::size_t k : {1, 2, 8, 16, 33}) {
    for (bool includeSelf : {true, false}) {
      INFO("k = " << k << ", includeSelf = " << includeSelf);
      requireKnnMatchesBruteForce(points, k, includeSelf);
    }
  }
}

TEST_CASE("knnAll equals brute force on integer grids with massive ties", "[knn]") {
  // On Z^3 an interior point has 6 neighbors at distance 1, 12 at sqrt(2),
  // 8 at sqrt(3), 6 at 2: every k below cuts through a shell of equal
  // distances, so the k-th place is decided by the index alone.
  SECTION("3D grid") {
    const std::vector<Vec3> points = shuffledGrid(11, 10, 9, 1, 2);
    for (std::size_t k : {1, 3, 7, 12, 19, 26, 30}) {
      for (bool includeSelf : {true, false}) {
        INFO("k = " << k << ", includeSelf = " << includeSelf);
        requireKnnMatchesBruteForce(points, k, includeSelf);
      }
    }
  }
  SECTION("planar grid (one flat dimension)") {
    const std::vector<Vec3> points = shuffledGrid(40, 35, 1, 1, 3);
    for (std::size_t k : {4, 5, 9, 13}) requireKnnMatchesBruteForce(points, k, false);
  }
  SECTION("every grid point three times: duplicates are neighbors at distance 0") {
    const std::vector<Vec3> points = shuffledGrid(8, 7, 6, 3, 4);
    for (std::size_t k : {1, 2, 3, 4, 10, 21}) {
      for (bool includeSelf : {true, false}) {
        INFO("k = " << k << ", includeSelf = " << includeSelf);
        requireKnnMatchesBruteForce(points, k, includeSelf);
      }
    }
    // Without self, the two other copies come first, at distance 0.
    const NeighborLists lists = knnAll(points, {.k = 2, .includeSelf = false});
    for (std::size_t i = 0; i < points.size(); ++i) {
      REQUIRE(asHits(points, lists, i)[0].first == 0.0);
      REQUIRE(asHits(points, lists, i)[1].first == 0.0);
      REQUIRE(lists.of(i)[0] != i);
      REQUIRE(lists.of(i)[1] != i);
    }
  }
  SECTION("all points identical") {
    const std::vector<Vec3> points(50, Vec3(0.5, -2, 7));
    requireKnnMatchesBruteForce(points, 17, true);
    requireKnnMatchesBruteForce(points, 17, false);
  }
}

TEST_CASE("knnAll with includeSelf puts the point first unless a duplicate ties", "[knn]") {
  const std::vector<Vec3> points = randomCube(500, 5);
  const NeighborLists lists = knnAll(points, {.k = 4});
  for (std::size_t i = 0; i < points.size(); ++i) {
    REQUIRE(lists.of(i)[0] == i);
    const Hits hits = asHits(points, lists, i);
    REQUIRE(hits[0].first == 0.0);
    REQUIRE(std::is_sorted(hits.begin(), hits.end()));
  }
}

TEST_CASE("knnAll and radiusAll are identical at 1 and 2 threads", "[knn]") {
  const std::vector<Vec3> cloud = randomCube(20000, 6);
  const std::vector<Vec3> grid = shuffledGrid(30, 30, 20, 2, 7);
  for (const std::vector<Vec3>* points : {&cloud, &grid}) {
    const double radius = points == &cloud ? 0.06 : 1.5;
    NeighborLists knn1, knn2, ball1, ball2;
    tbb::task_arena(1).execute([&] {
      knn1 = knnAll(*points, {.k = 16, .includeSelf = false});
      ball1 = radiusAll(*points, radius, 0, true);
    });
    tbb::task_arena(2).execute([&] {
      knn2 = knnAll(*points, {.k = 16, .includeSelf = false});
      ball2 = radiusAll(*points, radius, 0, true);
    });
    CHECK(sameLists(knn1, knn2));
    CHECK(sameLists(ball1, ball2));
  }
}

TEST_CASE("radiusAll equals brute force (closed ball, squared distance <= r^2)", "[knn]") {
  SECTION("random cloud") {
    const std::vector<Vec3> points = randomCube(1500, 8);
    for (bool includeSelf : {true, false}) {
      requireRadiusMatchesBruteForce(points, 0.12, 0, includeSelf);
      requireRadiusMatchesBruteForce(points, 0.12, 5, includeSelf);
    }
  }
  SECTION("grid: the radius falls exactly on a shell of ties") {
    const std::vector<Vec3> points = shuffledGrid(10, 9, 8, 2, 9);
    for (double radius : {0.5, 1.0, 1.5, 2.0}) {
      for (std::size_t maxNeighbors : {0, 1, 4, 9}) {
        for (bool includeSelf : {true, false}) {
          INFO("radius = " << radius << ", max = " << maxNeighbors << ", self = " << includeSelf);
          requireRadiusMatchesBruteForce(points, radius, maxNeighbors, includeSelf);
        }
      }
    }
    // A grid point has itself, its copy and the 6 x 2 axis neighbors at r = 1.
    const NeighborLists lists = radiusAll(points, 1.0);
    std::size_t interior = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3& p = points[i];
      if (p.minCoeff() > 0 && p.x() < 9 && p.y() < 8 && p.z() < 7) {
        ++interior;
        REQUIRE(lists.of(i).size() == 14);
      }
    }
    CHECK(interior == 2 * 8 * 7 * 6);
  }
}

TEST_CASE("KdTree queries from arbitrary points equal brute force", "[knn]") {
  const std::vector<Vec3> points = shuffledGrid(9, 9, 9, 2, 10);
  const KdTree tree(points);
  REQUIRE(tree.size() == points.size());
  std::mt19937_64 rng(11);
  std::vector<Index> indices;
  std::vector<double> sqDists;
  for (int q = 0; q < 300; ++q) {
    // Half-integer queries are equidistant from 8 grid points.
    const Vec3 query = q % 2 == 0 ? Vec3(0.5 * double(rng() % 20) - 1, 0.5 * double(rng() % 20) - 1,
                                         0.5 * double(rng() % 20) - 1)
                                  : Vec3(10 * uniform(rng) - 0.5, 10 * uniform(rng) - 0.5,
                                         10 * uniform(rng) - 0.5);
    const Hits all = bruteForce(points, query, KdTree::noIndex);
    const std::size_t k = 1 + rng() % 40;
    tree.knn(query, k, indices, sqDists);
    REQUIRE(asHits(indices, sqDists) == Hits(all.begin(), all.begin() + std::ptrdiff_t(k)));

    const double radius = 0.5 + 0.5 * double(rng() % 4);
    tree.radius(query, radius, indices, sqDists);
    Hits inside;
    for (const auto& hit : all)
      if (hit.first <= radius * radius) inside.push_back(hit);
    REQUIRE(asHits(indices, sqDists) == inside);

    tree.knnDistinct(query, k, indices, sqDists);
    Hits distinct;
    for (const auto& hit : all)
      if (hit.first > 0 && distinct.size() < k) distinct.push_back(hit);
    REQUIRE(asHits(indices, sqDists) == distinct);
  }
  // More neighbors than points: all of them.
  tree.knn(Vec3(4, 4, 4), points.size() + 5, indices, sqDists);
  CHECK(indices.size() == points.size());
  tree.knn(Vec3(4, 4, 4), points.size() + 5, indices, sqDists, 7);
  CHECK(indices.size() == points.size() - 1);
  CHECK(std::find(indices.begin(), indices.end(), Index(7)) == indices.end());
}

TEST_CASE("KdTree leaf sizes from 1 to 64 all give exact answers", "[knn]") {
  const std::vector<Vec3> points = shuffledGrid(7, 7, 7, 1, 12);
  std::vector<Index> indices;
  std::vector<double> sqDists;
  for (std::size_t leafSize : {1, 2, 10, 16, 32, 64, 1000}) {
    const KdTree tree(points, leafSize);
    for (std::size_t i = 0; i < points.size(); i += 7) {
      tree.knn(points[i], 20, indices, sqDists, Index(i));
      Hits expected = bruteForce(points, points[i], Index(i));
      expected.resize(20);
      REQUIRE(asHits(indices, sqDists) == expected);
    }
  }
}

TEST_CASE("KdTree on an empty cloud finds nothing", "[knn]") {
  const std::vector<Vec3> none;
  const KdTree tree(none);
  std::vector<Index> indices{1, 2};
  std::vector<double> sqDists{1, 2};
  tree.knn(Vec3::Zero(), 3, indices, sqDists);
  CHECK(indices.empty());
  CHECK(sqDists.empty());
  tree.radius(Vec3::Zero(), 1.0, indices, sqDists);
  CHECK(indices.empty());
}

TEST_CASE("knnAll rejects k >= n, k = 0 and NaN points, radius queries a bad radius", "[knn]") {
  const std::vector<Vec3> points = randomCube(16, 13);
  for (bool includeSelf : {true, false}) {
    try {
      knnAll(points, {.k = 16, .includeSelf = includeSelf});
      FAIL("k = n was accepted");
    } catch (const std::invalid_argument& error) {
      CHECK(std::string(error.what()) ==
            "k = 16 needs at least 17 points (k neighbors plus the point itself); "
            "the cloud has 16");
    }
    CHECK_THROWS_AS(knnAll(points, {.k = 40, .includeSelf = includeSelf}), std::invalid_argument);
    CHECK_THROWS_AS(knnAll(points, {.k = 0, .includeSelf = includeSelf}), std::invalid_argument);
    CHECK_NOTHROW(knnAll(points, {.k = 15, .includeSelf = includeSelf}));
  }
  CHECK_THROWS_AS(knnAll(std::vector<Vec3>{}, {.k = 1}), std::invalid_argument);
  std::vector<Vec3> withNan = points;
  withNan[3].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(knnAll(withNan, {.k = 4}), std::invalid_argument);
  CHECK_THROWS_AS(radiusAll(withNan, 0.5), std::invalid_argument);
  for (double radius : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::quiet_NaN()}) {
    CHECK_THROWS_AS(radiusAll(points, radius), std::invalid_argument);
    std::vector<Index> indices;
    std::vector<double> sqDists;
    CHECK_THROWS_AS(KdTree(points).radius(points[0], radius, indices, sqDists),
                    std::invalid_argument);
  }
}

TEST_CASE("knnAll and radiusAll report progress for every point", "[knn]") {
  const std::vector<Vec3> points = randomCube(3000, 14);
  std::atomic<std::size_t> done{0};
  const ProgressFn progress = [&](std::size_t items) { done += items; };
  knnAll(points, {.k = 8}, progress);
  CHECK(done == points.size());
  done = 0;
  radiusAll(points, 0.1, 0, true, progress);
  CHECK(done == points.size());
}
