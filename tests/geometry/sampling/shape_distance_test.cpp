#include <catch2/catch.hpp>

#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/sampling/shape_distance.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using pcflow::SampledShape;
using pcflow::SampleOptions;
using pcflow::Shape;
using pcflow::Vec3;

namespace {

const auto kAllShapes = {Shape::sphere, Shape::torus,       Shape::ellipsoid, Shape::plane, Shape::wave1,
                         Shape::wave2,  Shape::sharp,       Shape::paraboloid, Shape::saddle, Shape::hyperboloid,
                         Shape::goursat, Shape::cube,       Shape::rounded_box};

SampleOptions optionsFor(Shape shape, std::size_t count, std::uint64_t seed = 1) {
  SampleOptions options{.shape = shape, .count = count, .seed = seed};
  options.radius = 0.8;
  return options;
}

// How far a sample may move along its normal and still have itself as the
// closest point: below the reach of the (unbounded) surface, so |δ| <=
// 0.4 / κ with κ the largest |curvature| the samples show (the reach of
// these shapes is their smallest radius of curvature; the factor 0.4 covers
// a true maximum between the samples). The plane and the convex shapes
// outward have no bound; the cube and the rounded box have their own tests.
double offsetBound(const SampledShape& s) {
  double curvature = 0;
  for (std::size_t i = 0; i < s.kmin.size(); ++i)
    curvature = std::max({curvature, std::abs(s.kmin[i]), std::abs(s.kmax[i])});
  return curvature > 0 ? 0.4 / curvature : 0.5;
}

}  // namespace

TEST_CASE("a sample moved along its normal by delta is at signed distance delta", "[shape-distance]") {
  const Shape shape = GENERATE(values(kAllShapes));
  INFO("shape " << pcflow::shapeName(shape));
  const SampleOptions options = optionsFor(shape, 3000);
  const SampledShape s = pcflow::sampleShape(options);
  pcflow::Random rng(5, 0);
  const double bound = offsetBound(s);
  // The foot is computed to rounding (closed forms, or Newton run to
  // rounding): 1e-12 leaves 1000x slack over the ~1e-15 errors of the
  // positions (measured: <= 5e-16).
  double worstDistance = 0, worstFoot = 0;
  for (std::size_t i = 0; i < options.count; ++i) {
    double delta = rng.uniform(-1, 1) * bound;
    double expected = delta;
    if (shape == Shape::cube || shape == Shape::rounded_box) {
      // Outward the box is convex: any offset. Inward a face sample is as
      // far from its face as from the nearest side face, the cube's edge
      // distance (the rounded box: within ρ no other part is nearer).
      delta = rng.uniform(-0.9, 1) * (shape == Shape::cube ? 0.5 : options.roundingRadius);
      expected = shape == Shape::cube && delta < 0 ? -std::min(-delta, s.edgeDistance[i]) : delta;
    }
    const Vec3 moved = s.positions[i] + delta * s.normal[i];
    const pcflow::ShapeFoot foot = pcflow::closestPointOnShape(options, moved);
    worstDistance = std::max(worstDistance, std::abs(foot.signedDistance - expected));
    if (expected == delta) worstFoot = std::max(worstFoot, (foot.point - s.positions[i]).norm());
    REQUIRE(std::abs(pcflow::distanceToShape(options, moved) - std::abs(foot.signedDistance)) == 0);
  }
  CHECK(worstDistance < 1e-12);
  // The foot too: Newton runs until the gradient stops shrinking, so the
  // point is as sharp as the distance (measured: <= 7e-16).
  CHECK(worstFoot < 1e-12);
}

TEST_CASE("the exact distance is the minimum over a dense sampling of the surface", "[shape-distance]") {
  const Shape shape = GENERATE(values(kAllShapes));
  INFO("shape " << pcflow::shapeName(shape));
  // 200000 uniform samples of a surface of area A <= 25: the chance that a
  // disk of radius t around a foot holds none is exp(-N π t^2 / A), 1e-12 for
  // t = 0.033, so brute force exceeds the exact distance by at most
  // sqrt(d^2 + t^2) - d <= t at every query. The other side is strict: no
  // surface point can be nearer than the exact distance (the test that the
  // solve finds the global minimum, not a local one).
  const SampleOptions options = optionsFor(shape, 200000, 3);
  const SampledShape dense = pcflow::sampleShape(options);
  pcflow::Random rng(11, 0);
  double worstAbove = -1, worstGap = 0;
  for (int query = 0; query < 150; ++query) {
    // Half the queries anywhere in the box around the shape, half near it.
    Vec3 q;
    if (query % 2) {
      q = Vec3(rng.uniform(-1.6, 1.6), rng.uniform(-1.6, 1.6), rng.uniform(-1.6, 1.6));
    } else {
      const Vec3 offset(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      q = dense.positions[static_cast<std::size_t>(rng.uniform() * 200000)] + 0.3 * offset;
    }
    double brute = std::numeric_limits<double>::infinity();
    for (const Vec3& p : dense.positions) brute = std::min(brute, (p - q).squaredNorm());
    brute = std::sqrt(brute);
    const double exact = pcflow::distanceToShape(options, q);
    INFO("query " << q.transpose() << ": exact " << exact << ", brute force " << brute);
    worstAbove = std::max(worstAbove, exact - brute);
    worstGap = std::max(worstGap, brute - exact);
    const pcflow::ShapeFoot foot = pcflow::closestPointOnShape(options, q);
    CHECK(std::abs((foot.point - q).norm() - exact) <= 1e-12);
    CHECK(pcflow::distanceToShape(options, foot.point) <= 1e-12);
  }
  CHECK(worstAbove <= 1e-12);
  CHECK(worstGap <= 0.033);
}

TEST_CASE("shape distances in closed cases", "[shape-distance]") {
  const auto distance = [](SampleOptions options, const Vec3& p) { return pcflow::signedDistanceToShape(options, p); };
  // sphere radius 1: centre, outside
  CHECK(distance({.shape = Shape::sphere}, Vec3::Zero()) == -1);
  CHECK(distance({.shape = Shape::sphere}, Vec3(0, 3, 4)) == Approx(4).epsilon(1e-15));
  // torus: on the axis every ring point is at hypot(R, z)
  CHECK(distance({.shape = Shape::torus}, Vec3(0, 0, 0.5)) == Approx(std::hypot(1, 0.5) - 0.35).epsilon(1e-15));
  CHECK(distance({.shape = Shape::torus}, Vec3(1, 0, 0)) == Approx(-0.35).epsilon(1e-15));
  // ellipsoid (1, 0.6, 0.4): the centre is nearest the smallest axis; a point
  // on the largest axis inside, near the centre, projects off the axis
  CHECK(distance({.shape = Shape::ellipsoid}, Vec3::Zero()) == Approx(-0.4).epsilon(1e-15));
  CHECK(distance({.shape = Shape::ellipsoid}, Vec3(0, 0, 2)) == Approx(1.6).epsilon(1e-15));
  CHECK(distance({.shape = Shape::ellipsoid}, Vec3(3, 0, 0)) == Approx(2).epsilon(1e-15));
  // plane patch: beyond its border the nearest point is on the border
  CHECK(distance({.shape = Shape::plane}, Vec3(3, 0, 0)) == Approx(2).epsilon(1e-15));
  CHECK(distance({.shape = Shape::plane}, Vec3(0.5, 0.2, -0.3)) == Approx(-0.3).epsilon(1e-15));
  // wave1 beyond the border x = 1: d/dx |(x, f(x)) - (3, 0)|^2 = -2(3 - x) +
  // 2 f f' < 0 on the patch, so the foot is (1, 0, f(1)), f(1) = 0.2 cos 5
  CHECK(pcflow::distanceToShape({.shape = Shape::wave1}, Vec3(3, 0, 0)) ==
        Approx(std::hypot(2, 0.2 * std::cos(5.0))).epsilon(1e-14));
  // hyperboloid: the axis at the waist is a away; beyond the rim circle
  // (radius 1 at z = sqrt(1 - a^2)) the rim is nearest
  CHECK(distance({.shape = Shape::hyperboloid}, Vec3::Zero()) == Approx(-0.5).epsilon(1e-14));
  CHECK(pcflow::distanceToShape({.shape = Shape::hyperboloid}, Vec3(1, 0, 3)) ==
        Approx(3 - std::sqrt(0.75)).epsilon(1e-14));
  // goursat: on the axes the surface is at t/s with t^4 - t^2 - 1/2 = 0
  const double axisRoot = std::sqrt((1 + std::sqrt(3.0)) / 2) / 1.2720196495140694;
  CHECK(distance({.shape = Shape::goursat}, Vec3(0, 0, 2)) == Approx(2 - axisRoot).epsilon(1e-14));
  // cube and rounded box
  CHECK(distance({.shape = Shape::cube}, Vec3(2, 2, 2)) == Approx(std::sqrt(3.0)).epsilon(1e-15));
  CHECK(distance({.shape = Shape::cube}, Vec3(0.5, 0, 0.1)) == -0.5);
  CHECK(distance({.shape = Shape::cube}, Vec3(2, 0.5, 0)) == 1);
  const SampleOptions rounded{.shape = Shape::rounded_box};
  CHECK(distance(rounded, Vec3(2, 2, 2)) == Approx(std::sqrt(3.0) * 1.2 - 0.2).epsilon(1e-15));
  CHECK(distance(rounded, Vec3(0, 0, 0)) == Approx(-1).epsilon(1e-15));
  CHECK(distance(rounded, Vec3(0.9, 0.9, 0)) == Approx(0.1 * std::sqrt(2.0) - 0.2).epsilon(1e-14));
}

TEST_CASE("shape distances: NaN points, bad options, threads", "[shape-distance]") {
  CHECK(std::isnan(pcflow::distanceToShape({.shape = Shape::wave2}, Vec3(std::nan(""), 0, 0))));
  CHECK_THROWS_AS(pcflow::distanceToShape({.shape = Shape::torus, .minorRadius = 2}, Vec3::Zero()),
                  std::invalid_argument);
  CHECK_THROWS_AS(pcflow::distanceToShape({.shape = Shape::rounded_box, .roundingRadius = 1.5}, Vec3::Zero()),
                  std::invalid_argument);
  const Shape shape = GENERATE(Shape::goursat, Shape::wave2, Shape::ellipsoid);
  SampleOptions options = optionsFor(shape, 4000);
  std::vector<Vec3> points = pcflow::sampleShape(options).positions;
  pcflow::Random rng(2, 0);
  for (Vec3& p : points) p += 0.05 * Vec3(rng.normal(), rng.normal(), rng.normal());
  std::vector<double> one, two;
  tbb::task_arena(1).execute([&] { one = pcflow::distancesToShape(options, points); });
  tbb::task_arena(2).execute([&] { two = pcflow::distancesToShape(options, points); });
  REQUIRE(one.size() == points.size());
  CHECK(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)) == 0);
  CHECK(one[17] == pcflow::distanceToShape(options, points[17]));
}
