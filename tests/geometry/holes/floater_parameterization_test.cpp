// floaterParameterize and orderBoundaryLoop against analytic truth: a planar
// disc (into the unit disc, no flips; linear precision of shape-preserving
// and harmonic weights), the Tutte embedding of a grid solved densely here, a
// spherical cap (no flips, stretch near 1), LSCM on a plane (a similarity),
// and the errors bad input gets.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstring>
#include <numbers>
#include <tbb/global_control.h>

#include "pcflow/geometry/holes/floater_parameterization.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGoldenAngle = kPi * (3 - 2.2360679774997896964);

// A patch with its truth: `plane` holds each point's own planar coordinates
// (planar patches) and the boundary loop comes first, in order.
struct Patch {
  std::vector<Vec3> points;
  std::vector<Eigen::Vector2d> plane;
  std::vector<Index> loop;
};

// The unit disc in the tilted plane through `origin` spanned by e1, e2:
// `rim` points equally spaced on the unit circle, counterclockwise from
// (1, 0), then `inside` sunflower points within radius 0.9 (spacing about
// sqrt(0.81 π / inside), 0.13 for 150: the rim's 2π/48).
Patch planarDisc(std::size_t rim, std::size_t inside) {
  const Vec3 origin(3, -2, 5);
  const Vec3 e1 = Vec3(1, 2, 2).normalized();
  const Vec3 e2 = e1.cross(Vec3(0, 0, 1)).normalized();
  Patch patch;
  auto add = [&](double x, double y) {
    patch.plane.emplace_back(x, y);
    patch.points.push_back(origin + x * e1 + y * e2);
  };
  for (std::size_t k = 0; k < rim; ++k) {
    const double angle = 2 * kPi * double(k) / double(rim);
    add(std::cos(angle), std::sin(angle));
    patch.loop.push_back(Index(k));
  }
  for (std::size_t i = 0; i < inside; ++i) {
    const double r = 0.9 * std::sqrt((double(i) + 0.5) / double(inside)), angle = double(i) * kGoldenAngle;
    add(r * std::cos(angle), r * std::sin(angle));
  }
  return patch;
}

// The cap of the unit sphere within polar angle `capAngle` of +z: `rim`
// points on its border circle, then `inside` equal-area sunflower points
// within 0.92 capAngle.
Patch sphericalCap(double capAngle, std::size_t rim, std::size_t inside) {
  Patch patch;
  auto add = [&](double polar, double azimuth) {
    patch.points.emplace_back(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
  };
  for (std::size_t k = 0; k < rim; ++k) {
    add(capAngle, 2 * kPi * double(k) / double(rim));
    patch.loop.push_back(Index(k));
  }
  const double innerHeight = 1 - std::cos(0.92 * capAngle);
  for (std::size_t i = 0; i < inside; ++i)
    add(std::acos(1 - innerHeight * (double(i) + 0.5) / double(inside)), double(i) * kGoldenAngle);
  return patch;
}

double maxDistance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

// The largest distance between uv and the best similarity image of `plane`
// (uv ≈ a z + b or a conj(z) + b in complex numbers, least squares).
double similarityResidual(const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& uv) {
  double best = std::numeric_limits<double>::infinity();
  for (bool reflect : {false, true}) {
    const Eigen::Index n = Eigen::Index(plane.size());
    Eigen::MatrixXcd design(n, 2);
    Eigen::VectorXcd target(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::complex<double> z(plane[i].x(), reflect ? -plane[i].y() : plane[i].y());
      design(i, 0) = z;
      design(i, 1) = 1;
      target(i) = std::complex<double>(uv[i].x(), uv[i].y());
    }
    const Eigen::VectorXcd fit = design.colPivHouseholderQr().solve(target);
    best = std::min(best, (design * fit - target).cwiseAbs().maxCoeff());
  }
  return best;
}

NeighborLists listsOf(const std::vector<std::vector<Index>>& lists) {
  NeighborLists out;
  out.offsets.push_back(0);
  for (const auto& list : lists) {
    out.indices.insert(out.indices.end(), list.begin(), list.end());
    out.offsets.push_back(out.indices.size());
  }
  return out;
}

}  // namespace

TEST_CASE("floaterParameterize: a planar disc goes into the unit disc with no flips, every weights kind",
          "[floater]") {
  const Patch patch = planarDisc(48, 150);
  const NeighborLists neighbors = knnAll(patch.points, {.k = 12});
  for (FloaterWeights weights : {FloaterWeights::uniform, FloaterWeights::inverseDistance,
                                 FloaterWeights::shapePreserving, FloaterWeights::harmonic}) {
    INFO("weights " << int(weights));
    const FloaterParameterization result = floaterParameterize(patch.points, neighbors, patch.loop, {.weights = weights});
    REQUIRE(result.uv.size() == patch.points.size());
    // the boundary where the chord-length rule puts equally spaced rim points: at their own angles
    for (Index b : patch.loop) CHECK((result.uv[b] - patch.plane[b]).norm() < 1e-12);
    // a convex combination of points in the closed unit disc stays in it
    for (const auto& uv : result.uv) CHECK(uv.norm() <= 1 + 1e-12);
    CHECK(result.triangles.size() > patch.points.size());  // about 2 per point on a disc
    CHECK(result.flippedTriangles == 0);
    CHECK(result.negativeWeights == 0);  // Delaunay stars of a plane: cot α + cot β >= 0
    CHECK(result.unsurroundedPoints == 0);
    CHECK(result.stretch >= 1 - 1e-12);  // Sander et al.: the normalised L2 stretch is at least 1
  }
}

TEST_CASE("floaterParameterize: shape-preserving and harmonic weights reproduce a planar patch (linear precision)",
          "[floater]") {
  // The rim lies on the unit circle, equally spaced, so the circle boundary is
  // where the identity puts it; weights with linear precision (Floater 1997
  // §6; cotangent weights on a planar Delaunay star) then solve to the
  // patch's own coordinates, up to rounding in a system of 200 unknowns.
  const Patch patch = planarDisc(48, 150);
  const NeighborLists neighbors = knnAll(patch.points, {.k = 12});
  for (FloaterWeights weights : {FloaterWeights::shapePreserving, FloaterWeights::harmonic}) {
    INFO("weights " << int(weights));
    const FloaterParameterization result = floaterParameterize(patch.points, neighbors, patch.loop, {.weights = weights});
    CHECK(maxDistance(result.uv, patch.plane) < 1e-10);
    CHECK(result.stretch == Approx(1).margin(1e-9));
  }
  // inverse-distance weights have no linear precision: the control that the bound above can fail
  const FloaterParameterization inverse =
      floaterParameterize(patch.points, neighbors, patch.loop, {.weights = FloaterWeights::inverseDistance});
  CHECK(maxDistance(inverse.uv, patch.plane) > 1e-3);
}

TEST_CASE("floaterParameterize: uniform weights on a grid are its Tutte embedding", "[floater]") {
  // A 5 x 5 grid of unit spacing with its 4-neighbor lists (and each point
  // itself, which must be ignored); the 16 outer points are the loop,
  // counterclockwise from the corner (0, 0). Every boundary edge has length
  // 1, so the chord-length rule puts loop point k at angle 2πk/16; each
  // interior point is the mean of its 4 neighbors: a 9 x 9 linear system,
  // solved densely here.
  constexpr int side = 5;
  std::vector<Vec3> points;
  for (int row = 0; row < side; ++row)
    for (int column = 0; column < side; ++column) points.emplace_back(column, row, 0);
  auto id = [](int column, int row) { return Index(row * side + column); };
  std::vector<std::vector<Index>> lists(points.size());
  for (int row = 0; row < side; ++row)
    for (int column = 0; column < side; ++column) {
      auto& list = lists[id(column, row)];
      list.push_back(id(column, row));
      if (column > 0) list.push_back(id(column - 1, row));
      if (column < side - 1) list.push_back(id(column + 1, row));
      if (row > 0) list.push_back(id(column, row - 1));
      if (row < side - 1) list.push_back(id(column, row + 1));
    }
  std::vector<Index> loop;
  for (int c = 0; c < side - 1; ++c) loop.push_back(id(c, 0));
  for (int r = 0; r < side - 1; ++r) loop.push_back(id(side - 1, r));
  for (int c = side - 1; c > 0; --c) loop.push_back(id(c, side - 1));
  for (int r = side - 1; r > 0; --r) loop.push_back(id(0, r));
  REQUIRE(loop.size() == 16);

  std::vector<Eigen::Vector2d> expected(points.size(), Eigen::Vector2d::Zero());
  std::vector<bool> onLoop(points.size(), false);
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const double angle = 2 * kPi * double(k) / double(loop.size());
    expected[loop[k]] = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    onLoop[loop[k]] = true;
  }
  std::vector<int> unknown(points.size(), -1);
  int unknowns = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!onLoop[i]) unknown[i] = unknowns++;
  Eigen::MatrixXd laplacian = Eigen::MatrixXd::Zero(unknowns, unknowns);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (onLoop[i]) continue;
    laplacian(unknown[i], unknown[i]) = 4;
    for (Index j : lists[i]) {
      if (j == i) continue;
      if (onLoop[j])
        rhs.row(unknown[i]) += expected[j].transpose();
      else
        laplacian(unknown[i], unknown[j]) = -1;
    }
  }
  const Eigen::MatrixXd solution = laplacian.fullPivLu().solve(rhs);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!onLoop[i]) expected[i] = solution.row(unknown[i]).transpose();

  const FloaterParameterization result =
      floaterParameterize(points, listsOf(lists), loop, {.weights = FloaterWeights::uniform});
  CHECK(maxDistance(result.uv, expected) < 1e-13);
  // the centre point is the mean of four points symmetric about 0
  CHECK(result.uv[id(2, 2)].norm() < 1e-14);
}

TEST_CASE("floaterParameterize: a spherical cap maps with no flips and a stretch near 1", "[floater]") {
  // A 30° cap: a smooth disc map of it cannot be an isometry (Gaussian
  // curvature 1). A conformal one (stereographic) has scale factors varying by
  // ρ = 1/cos²(15°) = 1.072 from centre to rim; its normalised L2 stretch
  // squared is (Σ σ⁻² A)(Σ σ² A) / (Σ A)², which Kantorovich's inequality
  // bounds by (1 + ρ²)² / (4ρ²): a stretch of at most (1 + ρ²) / (2ρ) = 1.0024.
  // Weights that reproduce planes (shape-preserving, harmonic) and LSCM stay
  // near-conformal on a surface this gently curved: the same bound. Uniform
  // and inverse-distance weights ignore the geometry (no linear precision):
  // their stretch is the sampling's irregularity, larger than the others'.
  const Patch cap = sphericalCap(kPi / 6, 48, 300);
  const NeighborLists neighbors = knnAll(cap.points, {.k = 12});
  const double rho = 1 / std::pow(std::cos(kPi / 12), 2), bound = (1 + rho * rho) / (2 * rho);
  double geometric = 0;
  for (FloaterWeights weights : {FloaterWeights::shapePreserving, FloaterWeights::harmonic}) {
    INFO("weights " << int(weights));
    const FloaterParameterization result = floaterParameterize(cap.points, neighbors, cap.loop, {.weights = weights});
    INFO("stretch " << result.stretch << ", triangles " << result.triangles.size());
    CHECK(result.flippedTriangles == 0);
    CHECK(result.stretch >= 1);
    CHECK(result.stretch < bound);
    geometric = std::max(geometric, result.stretch);
  }
  for (FloaterWeights weights : {FloaterWeights::uniform, FloaterWeights::inverseDistance}) {
    INFO("weights " << int(weights));
    const FloaterParameterization result = floaterParameterize(cap.points, neighbors, cap.loop, {.weights = weights});
    INFO("stretch " << result.stretch);
    CHECK(result.flippedTriangles == 0);
    CHECK(result.stretch > geometric);
  }
  const FloaterParameterization lscm =
      floaterParameterize(cap.points, neighbors, cap.loop, {.boundary = FloaterBoundary::free});
  INFO("LSCM stretch " << lscm.stretch);
  CHECK(lscm.flippedTriangles == 0);
  CHECK(lscm.stretch >= 1);
  CHECK(lscm.stretch < bound);
}

TEST_CASE("floaterParameterize: LSCM reproduces a planar patch up to a similarity", "[floater]") {
  // The identity has zero conformal energy on every triangle, so the
  // least-squares conformal map with two pins is the similarity taking the
  // pins where they go: (0, 0) and (d, 0).
  const Patch patch = planarDisc(48, 150);
  const NeighborLists neighbors = knnAll(patch.points, {.k = 12});
  const FloaterParameterization result =
      floaterParameterize(patch.points, neighbors, patch.loop, {.boundary = FloaterBoundary::free});
  CHECK(similarityResidual(patch.plane, result.uv) < 1e-10);
  CHECK(result.uv[patch.loop[0]].norm() == 0);
  // the loop point farthest from the first is the opposite one, at distance 2
  CHECK((result.uv[patch.loop[24]] - Eigen::Vector2d(2, 0)).norm() < 1e-12);
  CHECK(result.flippedTriangles == 0);
  CHECK(result.stretch == Approx(1).margin(1e-9));
}

TEST_CASE("floaterParameterize: the same bytes at any thread count", "[floater]") {
  const Patch cap = sphericalCap(kPi / 4, 120, 3000);
  const NeighborLists neighbors = knnAll(cap.points, {.k = 16});
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    return floaterParameterize(cap.points, neighbors, cap.loop, {.weights = FloaterWeights::harmonic});
  };
  const FloaterParameterization one = run(1), two = run(2);
  REQUIRE(one.uv.size() == two.uv.size());
  CHECK(std::memcmp(one.uv.data(), two.uv.data(), one.uv.size() * sizeof(Eigen::Vector2d)) == 0);
  CHECK(one.triangles == two.triangles);
  CHECK(one.stretch == two.stretch);
}

TEST_CASE("floaterParameterize: bad input gets a clear message", "[floater]") {
  const Patch patch = planarDisc(24, 40);
  const NeighborLists neighbors = knnAll(patch.points, {.k = 10});
  const std::vector<Index> loop = patch.loop;

  NeighborLists shortLists = neighbors;
  shortLists.offsets.pop_back();
  CHECK_THROWS_WITH(floaterParameterize(patch.points, shortLists, loop), Contains("neighbor lists are for 63 points"));

  const std::vector<Index> twoPoints{0, 1};
  CHECK_THROWS_WITH(floaterParameterize(patch.points, neighbors, twoPoints), Contains("a loop needs at least 3"));
  const std::vector<Index> outOfRange{0, 1, 500};
  CHECK_THROWS_WITH(floaterParameterize(patch.points, neighbors, outOfRange), Contains("point 500, out of range"));
  const std::vector<Index> repeated{0, 1, 2, 1};
  CHECK_THROWS_WITH(floaterParameterize(patch.points, neighbors, repeated), Contains("point 1 is in the boundary twice"));

  std::vector<Vec3> broken = patch.points;
  broken[30].x() = std::nan("");
  CHECK_THROWS_WITH(floaterParameterize(broken, neighbors, loop), Contains("point 30 has a non-finite coordinate"));

  // interior point 40 with itself, a duplicate and one other: 1 usable neighbor
  std::vector<std::vector<Index>> lists(patch.points.size());
  for (std::size_t i = 0; i < lists.size(); ++i) {
    const auto own = neighbors.of(i);
    lists[i].assign(own.begin(), own.end());
  }
  lists[40] = {40, 41, 41};
  CHECK_THROWS_WITH(floaterParameterize(patch.points, listsOf(lists), loop),
                    Contains("interior point 40 has 1 usable neighbors") && Contains("use a larger k"));

  // interior points 30 and 31 that only see each other and one more point of theirs: cut off
  std::vector<Vec3> island = patch.points;
  island.push_back(island[30] + Vec3(0.01, 0, 0));
  island.push_back(island[30] + Vec3(0, 0.01, 0));
  lists.assign(island.size(), {});
  for (std::size_t i = 0; i < patch.points.size(); ++i) {
    const auto own = neighbors.of(i);
    lists[i].assign(own.begin(), own.end());
  }
  const Index a = Index(patch.points.size()), b = a + 1;
  lists[a] = {b, 30, 31};
  lists[b] = {a, 30, 31};
  lists[30] = {a, b, 31};
  lists[31] = {a, b, 30};
  CHECK_THROWS_WITH(floaterParameterize(island, listsOf(lists), loop, {.weights = FloaterWeights::uniform}),
                    Contains("point 30 and 3 others are not connected to the boundary loop"));
}

TEST_CASE("orderBoundaryLoop: a shuffled rim comes back in order around it", "[floater]") {
  const Patch patch = planarDisc(24, 40);
  std::vector<Index> shuffled;
  for (Index k = 0; k < 24; ++k) shuffled.push_back(Index((k * 7) % 24));  // 7 is prime to 24
  const std::vector<Index> loop = orderBoundaryLoop(patch.points, shuffled);
  REQUIRE(loop.size() == 24);
  // a cyclic shift of 0..23, one way round or the other
  const int step = int(loop[1]) - int(loop[0]);
  REQUIRE((step == 1 || step == -23 || step == -1 || step == 23));
  const int direction = (step == 1 || step == -23) ? 1 : -1;
  for (std::size_t k = 1; k < loop.size(); ++k) CHECK((int(loop[k]) - int(loop[k - 1]) - direction + 24) % 24 == 0);
  const std::vector<Index> two{0, 1};
  CHECK_THROWS_WITH(orderBoundaryLoop(patch.points, two), Contains("a loop needs at least 3"));
}
