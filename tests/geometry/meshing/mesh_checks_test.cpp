// Mesh checks against meshes whose answers are known by construction: a cube
// and a torus (closed; Euler characteristic 2 and 0), a grid (a disk: one
// loop, its perimeter) and a grid with a hole, pairs and triples of triangles
// built to be inconsistent, non-manifold, duplicated, degenerate, crossing or
// not; random triangle soups against an independent edge-crossing count; bad
// input; a 2M-triangle grid.
#include "pcflow/geometry/meshing/mesh_checks.hpp"

#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "support/meshes.hpp"

using pcflow::checkMesh;
using pcflow::Index;
using pcflow::MeshChecks;
using pcflow::Vec3;
using pcflow::test::cubeMesh;
using pcflow::test::gridMesh;
using Triangles = std::vector<std::array<Index, 3>>;

namespace {

// The counts that are zero on a clean mesh, all zero.
void requireClean(const MeshChecks& checks) {
  CHECK(checks.nonManifoldEdges == 0);
  CHECK(checks.inconsistentEdges == 0);
  CHECK(checks.duplicateFaces == 0);
  CHECK(checks.degenerateFaces == 0);
  CHECK(checks.nonManifoldVertices == 0);
  CHECK(checks.selfIntersections == 0);
}

// gridMesh(n)'s vertex (i, j) and the index of its quad (i, j)'s first triangle.
Index gridVertex(int n, int i, int j) { return static_cast<Index>(j * (n + 1) + i); }
std::size_t gridQuad(int n, int i, int j) { return static_cast<std::size_t>(2 * (j * n + i)); }

// Twice the signed area of a loop's projection to z = 0 (the shoelace formula):
// positive when it runs counter-clockwise seen from +z.
double shoelace(const std::vector<Vec3>& vertices, const std::vector<Index>& loop) {
  double twiceArea = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec3 &p = vertices[loop[k]], &q = vertices[loop[(k + 1) % loop.size()]];
    twiceArea += p.x() * q.y() - q.x() * p.y();
  }
  return twiceArea;
}

// The self-intersections of two triangles given by their six corners.
std::size_t pairIntersections(const std::array<Vec3, 6>& corners, const Triangles& triangles) {
  const std::vector<Vec3> vertices(corners.begin(), corners.end());
  return checkMesh(vertices, triangles).selfIntersections;
}

// Möller–Trumbore: the closed segment pq crosses the closed triangle abc (an
// independent truth for the soups; ties have probability 0 there).
bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 direction = q - p, ab = b - a, ac = c - a;
  const Vec3 h = direction.cross(ac);
  const double det = ab.dot(h);
  if (det == 0) return false;
  const Vec3 s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return false;
  const Vec3 r = s.cross(ab);
  const double v = direction.dot(r) / det;
  if (v < 0 || u + v > 1) return false;
  const double t = ac.dot(r) / det;
  return t >= 0 && t <= 1;
}

// Generic (non-coplanar) triangles meet beyond their shared corners iff: none
// shared: an edge of one crosses the other; one shared: the edge of one
// opposite it crosses the other (an edge at the corner meets the other's
// plane only there); two: never (they meet along the edge only); three: always.
bool genericPairMeets(const std::vector<Vec3>& x, const std::array<Index, 3>& t, const std::array<Index, 3>& s) {
  int shared = 0;
  for (const Index i : t)
    for (const Index j : s) shared += i == j;
  const auto edgeCrosses = [&](const std::array<Index, 3>& edgeOf, int k, const std::array<Index, 3>& other) {
    return segmentCrossesTriangle(x[edgeOf[k]], x[edgeOf[(k + 1) % 3]], x[other[0]], x[other[1]], x[other[2]]);
  };
  const auto isShared = [](Index corner, const std::array<Index, 3>& other) {
    return corner == other[0] || corner == other[1] || corner == other[2];
  };
  if (shared == 3) return true;
  if (shared == 2) return false;
  for (int k = 0; k < 3; ++k) {
    // Edge k runs from corner k to corner k + 1; with one shared corner only
    // the edge without it counts.
    if (!isShared(t[k], s) && !isShared(t[(k + 1) % 3], s) && edgeCrosses(t, k, s)) return true;
    if (!isShared(s[k], t) && !isShared(s[(k + 1) % 3], t) && edgeCrosses(s, k, t)) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a cube is closed, oriented and manifold: Euler characteristic 2, no boundary", "[mesh_checks]") {
  const auto cube = cubeMesh(1.5);
  const MeshChecks checks = checkMesh(cube.vertices, cube.triangles);
  CHECK(checks.referencedVertices == 8);
  CHECK(checks.edges == 18);  // 12 cube edges and 6 face diagonals
  CHECK(checks.faces == 12);
  CHECK(checks.eulerCharacteristic == 2);
  CHECK(checks.boundaryEdges == 0);
  CHECK(checks.boundaryLoops == 0);
  requireClean(checks);
  CHECK(pcflow::boundaryLoops(cube.vertices, cube.triangles).empty());
}

TEST_CASE("a torus grid mesh is closed with Euler characteristic 0", "[mesh_checks]") {
  const auto torus = pcflow::torusGridMesh(24, 12);
  const MeshChecks checks = checkMesh(torus.positions, torus.faces);
  CHECK(checks.referencedVertices == 24 * 12);
  CHECK(checks.edges == 3 * 24 * 12);  // per quad: two sides and a diagonal
  CHECK(checks.faces == 2 * 24 * 12);
  CHECK(checks.eulerCharacteristic == 0);  // genus 1
  CHECK(checks.boundaryLoops == 0);
  requireClean(checks);
}

TEST_CASE("a grid is a disk: one loop around its perimeter, counter-clockwise", "[mesh_checks]") {
  const int n = 4;
  const auto grid = gridMesh(n);
  const MeshChecks checks = checkMesh(grid.vertices, grid.triangles);
  CHECK(checks.referencedVertices == (n + 1) * (n + 1));
  CHECK(checks.edges == 3 * n * n + 2 * n);
  CHECK(checks.eulerCharacteristic == 1);
  CHECK(checks.boundaryEdges == 4 * n);
  CHECK(checks.boundaryLoops == 1);
  requireClean(checks);  // the grid's fans included: coplanar neighbours that do not overlap

  const auto loops = pcflow::boundaryLoops(grid.vertices, grid.triangles);
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].closed);
  CHECK(loops[0].length == Approx(4).epsilon(1e-14));
  // The triangles run counter-clockwise seen from +z, so does the outer
  // loop; it starts at its smallest edge, 0 -> 1.
  std::vector<Index> expected;
  for (int i = 0; i < n; ++i) expected.push_back(gridVertex(n, i, 0));
  for (int j = 0; j < n; ++j) expected.push_back(gridVertex(n, n, j));
  for (int i = n; i > 0; --i) expected.push_back(gridVertex(n, i, n));
  for (int j = n; j > 0; --j) expected.push_back(gridVertex(n, 0, j));
  CHECK(loops[0].vertices == expected);
}

TEST_CASE("a grid with a missing interior quad: two loops, the perimeter and the hole, the hole clockwise",
          "[mesh_checks]") {
  const int n = 4;
  auto grid = gridMesh(n);
  const auto quad = grid.triangles.begin() + static_cast<std::ptrdiff_t>(gridQuad(n, 1, 1));
  grid.triangles.erase(quad, quad + 2);
  const MeshChecks checks = checkMesh(grid.vertices, grid.triangles);
  CHECK(checks.eulerCharacteristic == 0);        // an annulus
  CHECK(checks.edges == 3 * n * n + 2 * n - 1);  // the quad's diagonal is gone, its sides have a triangle left
  CHECK(checks.boundaryEdges == 4 * n + 4);
  CHECK(checks.boundaryLoops == 2);
  requireClean(checks);

  const auto loops = pcflow::boundaryLoops(grid.vertices, grid.triangles);
  REQUIRE(loops.size() == 2);
  CHECK(loops[0].length == Approx(4).epsilon(1e-14));
  CHECK(loops[0].vertices.size() == 4 * n);
  CHECK(shoelace(grid.vertices, loops[0].vertices) == Approx(2));  // twice the grid's area, counter-clockwise
  CHECK(loops[1].length == Approx(4.0 / n).epsilon(1e-14));
  // The hole's edges belong to the triangles around it, which run them
  // clockwise; it starts at its smallest edge, (1, 1) -> (1, 2).
  CHECK(loops[1].vertices ==
        std::vector<Index>{gridVertex(n, 1, 1), gridVertex(n, 1, 2), gridVertex(n, 2, 2), gridVertex(n, 2, 1)});
  CHECK(shoelace(grid.vertices, loops[1].vertices) == Approx(-2.0 / (n * n)));
}

TEST_CASE("two triangles that traverse their edge the same way: one inconsistent edge, two open chains",
          "[mesh_checks]") {
  const std::vector<Vec3> vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  const Triangles triangles = {{0, 1, 2}, {0, 1, 3}};  // both run 0 -> 1
  const MeshChecks checks = checkMesh(vertices, triangles);
  CHECK(checks.inconsistentEdges == 1);
  CHECK(checks.edges == 5);
  CHECK(checks.boundaryEdges == 4);
  CHECK(checks.nonManifoldEdges == 0);
  CHECK(checks.nonManifoldVertices == 0);  // they share an edge: one fan at 0 and at 1
  CHECK(checks.selfIntersections == 0);    // on both sides of the edge
  CHECK(checks.boundaryLoops == 2);

  // The boundary runs 1 -> 2 -> 0 and 1 -> 3 -> 0: both leave 1 and end at 0.
  const auto loops = pcflow::boundaryLoops(vertices, triangles);
  REQUIRE(loops.size() == 2);
  for (const auto& loop : loops) {
    CHECK_FALSE(loop.closed);
    CHECK(loop.length == Approx(1 + std::sqrt(2.0)));
  }
  CHECK(loops[0].vertices == std::vector<Index>{1, 2, 0});
  CHECK(loops[1].vertices == std::vector<Index>{1, 3, 0});
}

TEST_CASE("three triangles on one edge: a non-manifold edge, every boundary edge in exactly one loop",
          "[mesh_checks]") {
  const std::vector<Vec3> vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  const Triangles triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshChecks checks = checkMesh(vertices, triangles);
  CHECK(checks.nonManifoldEdges == 1);
  CHECK(checks.inconsistentEdges == 0);  // counted among edges of exactly two triangles only
  CHECK(checks.boundaryEdges == 6);
  CHECK(checks.nonManifoldVertices == 0);  // the three share the edge: one fan
  CHECK(checks.selfIntersections == 0);    // coplanar on opposite sides, and perpendicular
  CHECK(checks.eulerCharacteristic == 5 - 7 + 3);

  const auto loops = pcflow::boundaryLoops(vertices, triangles);
  CHECK(checks.boundaryLoops == loops.size());
  // Every boundary edge (the triangles' edges but 0-1, as they run them) once.
  std::vector<std::array<Index, 2>> walked;
  for (const auto& loop : loops) {
    const std::size_t edgeCount = loop.closed ? loop.vertices.size() : loop.vertices.size() - 1;
    for (std::size_t k = 0; k < edgeCount; ++k)
      walked.push_back({loop.vertices[k], loop.vertices[(k + 1) % loop.vertices.size()]});
  }
  std::sort(walked.begin(), walked.end());
  const std::vector<std::array<Index, 2>> boundary = {{0, 3}, {1, 2}, {1, 4}, {2, 0}, {3, 1}, {4, 0}};
  CHECK(walked == boundary);
}

TEST_CASE("a bowtie: one non-manifold vertex, two loops of three edges", "[mesh_checks]") {
  // Two counter-clockwise triangles touching at vertex 0, pointing away from
  // each other; numbered so that at 0 the edges in (from 3 and 4) and out (to
  // 1 and 2) do not pair by their other vertex's order.
  const std::vector<Vec3> vertices = {{0, 0, 0}, {1, -0.5, 0}, {-1, 0.5, 0}, {-1, -0.5, 0}, {1, 0.5, 0}};
  const Triangles triangles = {{0, 1, 4}, {0, 2, 3}};
  const MeshChecks checks = checkMesh(vertices, triangles);
  CHECK(checks.nonManifoldVertices == 1);
  CHECK(checks.boundaryEdges == 6);
  CHECK(checks.boundaryLoops == 2);
  CHECK(checks.selfIntersections == 0);  // they meet at the shared corner only
  CHECK(checks.nonManifoldEdges == 0);
  CHECK(checks.inconsistentEdges == 0);

  // At 0 each incoming edge goes on in its own fan: each triangle's boundary
  // is one loop. Equal lengths and smallest vertex: by vertex sequence.
  const auto loops = pcflow::boundaryLoops(vertices, triangles);
  REQUIRE(loops.size() == 2);
  CHECK(loops[0].vertices == std::vector<Index>{0, 1, 4});
  CHECK(loops[1].vertices == std::vector<Index>{0, 2, 3});
  for (const auto& loop : loops) {
    CHECK(loop.closed);
    CHECK(loop.length == Approx(1 + 2 * std::sqrt(1.25)));
  }
}

TEST_CASE("triangles without shared corners: crossing, apart, coplanar overlapping or nested", "[mesh_checks]") {
  const Triangles two = {{0, 1, 2}, {3, 4, 5}};
  const Vec3 a(-1, -1, 0), b(1, -1, 0), c(0, 1, 0);  // in z = 0, around the origin
  // The second holds the z axis from -1 to 1, which pierces the first at the origin.
  CHECK(pairIntersections({a, b, c, Vec3(0, 0, -1), Vec3(0, 0, 1), Vec3(3, 0, 0)}, two) == 1);
  CHECK(pairIntersections({a, b, c, Vec3(5, 0, -1), Vec3(5, 0, 1), Vec3(8, 0, 0)}, two) == 0);
  // Across the plane beside the first, from (0.5, 0.5, 0) on: their boxes overlap, they do not meet.
  CHECK(pairIntersections({a, b, c, Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), Vec3(3, 0.5, 0)}, two) == 0);
  // Coplanar: a star of David (edges cross), one inside the other (no edge crosses), apart.
  CHECK(pairIntersections({a, b, c, Vec3(0, -1.5, 0), Vec3(1, 0.5, 0), Vec3(-1, 0.5, 0)}, two) == 1);
  CHECK(pairIntersections({a, b, c, 0.5 * a, 0.5 * b, 0.5 * c}, two) == 1);
  CHECK(pairIntersections({a, b, c, a + Vec3(5, 0, 0), b + Vec3(5, 0, 0), c + Vec3(5, 0, 0)}, two) == 0);
  // Not asked for: not counted.
  const std::vector<Vec3> crossing = {a, b, c, Vec3(0, 0, -1), Vec3(0, 0, 1), Vec3(3, 0, 0)};
  CHECK(checkMesh(crossing, two, {.selfIntersections = false}).selfIntersections == 0);
}

TEST_CASE("triangles sharing one corner meet only when they overlap beyond it", "[mesh_checks]") {
  const Triangles two = {{0, 1, 2}, {0, 3, 4}};
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  // Coplanar: the angles at a overlap (the second, from (2, 0.5) to (2, 1), is inside the first), or not (a bowtie).
  CHECK(pairIntersections({a, b, c, Vec3(2, 0.5, 0), Vec3(2, 1, 0), Vec3()}, two) == 1);
  // The same pair listed the other way round: the first's angle inside the second's.
  CHECK(pairIntersections({a, b, c, Vec3(2, 0.5, 0), Vec3(2, 1, 0), Vec3()}, {{0, 3, 4}, {0, 1, 2}}) == 1);
  CHECK(pairIntersections({a, b, c, Vec3(-1, -0.5, 0), Vec3(-1, -2, 0), Vec3()}, two) == 0);
  // Across the plane: the second meets it in the segment from a to (0.5, 0.5, 0), inside the first ...
  CHECK(pairIntersections({a, b, c, Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), Vec3()}, two) == 1);
  // ... or to (-0.5, -0.5, 0), outside it; or on one side of it.
  CHECK(pairIntersections({a, b, c, Vec3(-0.5, -0.5, -1), Vec3(-0.5, -0.5, 1), Vec3()}, two) == 0);
  CHECK(pairIntersections({a, b, c, Vec3(1, 1, 1), Vec3(0, 1, 1), Vec3()}, two) == 0);
}

TEST_CASE("triangles sharing an edge meet only when folded over it", "[mesh_checks]") {
  const Triangles two = {{0, 1, 2}, {1, 0, 3}};
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK(pairIntersections({a, b, c, Vec3(0.5, -1, 0), Vec3(), Vec3()}, two) == 0);   // unfolded
  CHECK(pairIntersections({a, b, c, Vec3(0.3, 0.3, 0), Vec3(), Vec3()}, two) == 1);  // folded flat onto the first
  CHECK(pairIntersections({a, b, c, Vec3(0.5, 0.5, 1), Vec3(), Vec3()}, two) == 0);  // a dihedral angle
  // Folded to a dihedral angle of about 3e-6 radians: they meet along the edge only.
  CHECK(pairIntersections({a, b, c, Vec3(0.3, 0.3, 1e-6), Vec3(), Vec3()}, two) == 0);
}

TEST_CASE("a duplicate face: one duplicate, its three edges non-manifold, the pair a self-intersection",
          "[mesh_checks]") {
  auto cube = cubeMesh(1);
  const auto first = cube.triangles[0];
  cube.triangles.push_back({first[2], first[1], first[0]});  // the same corners, the other way round
  const MeshChecks checks = checkMesh(cube.vertices, cube.triangles);
  CHECK(checks.duplicateFaces == 1);
  CHECK(checks.nonManifoldEdges == 3);
  CHECK(checks.selfIntersections == 1);
  CHECK(checks.faces == 13);
  CHECK(checks.boundaryEdges == 0);
}

TEST_CASE("degenerate faces: a repeated corner or zero area, left out of the edges' count and self-intersections",
          "[mesh_checks]") {
  auto grid = gridMesh(2);
  grid.triangles.push_back({0, 0, 1});  // a repeated corner: no edges
  grid.triangles.push_back({0, 1, 2});  // the bottom row, collinear: zero area, on its neighbours
  const MeshChecks checks = checkMesh(grid.vertices, grid.triangles);
  CHECK(checks.degenerateFaces == 2);
  CHECK(checks.selfIntersections == 0);
  CHECK(checks.edges == 3 * 4 + 4 + 1);  // the grid's, and 0-2 of the collinear triangle
  CHECK(checks.faces == 10);
  CHECK(checks.referencedVertices == 9);
}

TEST_CASE("random triangle soups: self-intersections as an independent edge-crossing count finds them",
          "[mesh_checks]") {
  pcflow::Random rng(11, 0);
  const auto randomPoint = [&] { return Vec3(rng.uniform(), rng.uniform(), rng.uniform()); };
  for (const bool sharedCorners : {false, true}) {
    // Unshared: 300 triangles of their own corners, up to 0.3 across; shared:
    // 300 triangles on 40 random points (many share corners and edges).
    std::vector<Vec3> vertices;
    Triangles triangles;
    if (sharedCorners) {
      for (int i = 0; i < 40; ++i) vertices.push_back(randomPoint());
      while (triangles.size() < 300) {
        const auto pick = [&] { return static_cast<Index>(rng.uniform() * 40); };
        const std::array<Index, 3> t = {pick(), pick(), pick()};
        if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) triangles.push_back(t);
      }
    } else {
      for (Index t = 0; t < 300; ++t) {
        const Vec3 center = randomPoint();
        for (int k = 0; k < 3; ++k) vertices.push_back(center + 0.3 * (randomPoint() - Vec3::Constant(0.5)));
        triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
      }
    }
    std::size_t expected = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (std::size_t s = t + 1; s < triangles.size(); ++s)
        expected += genericPairMeets(vertices, triangles[t], triangles[s]);
    INFO("shared corners: " << sharedCorners << ", intersecting pairs: " << expected);
    REQUIRE(expected > 20);  // the test has something to find
    MeshChecks one, all;
    tbb::task_arena(1).execute([&] { one = checkMesh(vertices, triangles); });
    all = checkMesh(vertices, triangles);
    CHECK(all.selfIntersections == expected);
    CHECK(one.selfIntersections == all.selfIntersections);
    CHECK(one.nonManifoldEdges == all.nonManifoldEdges);
    CHECK(one.nonManifoldVertices == all.nonManifoldVertices);
    CHECK(one.boundaryLoops == all.boundaryLoops);
  }
}

TEST_CASE("bad input: a corner out of range or not finite", "[mesh_checks]") {
  auto grid = gridMesh(2);
  grid.triangles.push_back({0, 1, 9});
  CHECK_THROWS_WITH(checkMesh(grid.vertices, grid.triangles),
                    Catch::Contains("triangle 8 has corner 9, but the mesh has 9 vertices"));
  CHECK_THROWS_AS(pcflow::boundaryLoops(grid.vertices, grid.triangles), std::invalid_argument);
  grid.triangles.pop_back();
  grid.vertices[4].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(checkMesh(grid.vertices, grid.triangles), Catch::Contains("not finite"));
  CHECK_THROWS_AS(pcflow::boundaryLoops(grid.vertices, grid.triangles), std::invalid_argument);
}

TEST_CASE("an empty mesh: nothing to count", "[mesh_checks]") {
  const std::vector<Vec3> vertices = {{0, 0, 0}};
  const MeshChecks checks = checkMesh(vertices, Triangles{});
  CHECK(checks.referencedVertices == 0);
  CHECK(checks.edges == 0);
  CHECK(checks.faces == 0);
  CHECK(checks.eulerCharacteristic == 0);
  requireClean(checks);
  CHECK(pcflow::boundaryLoops(vertices, Triangles{}).empty());
}

TEST_CASE("a 1000 x 1000 grid (2M triangles) is a clean disk", "[mesh_checks]") {
  const int n = 1000;
  const auto grid = gridMesh(n);
  const MeshChecks checks = checkMesh(grid.vertices, grid.triangles);
  CHECK(checks.faces == 2 * n * n);
  CHECK(checks.edges == 3 * n * n + 2 * n);
  CHECK(checks.eulerCharacteristic == 1);
  CHECK(checks.boundaryEdges == 4 * n);
  CHECK(checks.boundaryLoops == 1);
  requireClean(checks);
  const auto loops = pcflow::boundaryLoops(grid.vertices, grid.triangles);
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].length == Approx(4).epsilon(1e-12));
}
