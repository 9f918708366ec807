// detectHoles and detectMeshHoles against holes cut where we know them: a
// plane with round holes, the plane's own square rim as a border, a closed
// sphere with none, a mesh's boundary loops.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "pcflow/geometry/holes/hole_detection.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;

namespace {

struct Holed {
  std::vector<Vec3> points, normals;
};

// `shape` without the points within `radius` of each centre.
Holed cut(const SampledShape& shape, const std::vector<Vec3>& centres, double radius) {
  Holed holed;
  for (std::size_t i = 0; i < shape.positions.size(); ++i) {
    bool removed = false;
    for (const Vec3& c : centres) removed = removed || (shape.positions[i] - c).norm() < radius;
    if (removed) continue;
    holed.points.push_back(shape.positions[i]);
    holed.normals.push_back(shape.normal[i]);
  }
  return holed;
}

}  // namespace

TEST_CASE("detectHoles finds the round holes of a plane and calls its square rim a border", "[holes]") {
  const SampledShape plane = sampleShape({.shape = Shape::plane, .count = 20000, .seed = 3});
  const double s = estimateSpacing(plane.positions);
  const std::vector<Vec3> centres = {{0.3, 0.2, 0}, {-0.4, -0.3, 0}};
  const double radius = 6 * s;
  const Holed holed = cut(plane, centres, radius);
  const NeighborLists lists = knnAll(holed.points, {.k = 32});
  const HoleDetection found = detectHoles(holed.points, holed.normals, lists, {.maxHoleDiameter = 0.5});

  REQUIRE(found.holeCount() == 2);
  REQUIRE(found.holes.size() == 3);
  CHECK(found.holes[2].border);
  for (int h = 0; h < 2; ++h) {
    const DetectedHole& hole = found.holes[std::size_t(h)];
    // the rim: every point within 1.5 spacings of the cut, and none farther than 3
    const Vec3 c = (holed.points[hole.rim[0]] - centres[0]).norm() < 2 * radius ? centres[0] : centres[1];
    for (const Index i : hole.rim) CHECK((holed.points[i] - c).norm() < radius + 3 * s);
    std::size_t nearCut = 0, flagged = 0;
    for (std::size_t i = 0; i < holed.points.size(); ++i) {
      if ((holed.points[i] - c).norm() >= radius + 0.5 * s) continue;
      ++nearCut;
      flagged += found.holeId[i] == h;
    }
    CHECK(flagged == nearCut);
    // the rim's farthest points: on the cut, or a row further out
    CHECK(hole.diameter > 2 * radius);
    CHECK(hole.diameter < 2 * (radius + 2 * s));
  }
  // no point of the interior is on a boundary: only rims and the square's edge
  for (std::size_t i = 0; i < holed.points.size(); ++i) {
    const Vec3& p = holed.points[i];
    const bool nearEdge = std::max(std::abs(p.x()), std::abs(p.y())) > 1 - 3 * s;
    const bool nearHole = (p - centres[0]).norm() < radius + 3 * s || (p - centres[1]).norm() < radius + 3 * s;
    if (!nearEdge && !nearHole) CHECK(found.boundary[i] == 0);
  }
}

TEST_CASE("detectHoles finds nothing on a closed sphere", "[holes]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 20000, .seed = 5});
  const HoleDetection found = detectHoles(sphere.positions, sphere.normal, knnAll(sphere.positions, {.k = 32}));
  CHECK(found.holes.empty());
  CHECK(std::count(found.boundary.begin(), found.boundary.end(), 1) == 0);
}

TEST_CASE("detectMeshHoles gives a mesh's boundary loops in order", "[holes]") {
  // a 10 x 10 grid of quads without the 2 x 2 quads in its middle
  std::vector<Vec3> vertices;
  std::vector<std::array<Index, 3>> triangles;
  for (int y = 0; y <= 10; ++y)
    for (int x = 0; x <= 10; ++x) vertices.emplace_back(x, y, 0);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) {
      if (x >= 4 && x < 6 && y >= 4 && y < 6) continue;
      const Index a = Index(y * 11 + x), b = a + 1, c = a + 12, d = a + 11;
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
  const HoleDetection found = detectMeshHoles(vertices, triangles, {.maxHoleDiameter = 5});
  REQUIRE(found.holes.size() == 2);
  CHECK(!found.holes[0].border);
  CHECK(found.holes[0].rim.size() == 8);
  CHECK(found.holes[0].diameter == Approx(std::sqrt(8.0)));
  CHECK(found.holes[1].border);
  CHECK(found.holes[1].rim.size() == 40);
  for (std::size_t k = 0; k < 8; ++k)  // consecutive rim vertices are neighbors on the grid
    CHECK((vertices[found.holes[0].rim[k]] - vertices[found.holes[0].rim[(k + 1) % 8]]).norm() == Approx(1));
}

TEST_CASE("detectHoles refuses options and inputs that do not fit", "[holes]") {
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<Vec3> normals(4, Vec3::UnitZ());
  const NeighborLists lists = knnAll(points, {.k = 3});
  CHECK_THROWS_WITH(detectHoles(points, normals, lists, {.angleThreshold = 7}), Catch::Contains("angle threshold"));
  CHECK_THROWS_WITH(detectHoles(points, normals, lists, {.maxHoleDiameter = 0}), Catch::Contains("diameter"));
  CHECK_THROWS_WITH(detectHoles(points, std::vector<Vec3>(3, Vec3::UnitZ()), lists), Catch::Contains("3 normals"));
}

TEST_CASE("rimDiameter is exact on small rims and on a large round one, in linear time", "[holes]") {
  std::vector<Vec3> circle;
  std::vector<Index> rim;
  for (int k = 0; k < 100000; ++k) {  // beyond kExactDiameterPoints: the double sweeps
    const double a = 2 * std::numbers::pi * k / 100000;
    circle.emplace_back(3 * std::cos(a), 3 * std::sin(a), 1);
    rim.push_back(Index(k));
  }
  CHECK(rimDiameter(circle, rim) == Approx(6).epsilon(1e-9));
  const std::vector<Index> few = {0, 25000, 50000};
  CHECK(rimDiameter(circle, few) == Approx(6).epsilon(1e-12));  // exact: the pair 0, 50000
}
