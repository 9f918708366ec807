// Mesh sampling against analytic truth: a meshed cube (samples on its faces,
// exact normals, the distance to its 12 edges), a flat grid (no sharp edges,
// however its faces are oriented), uniform density by area across and
// within triangles, determinism, and bad meshes.
#include <catch2/catch.hpp>

#include <tbb/task_arena.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "pcflow/geometry/sampling/mesh_sampling.hpp"
#include "support/meshes.hpp"

using pcflow::Index;
using pcflow::Vec3;
using pcflow::test::cubeMesh;
using pcflow::test::gridMesh;
using Triangles = std::vector<std::array<Index, 3>>;

namespace {

// Pearson's statistic of observed counts against expected ones.
double chiSquare(const std::vector<double>& observed, const std::vector<double>& expected) {
  double sum = 0;
  for (std::size_t k = 0; k < observed.size(); ++k) sum += std::pow(observed[k] - expected[k], 2) / expected[k];
  return sum;
}

}  // namespace

TEST_CASE("a meshed cube: samples on its faces, exact normals, the distance to its edges", "[mesh-sampling]") {
  const double h = 1.5;
  const auto cube = cubeMesh(h);
  REQUIRE(pcflow::findSharpEdges(cube.vertices, cube.triangles).size() == 12);  // the face diagonals are flat
  const auto samples = pcflow::sampleMesh(cube.vertices, cube.triangles, {.count = 20000, .seed = 3});
  REQUIRE(samples.positions.size() == 20000);
  CHECK(samples.sharpEdgeCount == 12);
  double worstOffFace = 0, worstEdge = 0;
  bool normalsExact = true;
  std::array<int, 6> perFace{};
  for (std::size_t i = 0; i < samples.positions.size(); ++i) {
    const Vec3& p = samples.positions[i];
    int axis = 0;
    p.cwiseAbs().maxCoeff(&axis);
    const double sign = p[axis] > 0 ? 1.0 : -1.0;
    ++perFace[2 * axis + (sign > 0)];
    worstOffFace = std::max({worstOffFace, std::abs(std::abs(p[axis]) - h), p.cwiseAbs().maxCoeff() - h});
    normalsExact = normalsExact && samples.normal[i] == sign * Vec3::Unit(axis);
    // On face `axis` the nearest of the 12 edges is one of its own four:
    // min(h - |u|, h - |v|) over the two in-face coordinates.
    const double analytic = std::min(h - std::abs(p[(axis + 1) % 3]), h - std::abs(p[(axis + 2) % 3]));
    worstEdge = std::max(worstEdge, std::abs(samples.edgeDistance[i] - analytic));
  }
  CHECK(worstOffFace < 1e-15);
  CHECK(normalsExact);
  CHECK(worstEdge < 1e-15);
  // equal faces, equal shares: each face's count within 4 binomial SDs of 20000/6
  const double mean = 20000.0 / 6, sd = std::sqrt(20000 * (1.0 / 6) * (5.0 / 6));
  for (const int count : perFace) CHECK(std::abs(count - mean) < 4 * sd);
}

TEST_CASE("a flat grid has no sharp edges, however its faces are oriented", "[mesh-sampling]") {
  auto grid = gridMesh(8);
  const auto samples = pcflow::sampleMesh(grid.vertices, grid.triangles, {.count = 500, .seed = 1});
  CHECK(samples.sharpEdgeCount == 0);
  for (std::size_t i = 0; i < samples.positions.size(); ++i) {
    CHECK(samples.edgeDistance[i] == std::numeric_limits<double>::infinity());
    CHECK(samples.normal[i] == Vec3::UnitZ());
    CHECK(samples.positions[i].z() == 0);
  }
  // Every other face flipped: its normal is -z, and the fold between it and
  // its neighbours is still flat (one normal is flipped before the angle).
  for (std::size_t t = 0; t < grid.triangles.size(); t += 2) std::swap(grid.triangles[t][1], grid.triangles[t][2]);
  CHECK(pcflow::findSharpEdges(grid.vertices, grid.triangles).empty());
  // With the boundary counted sharp: the distance to the square's border.
  const auto bordered = pcflow::sampleMesh(grid.vertices, grid.triangles,
                                           {.count = 500, .seed = 1, .edges = {.sharpBoundary = true}});
  CHECK(bordered.sharpEdgeCount == 4 * 8);
  double worst = 0;
  for (std::size_t i = 0; i < bordered.positions.size(); ++i) {
    const Vec3& p = bordered.positions[i];
    const double analytic = std::min({p.x(), 1 - p.x(), p.y(), 1 - p.y()});
    worst = std::max(worst, std::abs(bordered.edgeDistance[i] - analytic));
  }
  CHECK(worst < 1e-15);
}

TEST_CASE("the sharp-edge angle is the angle between the faces' normals", "[mesh-sampling]") {
  // Two triangles sharing the edge (0, 1) on the x axis, folded by `fold` degrees.
  for (const double fold : {20.0, 40.0, 150.0}) {
    INFO(fold);
    const double angle = fold * std::numbers::pi / 180;
    const std::vector<Vec3> vertices = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -std::cos(angle), std::sin(angle)}};
    const Triangles triangles = {{0, 1, 2}, {1, 0, 3}};
    CHECK(pcflow::findSharpEdges(vertices, triangles, {.sharpAngleDegrees = 30}).size() == (fold > 30 ? 1u : 0u));
    CHECK(pcflow::findSharpEdges(vertices, triangles, {.sharpAngleDegrees = fold - 1}).size() == 1);
    CHECK(pcflow::findSharpEdges(vertices, triangles, {.sharpAngleDegrees = fold + 1}).empty());
  }
  // Three faces on one edge (non-manifold) make it sharp whatever the angle.
  const std::vector<Vec3> fan = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  const auto edges = pcflow::findSharpEdges(fan, Triangles{{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}, {.sharpAngleDegrees = 179});
  REQUIRE(edges.size() == 1);
  CHECK(edges[0] == std::array<Index, 2>{0, 1});
}

TEST_CASE("mesh samples are uniform by area, across and within triangles", "[mesh-sampling]") {
  // 20 disjoint right triangles of areas (k + 1) / 2, and a zero-area one
  // between them that must get no sample.
  std::vector<Vec3> vertices;
  Triangles triangles;
  std::vector<double> area;
  for (int k = 0; k < 20; ++k) {
    const double side = std::sqrt(k + 1.0), z = 3.0 * k;
    const auto first = static_cast<Index>(vertices.size());
    vertices.insert(vertices.end(), {Vec3(0, 0, z), Vec3(side, 0, z), Vec3(0, side, z)});
    triangles.push_back({first, first + 1, first + 2});
    area.push_back(side * side / 2);
    if (k == 9) {
      triangles.push_back({first, first + 1, first + 1});
      area.push_back(0);
    }
  }
  const std::size_t count = 200000;
  const auto samples = pcflow::sampleMesh(vertices, triangles, {.count = count, .seed = 5});
  std::vector<double> observed(triangles.size()), expected(triangles.size());
  for (const Index t : samples.triangle) ++observed[t];
  double total = 0;
  for (const double a : area) total += a;
  std::vector<double> observedWithArea, expectedWithArea;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (area[t] == 0) {
      CHECK(observed[t] == 0);
      continue;
    }
    observedWithArea.push_back(observed[t]);
    expectedWithArea.push_back(count * area[t] / total);
  }
  // 19 degrees of freedom: P(chi^2 > 43.82) = 0.001.
  CHECK(chiSquare(observedWithArea, expectedWithArea) < 43.82);

  // Within the largest triangle (corners (0,0), (s,0), (0,s)): the four
  // triangles of its midpoint subdivision have equal area. The naive
  // barycentric draw (no square root) would crowd the first corner.
  const double side = std::sqrt(20.0);
  std::vector<double> quarters(4);
  for (std::size_t i = 0; i < count; ++i) {
    if (samples.triangle[i] != triangles.size() - 1) continue;
    const double u = samples.positions[i].x() / side, v = samples.positions[i].y() / side;
    quarters[u > 0.5 ? 1 : v > 0.5 ? 2 : u + v < 0.5 ? 0 : 3] += 1;
  }
  const double inLargest = quarters[0] + quarters[1] + quarters[2] + quarters[3];
  // 3 degrees of freedom: P(chi^2 > 16.27) = 0.001.
  CHECK(chiSquare(quarters, std::vector<double>(4, inLargest / 4)) < 16.27);
}

TEST_CASE("mesh sampling is deterministic: thread counts, and sample i whatever the count", "[mesh-sampling]") {
  const auto cube = cubeMesh(1);
  pcflow::SampledMesh one, two;
  tbb::task_arena(1).execute([&] { one = pcflow::sampleMesh(cube.vertices, cube.triangles, {.count = 5000, .seed = 2}); });
  tbb::task_arena(2).execute([&] { two = pcflow::sampleMesh(cube.vertices, cube.triangles, {.count = 5000, .seed = 2}); });
  CHECK(std::memcmp(one.positions.data(), two.positions.data(), 5000 * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(one.edgeDistance.data(), two.edgeDistance.data(), 5000 * sizeof(double)) == 0);
  const auto fewer = pcflow::sampleMesh(cube.vertices, cube.triangles, {.count = 100, .seed = 2});
  CHECK(std::equal(fewer.positions.begin(), fewer.positions.end(), one.positions.begin()));
  const auto otherSeed = pcflow::sampleMesh(cube.vertices, cube.triangles, {.count = 100, .seed = 3});
  CHECK(otherSeed.positions[0] != one.positions[0]);
}

TEST_CASE("mesh sampling rejects unusable meshes and angles", "[mesh-sampling]") {
  const auto cube = cubeMesh(1);
  CHECK_THROWS_WITH(pcflow::sampleMesh(cube.vertices, Triangles{{0, 1, 8}}, {}),
                    Catch::Contains("triangle 0 has corner 8, but the mesh has 8 vertices"));
  std::vector<Vec3> broken = cube.vertices;
  broken[3].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(pcflow::sampleMesh(broken, cube.triangles, {}), Catch::Contains("vertex 3 is not finite"));
  CHECK_THROWS_WITH(pcflow::sampleMesh(cube.vertices, Triangles{}, {}), Catch::Contains("no face of positive area"));
  CHECK_THROWS_WITH(pcflow::sampleMesh(cube.vertices, Triangles{{0, 1, 1}}, {}),
                    Catch::Contains("no face of positive area"));
  for (const double angle : {0.0, -5.0, 180.5, std::numeric_limits<double>::quiet_NaN()})
    CHECK_THROWS_WITH(pcflow::findSharpEdges(cube.vertices, cube.triangles, {.sharpAngleDegrees = angle}),
                      Catch::Contains("must be in (0, 180] degrees"));
}
