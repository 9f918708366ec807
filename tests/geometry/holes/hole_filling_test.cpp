// fillHoles against exact surfaces: new points on a plane (to 1e-9), on a
// sphere (within the MLS fit's own residual), covering the hole at the
// rim's density and not spilling out of it; holes it cannot fill say why
// while the others are filled.
#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pcflow/geometry/holes/hole_detection.hpp"
#include "pcflow/geometry/holes/hole_filling.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;

namespace {

struct Holed {
  std::vector<Vec3> points, normals, removed;
};

Holed cut(const SampledShape& shape, const std::vector<Vec3>& centres, double radius) {
  Holed holed;
  for (std::size_t i = 0; i < shape.positions.size(); ++i) {
    bool removed = false;
    for (const Vec3& c : centres) removed = removed || (shape.positions[i] - c).norm() < radius;
    if (removed) {
      holed.removed.push_back(shape.positions[i]);
      continue;
    }
    holed.points.push_back(shape.positions[i]);
    holed.normals.push_back(shape.normal[i]);
  }
  return holed;
}

struct Filled {
  HoleDetection found;
  HoleFilling filling;
  double spacing = 0;
};

Filled detectAndFill(const Holed& holed, double maxDiameter, HoleFillOptions options = {}) {
  Filled f;
  f.spacing = estimateSpacing(holed.points);
  const NeighborLists lists = knnAll(holed.points, {.k = 32});
  f.found = detectHoles(holed.points, holed.normals, lists, {.maxHoleDiameter = maxDiameter});
  std::vector<std::vector<Index>> rims;
  std::vector<std::uint8_t> border(holed.points.size(), 0);
  for (const DetectedHole& h : f.found.holes) {
    if (!h.border) rims.push_back(h.rim);
    else
      for (const Index i : h.rim) border[i] = 1;
  }
  if (options.ringWidth == 0) options.ringWidth = 4 * f.spacing;
  f.filling = fillHoles(holed.points, holed.normals, lists, rims, options, border);
  return f;
}

// The share of `removed` with a point of `filled` within `within`.
double coverage(const std::vector<Vec3>& removed, const std::vector<Vec3>& filled, double within) {
  if (filled.empty()) return 0;
  const KdTree tree(filled);
  std::vector<Index> idx;
  std::vector<double> d2;
  std::size_t covered = 0;
  for (const Vec3& p : removed) {
    tree.knn(p, 1, idx, d2);
    covered += d2[0] <= within * within;
  }
  return double(covered) / double(removed.size());
}

}  // namespace

TEST_CASE("fillHoles puts every new point of a plane's hole on the plane, covering it", "[holes]") {
  const SampledShape plane = sampleShape({.shape = Shape::plane, .count = 20000, .seed = 3});
  const double s = estimateSpacing(plane.positions);
  const Vec3 centre(0.3, 0.2, 0);
  const Holed holed = cut(plane, {centre}, 6 * s);
  const Filled f = detectAndFill(holed, 0.5);
  REQUIRE(f.filling.holes.size() == 1);
  const FilledHole& hole = f.filling.holes[0];
  INFO(hole.problem);
  REQUIRE(hole.problem.empty());
  REQUIRE(hole.added > 0);
  for (std::size_t k = 0; k < f.filling.points.size(); ++k) {
    CHECK(std::abs(f.filling.points[k].z()) < 1e-9);
    CHECK((f.filling.points[k] - centre).norm() < 6 * s + 0.5 * s);  // no pollution
    CHECK(std::abs(f.filling.normals[k].z()) == Approx(1));
    CHECK(f.filling.normals[k].z() > 0);  // oriented like the plane's
  }
  CHECK(coverage(holed.removed, f.filling.points, 1.5 * f.spacing) >= 0.98);
  // the density of the rim: about as many new points as were removed
  CHECK(double(hole.added) == Approx(double(holed.removed.size())).epsilon(0.25));
}

TEST_CASE("fillHoles on a sphere stays on the sphere to a few thousandths of the spacing", "[holes]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 30000, .seed = 7});
  const double s = estimateSpacing(sphere.positions);
  const std::vector<Vec3> centres = {Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(-0.6, 0.8, 0)};
  const Holed holed = cut(sphere, centres, 10 * s);
  const Filled f = detectAndFill(holed, std::numeric_limits<double>::infinity());
  REQUIRE(f.filling.holes.size() == 3);
  for (const FilledHole& hole : f.filling.holes) {
    INFO(hole.problem);
    CHECK(hole.problem.empty());
    // the fits' own residuals: a bi-quadratic misses a sphere by rho^4 / (8 R^3)
    CHECK(hole.maxResidual < 1e-4 * f.spacing);
  }
  // The hole's centre is 10 spacings from the rim: a plane through the rim
  // would miss the sphere by (10 s)^2 / 2R = 50 s^2, a full spacing here;
  // the fits, advancing from the rim, stay within 0.003 s (measured 0.0029 s).
  for (std::size_t k = 0; k < f.filling.points.size(); ++k) {
    CHECK(std::abs(f.filling.points[k].norm() - 1) < 0.005 * f.spacing);
    CHECK(f.filling.normals[k].dot(f.filling.points[k]) > 0.99);
  }
  CHECK(coverage(holed.removed, f.filling.points, 1.5 * f.spacing) >= 0.98);
}

TEST_CASE("fillHoles is the same at any thread count", "[holes]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 20000, .seed = 2});
  const double s = estimateSpacing(sphere.positions);
  const Holed holed = cut(sphere, {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1)}, 5 * s);
  const Filled many = detectAndFill(holed, 1);
  Filled one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = detectAndFill(holed, 1);
  }
  REQUIRE(one.filling.points.size() == many.filling.points.size());
  CHECK(std::equal(one.filling.points.begin(), one.filling.points.end(), many.filling.points.begin()));
}

TEST_CASE("fillHoles says why a hole is not filled and fills the others", "[holes]") {
  const SampledShape plane = sampleShape({.shape = Shape::plane, .count = 20000, .seed = 3});
  const double s = estimateSpacing(plane.positions);
  // one hole in the middle; one 7 spacings from the square's edge, whose
  // ring, 8 spacings wide, reaches it
  const Holed holed = cut(plane, {Vec3(0, 0, 0), Vec3(1 - 12 * s, 0, 0)}, 5 * s);
  const Filled f = detectAndFill(holed, 0.5, {.ringWidth = 8 * s});
  REQUIRE(f.filling.holes.size() == 2);
  std::size_t filled = 0, refused = 0;
  for (const FilledHole& hole : f.filling.holes) {
    if (hole.problem.empty()) {
      ++filled;
      CHECK(hole.added > 0);
    } else {
      ++refused;
      CHECK_THAT(hole.problem, Catch::Contains("border"));
      CHECK(hole.added == 0);
    }
  }
  CHECK(filled == 1);
  CHECK(refused == 1);

  SECTION("too few rim points") {
    const std::vector<std::vector<Index>> rims = {{0, 1, 2}};
    const NeighborLists lists = knnAll(holed.points, {.k = 32});
    const HoleFilling none = fillHoles(holed.points, holed.normals, lists, rims, {.ringWidth = 4 * s});
    CHECK_THAT(none.holes[0].problem, Catch::Contains("3 points") && Catch::Contains("at least 6"));
    CHECK(none.points.empty());
  }
}

TEST_CASE("fillHoles refuses a ring that wraps around a torus's tube", "[holes]") {
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = 40000, .seed = 4, .minorRadius = 0.2});
  const Holed holed = cut(torus, {Vec3(1.2, 0, 0)}, 0.22);
  // the ring, 30 spacings wide, goes round the tube and meets itself on the inner side
  const Filled f = detectAndFill(holed, std::numeric_limits<double>::infinity(), {.ringWidth = 0.45});
  REQUIRE(f.filling.holes.size() == 1);
  CHECK_THAT(f.filling.holes[0].problem, Catch::Contains("not a disc"));
  CHECK(f.filling.points.empty());
}
