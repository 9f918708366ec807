// meanCurvatureMotion (Digne et al. Theorem 2, §3, §5) against exact ground
// truth: a sphere moves inward by r^2 / (4 R) a step and reports H = 1/R, a
// plane stays, the density weights keep a random sampling from clustering
// (Figure 1), isolated points are removed.
#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/geometry/smoothing/mean_curvature_motion.hpp"
#include "pcflow/geometry/smoothing/projection_filter.hpp"

using namespace pcflow;

namespace {

// Each point's distance to its nearest neighbor.
std::vector<double> nearestDistances(const std::vector<Vec3>& points) {
  const NeighborLists lists = knnAll(points, {.k = 1, .includeSelf = false});
  std::vector<double> distances(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) distances[i] = (points[lists.of(i)[0]] - points[i]).norm();
  return distances;
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

// Theorem 1's iterated barycentre (mean shift), the clustering control of Figure 1.
std::vector<Vec3> barycentreSteps(std::vector<Vec3> points, double radius, int steps) {
  for (int step = 0; step < steps; ++step) {
    const NeighborLists balls = radiusAll(points, radius);
    std::vector<Vec3> next(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      Vec3 sum = Vec3::Zero();
      for (Index j : balls.of(i)) sum += points[j];
      next[i] = sum / static_cast<double>(balls.of(i).size());
    }
    points = std::move(next);
  }
  return points;
}

}  // namespace

TEST_CASE("meanCurvatureMotion moves a sphere's points inward by r^2 / (4 R) and gives H = 1/R", "[mcm]") {
  const double R = 2, r = 0.3;
  SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 40000, .seed = 1});
  for (Vec3& p : sphere.positions) p *= R;
  const MeanCurvatureMotion motion = meanCurvatureMotion(sphere.positions, {.radius = r, .iterations = 1}, sphere.normal);
  REQUIRE(motion.kept.size() == sphere.positions.size());
  double inward = 0, curvature = 0;
  for (std::size_t i = 0; i < motion.kept.size(); ++i) {
    inward += R - motion.steps[1][i].norm();
    curvature += motion.meanCurvature[i];
  }
  const double n = static_cast<double>(motion.kept.size());
  // Thm 2: T_r(P) - P = -H r^2 / 4 n, H = 1/R
  CHECK(inward / n == Approx(r * r / (4 * R)).epsilon(0.05));
  CHECK(curvature / n == Approx(1 / R).epsilon(0.05));
  // without normals, the magnitude
  const MeanCurvatureMotion unsigned_ = meanCurvatureMotion(sphere.positions, {.radius = r, .iterations = 1});
  for (std::size_t i = 0; i < 100; ++i) CHECK(unsigned_.meanCurvature[i] == Approx(std::abs(motion.meanCurvature[i])).epsilon(1e-3));
}

TEST_CASE("meanCurvatureMotion leaves a randomly sampled plane where it is", "[mcm]") {
  std::vector<Vec3> plane;
  for (std::size_t i = 0; i < 5000; ++i) {
    Random random(7, i);
    plane.emplace_back(random.uniform() * 2 - 1, random.uniform() * 2 - 1, 0.25);
  }
  const MeanCurvatureMotion motion = meanCurvatureMotion(plane, {.radius = 0.1, .iterations = 4});
  REQUIRE(motion.steps.size() == 5);
  double largest = 0;
  for (std::size_t i = 0; i < plane.size(); ++i) largest = std::max(largest, (motion.steps[4][i] - plane[i]).norm());
  CHECK(largest < 1e-12);
  for (double h : motion.meanCurvature) CHECK(h < 1e-9);
}

TEST_CASE("The density weights keep a random sphere from clustering over 10 steps (Figure 1)", "[mcm]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 20000, .seed = 3});
  const double r = 0.06;
  const std::vector<double> before = nearestDistances(sphere.positions);
  const MeanCurvatureMotion motion = meanCurvatureMotion(sphere.positions, {.radius = r, .iterations = 10});
  // the sphere shrinks (MCM), so distances are compared at the same scale
  const double shrink = motion.steps.back()[0].norm() / sphere.positions[motion.kept[0]].norm();
  std::vector<double> after = nearestDistances(motion.steps.back());
  for (double& d : after) d /= shrink;
  const double tight = 0.2 * quantile(before, 0.5);
  const auto share = [&](const std::vector<double>& d) {
    return static_cast<double>(std::count_if(d.begin(), d.end(), [&](double x) { return x < tight; })) /
           static_cast<double>(d.size());
  };
  CHECK(quantile(after, 0.5) == Approx(quantile(before, 0.5)).epsilon(0.05));
  CHECK(share(after) < 1.5 * share(before) + 0.002);
  // the control: the iterated barycentre (Theorem 1) does cluster, so the measure can tell
  std::vector<Vec3> shifted = barycentreSteps(sphere.positions, r, 10);
  const double shiftShrink = shifted[0].norm() / sphere.positions[0].norm();
  std::vector<double> clustered = nearestDistances(shifted);
  for (double& d : clustered) d /= shiftShrink;
  CHECK(share(clustered) > 2 * share(before));
}

TEST_CASE("meanCurvatureMotion removes the points with fewer than 3 neighbors and counts them", "[mcm]") {
  SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 5000, .seed = 4});
  std::vector<Vec3> points = sphere.positions;
  points.insert(points.begin() + 10, Vec3(5, 5, 5));         // an outlier
  points.insert(points.begin() + 20, Vec3(-5, 0, 0));        // two close outliers: 1 neighbor each
  points.insert(points.begin() + 21, Vec3(-5, 0.001, 0));
  const MeanCurvatureMotion motion = meanCurvatureMotion(points, {.radius = 0.15, .iterations = 2});
  CHECK(motion.removed() == 3);
  CHECK(std::find(motion.kept.begin(), motion.kept.end(), Index{10}) == motion.kept.end());
  CHECK(std::find(motion.kept.begin(), motion.kept.end(), Index{21}) == motion.kept.end());
  CHECK(motion.steps[0][10] == points[11]);  // rows after a removed one shift down
  CHECK(motion.steps.size() == 3);
}

TEST_CASE("meanCurvatureMotion refuses bad options and is the same at 1 and 2 threads", "[mcm]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 8000, .seed = 5});
  CHECK_THROWS_AS(meanCurvatureMotion(sphere.positions, {.radius = 0}), std::invalid_argument);
  CHECK_THROWS_AS(meanCurvatureMotion(sphere.positions, {.radius = 0.1, .iterations = 0}), std::invalid_argument);
  CHECK_THROWS_AS(meanCurvatureMotion(sphere.positions, {.radius = 0.1}, std::vector<Vec3>(3)), std::invalid_argument);
  MeanCurvatureMotion one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = meanCurvatureMotion(sphere.positions, {.radius = 0.1, .iterations = 3});
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = meanCurvatureMotion(sphere.positions, {.radius = 0.1, .iterations = 3});
  }
  CHECK(std::memcmp(one.steps.back().data(), two.steps.back().data(), one.steps.back().size() * sizeof(Vec3)) == 0);
}

TEST_CASE("densityWeights are 1 / #B(q, r)", "[mcm]") {
  const std::vector<Vec3> points{{0, 0, 0}, {0.5, 0, 0}, {3, 0, 0}};
  const std::vector<std::size_t> sizes = ballSizes(points, 1.0);
  CHECK(sizes == std::vector<std::size_t>{2, 2, 1});
  CHECK(densityWeights(sizes) == std::vector<double>{0.5, 0.5, 1.0});
}
