#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "pcflow/geometry/meshing/mesh_distance.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using pcflow::Index;
using pcflow::TriangleMeshDistance;
using pcflow::Vec3;

namespace {

Vec3 randomPoint(pcflow::Random& rng, double half) {
  return {rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-half, half)};
}

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

}  // namespace

TEST_CASE("closestPointOnTriangle is the nearest point of a dense barycentric grid", "[mesh-distance]") {
  pcflow::Random rng(4, 0);
  constexpr int steps = 300;
  double worstBelow = 0, worstGap = 0, worstOutside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 a = randomPoint(rng, 1), b = randomPoint(rng, 1), c = randomPoint(rng, 1);
    const Vec3 p = randomPoint(rng, 2);
    const Vec3 foot = pcflow::closestPointOnTriangle(p, a, b, c);
    const double exact = (foot - p).norm();
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) {
        const double u = static_cast<double>(i) / steps, v = static_cast<double>(j) / steps;
        brute = std::min(brute, (a + u * (b - a) + v * (c - a) - p).norm());
      }
    // The grid's nearest node to the foot is within (longest edge) / steps of
    // it, so brute <= sqrt(exact^2 + h^2) <= exact + h; and no grid point,
    // being on the triangle, is nearer than the exact foot.
    const double h = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()}) / steps;
    worstBelow = std::max(worstBelow, exact - brute);
    worstGap = std::max(worstGap, (brute - exact) / h);
    // The foot lies on the triangle: its barycentric coordinates are >= 0.
    const Vec3 normal = (b - a).cross(c - a);
    const double area = normal.squaredNorm();
    const double u = (foot - a).cross(c - a).dot(normal) / area, v = (b - a).cross(foot - a).dot(normal) / area;
    worstOutside = std::max({worstOutside, -u, -v, u + v - 1, std::abs((foot - a).dot(normal)) / std::sqrt(area)});
  }
  CHECK(worstBelow <= 1e-14);
  CHECK(worstGap <= 1.0);
  CHECK(worstOutside <= 1e-12);
}

TEST_CASE("closestPointOnTriangle: each Voronoi region, and degenerate triangles", "[mesh-distance]") {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK(pcflow::closestPointOnTriangle(Vec3(0.2, 0.3, 5), a, b, c).isApprox(Vec3(0.2, 0.3, 0)));
  CHECK(pcflow::closestPointOnTriangle(Vec3(-1, -1, 1), a, b, c) == a);
  CHECK(pcflow::closestPointOnTriangle(Vec3(3, -1, 0), a, b, c) == b);
  CHECK(pcflow::closestPointOnTriangle(Vec3(-1, 2, 0), a, b, c) == c);
  CHECK(pcflow::closestPointOnTriangle(Vec3(0.5, -2, 1), a, b, c).isApprox(Vec3(0.5, 0, 0)));
  CHECK(pcflow::closestPointOnTriangle(Vec3(-2, 0.25, 0), a, b, c).isApprox(Vec3(0, 0.25, 0)));
  CHECK(pcflow::closestPointOnTriangle(Vec3(1, 1, 0), a, b, c).isApprox(Vec3(0.5, 0.5, 0)));
  // Collinear corners: the segment from the smallest to the largest.
  const Vec3 p(0.7, 0.4, 0.1);
  CHECK((pcflow::closestPointOnTriangle(p, a, Vec3(2, 0, 0), b) - p).norm() ==
        Approx(segmentDistance(p, a, Vec3(2, 0, 0))).epsilon(1e-15));
  CHECK(pcflow::closestPointOnTriangle(p, b, b, b) == b);
}

TEST_CASE("TriangleMeshDistance finds the nearest triangle, as brute force does", "[mesh-distance]") {
  // A torus of 40 x 20 quads (1600 triangles) and a random triangle soup.
  pcflow::Random rng(8, 0);
  const pcflow::GridMesh torus = pcflow::torusGridMesh(40, 20);
  pcflow::GridMesh soup;
  for (Index t = 0; t < 300; ++t) {
    for (int k = 0; k < 3; ++k) soup.positions.push_back(randomPoint(rng, 1));
    soup.faces.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  for (const pcflow::GridMesh* mesh : {&torus, static_cast<const pcflow::GridMesh*>(&soup)}) {
    const TriangleMeshDistance distance(mesh->positions, mesh->faces);
    REQUIRE(distance.triangleCount() == mesh->faces.size());
    bool same = true;
    for (int query = 0; query < 400; ++query) {
      const Vec3 p = randomPoint(rng, query % 4 ? 1.6 : 6);
      double brute = std::numeric_limits<double>::infinity();
      Index nearest = 0;
      for (Index t = 0; t < mesh->faces.size(); ++t) {
        const auto& f = mesh->faces[t];
        const double d =
            (pcflow::closestPointOnTriangle(p, mesh->positions[f[0]], mesh->positions[f[1]], mesh->positions[f[2]]) - p)
                .squaredNorm();
        if (d < brute) {
          brute = d;
          nearest = t;
        }
      }
      const TriangleMeshDistance::Nearest found = distance.closest(p);
      same = same && found.distance == std::sqrt(brute) && found.triangle == nearest &&
             (found.point - p).norm() == found.distance;
    }
    CHECK(same);
  }
}

TEST_CASE("TriangleMeshDistance: the torus grid is within its chord error of the torus", "[mesh-distance]") {
  // A vertex-interpolating grid of the torus deviates from it by at most the
  // sagitta of its cells: r (1 - cos(π/nv)) across the tube plus
  // (R + r)(1 - cos(π/nu)) around the ring (< 0.005 for 200 x 100).
  const pcflow::GridMesh torus = pcflow::torusGridMesh(200, 100);
  const TriangleMeshDistance distance(torus.positions, torus.faces);
  const pcflow::SampledShape samples = pcflow::sampleShape({.shape = pcflow::Shape::torus, .count = 2000, .seed = 3});
  const double sagitta = 0.35 * (1 - std::cos(M_PI / 100)) + 1.35 * (1 - std::cos(M_PI / 200));
  double worst = 0;
  for (const Vec3& p : samples.positions) worst = std::max(worst, distance.closest(p).distance);
  CHECK(worst <= sagitta);
  CHECK(worst > 0.1 * sagitta);
}

TEST_CASE("TriangleMeshDistance: bad meshes, NaN points, threads", "[mesh-distance]") {
  const std::vector<Vec3> vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  CHECK_THROWS_WITH(TriangleMeshDistance(vertices, {}), Catch::Contains("no triangles"));
  CHECK_THROWS_WITH(TriangleMeshDistance(vertices, {{0, 1, 3}}), Catch::Contains("has corner 3"));
  CHECK_THROWS_WITH(TriangleMeshDistance({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, std::nan(""), 0)}, {{0, 1, 2}}),
                    Catch::Contains("vertex 2 is not finite"));
  const TriangleMeshDistance triangle(vertices, {{0, 1, 2}});
  CHECK(std::isnan(triangle.closest(Vec3(std::nan(""), 0, 0)).distance));

  const pcflow::GridMesh torus = pcflow::torusGridMesh(60, 30);
  const TriangleMeshDistance distance(torus.positions, torus.faces);
  std::vector<Vec3> points;
  pcflow::Random rng(1, 0);
  for (int i = 0; i < 5000; ++i) points.push_back(randomPoint(rng, 1.5));
  std::vector<double> one, two;
  tbb::task_arena(1).execute([&] { one = distance.distances(points); });
  tbb::task_arena(2).execute([&] { two = distance.distances(points); });
  REQUIRE(one.size() == points.size());
  CHECK(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)) == 0);
}
