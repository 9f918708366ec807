// pcaFrames (survey §4.2.1) on clouds with known normals: a unit sphere
// (normal = position) and planes.
#include <catch2/catch.hpp>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/normals/pca_frames.hpp"
#include "support/clouds.hpp"

using namespace pcflow;
using pcflow::test::fibonacciSphere;

namespace {

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double angleDegrees(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * 180 / std::numbers::pi;
}

double worstAngleToRadial(const std::vector<Vec3>& points, const PcaFrames& frames) {
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    worst = std::max(worst, angleDegrees(frames.normal[i], points[i]));
  return worst;
}

// The unit sphere's normal at a centroid (inside the ball) is its direction.
double worstAngleToCentroidRadius(const PcaFrames& frames) {
  double worst = 0;
  for (std::size_t i = 0; i < frames.size(); ++i)
    worst = std::max(worst, angleDegrees(frames.normal[i], frames.centroid[i]));
  return worst;
}

constexpr Kernel allKernels[] = {Kernel::constant, Kernel::gaussian, Kernel::biweight,
                                 Kernel::wendland, Kernel::bump};

}  // namespace

TEST_CASE("PCA normals on a Fibonacci unit sphere are radial within 0.5 degrees",
          "[plane_fit][pca_frames]") {
  // n = 20000: spacing s = sqrt(4 pi / n) = 0.025, 16-neighborhoods of radius
  // <= 0.059 (3.4 degrees of arc). On a sphere the PCA plane of a cap is
  // orthogonal to the radius through the cap's center, so a neighborhood
  // whose centroid sits off the query tilts the normal by about that offset
  // angle: up to r/2 = 1.7 degrees if all neighbors were on one side, and on
  // the golden spiral at most 0.41 degrees (measured; the spiral is least
  // regular at the poles, where the worst normals are). The normal keeps
  // within 0.16 degrees of the centroid's own radius (measured, all kernels),
  // which the second check pins down; 0.5 degrees is then the bound.
  // Measured worst normal: 0.378 degrees.
  const std::vector<Vec3> points = fibonacciSphere(20000);
  const NeighborLists neighbors = knnAll(points, {.k = 16});
  const PcaFrames frames = pcaFrames(points, neighbors);
  REQUIRE(frames.size() == points.size());
  CHECK(std::count(frames.status.begin(), frames.status.end(), FitStatus::stable) == 20000);
  CHECK(worstAngleToRadial(points, frames) <= 0.5);
  CHECK(worstAngleToCentroidRadius(frames) <= 0.2);
  // Curvature shows in the variation: heights of a cap of radius r are
  // r^2/2 R, so lambda0 ~ r^4 and the variation is of order r^2 / 100: small
  // but not zero.
  const auto [low, high] =
      std::minmax_element(frames.surfaceVariation.begin(), frames.surfaceVariation.end());
  CHECK(*low > 0);
  CHECK(*high < 1e-3);
}

TEST_CASE("kernel-weighted PCA normals on a sphere", "[plane_fit][pca_frames]") {
  // The same argument and bound as with constant weights; radial kernels pull
  // the fit towards the query, which shrinks the centroid offset (measured
  // worst normals, k = 16: gaussian 0.17, biweight 0.14, wendland 0.11, bump
  // 0.26 degrees). With the default radius the farthest neighbor gets weight
  // 0 under every compact kernel: 15 neighbors of positive weight, stable.
  const std::vector<Vec3> points = fibonacciSphere(20000);
  const NeighborLists neighbors = knnAll(points, {.k = 16});
  for (Kernel kernel : allKernels) {
    INFO(kernelName(kernel));
    const PcaFrames frames = pcaFrames(points, neighbors, {.kernel = kernel});
    CHECK(std::count(frames.status.begin(), frames.status.end(), FitStatus::stable) == 20000);
    CHECK(worstAngleToRadial(points, frames) <= 0.5);
    CHECK(worstAngleToCentroidRadius(frames) <= 0.2);
  }
  // An explicit radius of 0.045 (about 10 of the 16 neighbors inside, pi
  // 0.045^2 / s^2): neighbors beyond it get weight 0.
  const PcaFrames frames =
      pcaFrames(points, neighbors, {.kernel = Kernel::biweight, .radius = 0.045});
  CHECK(worstAngleToRadial(points, frames) <= 0.5);
  CHECK(std::count(frames.status.begin(), frames.status.end(), FitStatus::stable) == 20000);
}

TEST_CASE("PCA with the default radius gives the farthest neighbor weight 0",
          "[plane_fit][pca_frames]") {
  // k = 6 with the point itself: under a compact kernel only 5 neighbors
  // have positive weight, an unstable fit; under the constant kernel all 6.
  const std::vector<Vec3> points = fibonacciSphere(2000);
  const NeighborLists neighbors = knnAll(points, {.k = 6});
  const PcaFrames constant = pcaFrames(points, neighbors);
  const PcaFrames biweight = pcaFrames(points, neighbors, {.kernel = Kernel::biweight});
  CHECK(std::count(constant.status.begin(), constant.status.end(), FitStatus::stable) == 2000);
  CHECK(std::count(biweight.status.begin(), biweight.status.end(), FitStatus::unstable) == 2000);
}

TEST_CASE("PCA on the plane z = 0 gives (0, 0, 1) everywhere", "[plane_fit][pca_frames]") {
  std::mt19937_64 rng(1);
  std::vector<Vec3> points(5000);
  for (Vec3& p : points) p = Vec3(uniform(rng), uniform(rng), 0);
  const PcaFrames frames = pcaFrames(points, knnAll(points, {.k = 12}));
  for (std::size_t i = 0; i < points.size(); ++i) {
    REQUIRE(frames.status[i] == FitStatus::stable);
    REQUIRE(std::abs(frames.normal[i].z()) == Approx(1.0).epsilon(1e-15));
    REQUIRE(frames.surfaceVariation[i] <= 1e-15);
  }
}

TEST_CASE("PCA of a plane translated by (1e6, -2e6, 3e6) matches the plane at the origin",
          "[plane_fit][pca_frames]") {
  // z = 0.3 x - 0.2 y over [0, 100]^2, 10000 points: spacing 1, 16-neighborhoods
  // of radius ~2.3. The translation rounds coordinates by <= ulp(3e6) / 2 =
  // 2.3e-10, tilting a normal by ~1e-10 rad = 6e-9 degrees. The neighbor lists
  // are those of the cloud at the origin for both, so only the fit is compared.
  std::mt19937_64 rng(2);
  std::vector<Vec3> points(10000);
  for (Vec3& p : points) {
    const double x = 100 * uniform(rng), y = 100 * uniform(rng);
    p = Vec3(x, y, 0.3 * x - 0.2 * y);
  }
  const Vec3 offset(1e6, -2e6, 3e6);
  std::vector<Vec3> moved;
  for (const Vec3& p : points) moved.push_back(p + offset);
  const NeighborLists neighbors = knnAll(points, {.k = 16});
  const PcaFrames atOrigin = pcaFrames(points, neighbors);
  const PcaFrames far = pcaFrames(moved, neighbors);
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    REQUIRE(far.status[i] == FitStatus::stable);
    worst = std::max(worst, angleDegrees(atOrigin.normal[i], far.normal[i]));
  }
  CHECK(worst <= 1e-6);
  CHECK(angleDegrees(far.normal[0], Vec3(0.3, -0.2, -1)) <= 1e-6);
}

TEST_CASE("PCA frames are undefined, never NaN, on degenerate neighborhoods",
          "[plane_fit][pca_frames]") {
  // A line of points, and a cluster of identical points.
  std::vector<Vec3> points;
  for (int i = 0; i < 30; ++i) points.emplace_back(0.1 * i, 0.2 * i, -0.05 * i);
  for (int i = 0; i < 10; ++i) points.emplace_back(50, 50, 50);
  const PcaFrames frames = pcaFrames(points, knnAll(points, {.k = 8}));
  for (std::size_t i = 0; i < points.size(); ++i) {
    REQUIRE(frames.status[i] == FitStatus::undefined);
    REQUIRE(frames.normal[i] == Vec3::Zero());
    REQUIRE(frames.tangent[i].allFinite());
    REQUIRE(frames.eigenvalues[i].allFinite());
    REQUIRE(std::isfinite(frames.surfaceVariation[i]));
  }
}

TEST_CASE("PCA frames are identical at 1 and 2 threads", "[plane_fit][pca_frames]") {
  const std::vector<Vec3> points = fibonacciSphere(30000);
  const NeighborLists neighbors = knnAll(points, {.k = 16});
  PcaFrames one, two;
  const PcaFrameOptions options{.kernel = Kernel::wendland};
  tbb::task_arena(1).execute([&] { one = pcaFrames(points, neighbors, options); });
  tbb::task_arena(2).execute([&] { two = pcaFrames(points, neighbors, options); });
  CHECK(one.normal == two.normal);
  CHECK(one.tangent == two.tangent);
  CHECK(one.centroid == two.centroid);
  CHECK(one.eigenvalues == two.eigenvalues);
  CHECK(one.surfaceVariation == two.surfaceVariation);
  CHECK(one.status == two.status);
}

TEST_CASE("pcaFrames rejects lists that do not fit the cloud and bad radii",
          "[plane_fit][pca_frames]") {
  const std::vector<Vec3> points = fibonacciSphere(100);
  const NeighborLists neighbors = knnAll(points, {.k = 8});
  const std::vector<Vec3> fewer(points.begin(), points.begin() + 50);
  CHECK_THROWS_AS(pcaFrames(fewer, neighbors), std::invalid_argument);
  NeighborLists broken = neighbors;
  broken.indices[17] = 100;
  CHECK_THROWS_AS(pcaFrames(points, broken), std::invalid_argument);
  CHECK_THROWS_AS(pcaFrames(points, neighbors, {.radius = -1}), std::invalid_argument);
  CHECK_THROWS_AS(pcaFrames(points, neighbors, {.radius = std::nan("")}), std::invalid_argument);
  std::atomic<std::size_t> done{0};
  pcaFrames(points, neighbors, {}, [&](std::size_t items) { done += items; });
  CHECK(done == 100);
}
