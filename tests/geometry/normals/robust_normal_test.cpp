// Robust normals (Mederos, Velho & de Figueiredo 2003, eqs. 3-5, 8-9,
// Lemma 2, Algorithm 4.1) against exact ground truth: planes, a cube's faces
// and edges, and the paper's own convergence claim.
#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "geometry/normals/robust_test_clouds.hpp"
#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"
#include "pcflow/geometry/normals/robust_normal.hpp"
#include "pcflow/geometry/normals/pca_frames.hpp"

using namespace pcflow;
using test::angleDegrees;

namespace {

// The neighborhood of point i of `points` under its list.
RobustNeighborhood neighborhoodOf(Positions points, const NeighborLists& lists, std::size_t i, double sigmaG,
                                  double sigmaW) {
  RobustNeighborhood hood;
  hood.init(points[i], sigmaG, sigmaW);
  for (Index j : lists.of(i)) hood.add(points[j]);
  return hood;
}

// The Riemannian gradient of n -> f(n, t) on S^2, by central differences
// along two tangent directions (the geodesics through n).
Eigen::Vector2d tangentGradient(const RobustNeighborhood& hood, const Vec3& n, double t, double step) {
  const Vec3 axis = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = (axis - axis.dot(n) * n).normalized(), v = n.cross(u);
  auto along = [&](const Vec3& direction, double angle) {
    return hood.objective(std::cos(angle) * n + std::sin(angle) * direction, t);
  };
  return {(along(u, step) - along(u, -step)) / (2 * step), (along(v, step) - along(v, -step)) / (2 * step)};
}

}  // namespace

TEST_CASE("robust normal: a clean tilted plane gives its normal to rounding", "[robust_normal]") {
  // Points exactly on a plane (up to the rounding of their coordinates,
  // 1e-16 relative at distance 10 from the origin): every height is zero, so
  // M(n) = M(0) and the normal is its null vector, exact to ~1e-15 rad.
  // Neighborhoods of radius 3 h hold about 28 points, so none is undefined.
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const auto plane = test::noisyPlane(2000, 10, 0, rotation, Vec3(3, -2, 5), 1);
  const double spacing = 20 / std::sqrt(2000.0);
  const NeighborLists lists = grownAll(plane.points, {.radius = 3 * spacing});
  const RobustNormals result = robustNormals(plane.points, lists, {.sigmaG = spacing, .sigmaW = 2 * spacing});
  for (std::size_t i = 0; i < plane.points.size(); ++i) {
    REQUIRE(result.status[i] != FitStatus::undefined);
    REQUIRE(angleDegrees(result.normal[i], plane.normal[i]) < 1e-10);
  }
}

TEST_CASE("robust normal: Lemma 2, F(n_k) decreases along the eigen-iteration", "[robust_normal]") {
  // Neighborhoods of a noisy cube, edge points included (where the
  // iteration has most to do), plus gross outliers. Lemma 2's proof bounds
  // each step: F(n_{k+1}) - F(n_k) <= (lambda_{k+1} - n_k^T M(n_k) n_k) / 2 <= 0,
  // which holds only when M is the matrix of F's own weights. Tolerance:
  // rounding, 1e-13 of the size of F and of M's trace (the eigensolver's
  // error is relative to the largest eigenvalue).
  auto cube = test::noisyCube(2500, 1, 0.01, 3);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  for (std::size_t i = 0; i < cube.points.size(); i += 37) cube.points[i] += Vec3(offset(rng), offset(rng), offset(rng));
  const double spacing = 2 / std::sqrt(2500.0), sigmaG = spacing, sigmaW = 2 * spacing;
  const NeighborLists lists = grownAll(cube.points, {.radius = 2 * sigmaW});
  std::size_t strictDecreases = 0;
  for (std::size_t i = 0; i < cube.points.size(); i += 7) {
    const RobustNeighborhood hood = neighborhoodOf(cube.points, lists, i, sigmaG, sigmaW);
    Vec3 n;
    REQUIRE(hood.eigenStep(Vec3::Zero(), n));
    double value = hood.objective(n, 0);
    const double firstValue = value;
    for (int k = 0; k < 15; ++k) {
      Vec3 next;
      if (!hood.eigenStep(n, next)) break;
      const Mat3 m = hood.weightedMoments(n);
      const double bound = 0.5 * (next.dot(m * next) - n.dot(m * n));
      const double nextValue = hood.objective(next, 0);
      const double rounding = 1e-13 * (value + m.trace());
      INFO("point " << i << " step " << k);
      CHECK(bound <= rounding);
      CHECK(nextValue - value <= bound + rounding);
      n = next;
      value = nextValue;
    }
    strictDecreases += value < firstValue * (1 - 1e-6);
  }
  // the iteration moves where it has outliers to reject: near the edges
  CHECK(strictDecreases > 100);
}

TEST_CASE("robust normal: near a cube's edges it keeps the face, where PCA averages the two", "[robust_normal]") {
  // 6 x 10000 points on the faces of [-1, 1]^3, spacing h = 0.02, noise
  // 0.05 h along the normal, sigma_g = h / 4, sigma_w = 3 h, neighborhoods of
  // radius 3 h. A point 1 h to 3 h from an edge has a PCA disk straddling
  // both faces, which tilts its normal towards their bisector; the
  // M-estimator gives the other face's points, whose heights are many
  // sigma_g, almost no weight. Measured RMS error in that band: 4.2 degrees
  // robust (8.2 from n_0 = 0 only), 14.3 PCA. Bound: 0.7 of PCA's and 11
  // degrees. Within 1 h of the edge the plane through r fits both faces
  // nearly as well (r lies on both, to within the noise and sigma_g), and the
  // eigen-iteration from the plain moments alone often settles near the
  // bisector (a local minimum of F); the split starts' test below scores
  // that band.
  const auto cube = test::noisyCube(10000, 1, 0.001, 5);
  const double spacing = 0.02;
  const NeighborLists lists = grownAll(cube.points, {.radius = 3 * spacing});
  const RobustNormals robust = robustNormals(cube.points, lists, {.sigmaG = spacing / 4, .sigmaW = 3 * spacing});
  const PcaFrames pca = pcaFrames(cube.points, lists, {.tangentFrames = false});
  double robustSum = 0, pcaSum = 0, faceSum = 0;
  std::size_t nearEdges = 0, onFaces = 0;
  for (std::size_t i = 0; i < cube.points.size(); ++i) {
    REQUIRE(robust.status[i] == FitStatus::stable);
    const double error = angleDegrees(robust.normal[i], cube.normal[i]);
    if (cube.edgeDistance[i] >= spacing && cube.edgeDistance[i] < 3 * spacing) {
      robustSum += error * error;
      const double pcaError = angleDegrees(pca.normal[i], cube.normal[i]);
      pcaSum += pcaError * pcaError;
      ++nearEdges;
    } else if (cube.edgeDistance[i] > 4 * spacing) {
      faceSum += error * error;
      ++onFaces;
    }
  }
  const double robustRms = std::sqrt(robustSum / nearEdges), pcaRms = std::sqrt(pcaSum / nearEdges);
  const double faceRms = std::sqrt(faceSum / onFaces);
  INFO("RMS normal error 1 h to 3 h from edges: robust " << robustRms << ", PCA " << pcaRms << "; on faces " << faceRms);
  CHECK(nearEdges > 4000);
  CHECK(robustRms < 0.7 * pcaRms);
  CHECK(robustRms < 11);
  // on the faces: the plane through r is tilted by the noise of r itself,
  // 0.05 h over neighbors about 1.5 h away, up to ~2 degrees (measured RMS
  // 0.9); bound 3
  CHECK(faceRms < 3);
}

TEST_CASE("robust normal: Newton on S^2 ends at a stationary point no higher than the eigen-iteration's",
          "[robust_normal]") {
  // At a minimum the Riemannian gradient vanishes: by central differences
  // with step 1e-5 rad it is O(1e-10 F), far below its size 1e-2 F at the
  // eigen-iteration's 2-step normal. Also from 40 degrees off and with
  // t != 0 (as RobustDenoise calls it), the damping keeps every step downhill.
  const auto cube = test::noisyCube(2500, 1, 0.01, 6);
  const double spacing = 0.04, sigmaG = spacing, sigmaW = 2 * spacing;
  const NeighborLists lists = grownAll(cube.points, {.radius = 2 * sigmaW});
  for (std::size_t i = 0; i < cube.points.size(); i += 97) {
    const RobustNeighborhood hood = neighborhoodOf(cube.points, lists, i, sigmaG, sigmaW);
    Vec3 eigen;
    REQUIRE(hood.robustNormal({.sigmaG = sigmaG, .sigmaW = sigmaW, .iterations = 2}, eigen) != FitStatus::undefined);
    for (double t : {0.0, 0.3 * sigmaG}) {
      const Vec3 polished = hood.newtonNormal(eigen, t, 30, 1e-12);
      const double scale = hood.objective(polished, t) + 1e-3 * sigmaG * sigmaG;
      INFO("point " << i << " t " << t);
      CHECK(std::abs(polished.norm() - 1) < 1e-14);
      CHECK(hood.objective(polished, t) <= hood.objective(eigen, t) + 1e-15 * scale);
      CHECK(tangentGradient(hood, polished, t, 1e-5).norm() < 1e-8 * scale);

      const Vec3 far = (eigen + std::tan(40 * std::numbers::pi / 180) * eigen.cross(Vec3(0.3, 0.5, 0.8)).normalized()).normalized();
      const Vec3 fromFar = hood.newtonNormal(far, t, 60, 1e-12);
      CHECK(hood.objective(fromFar, t) <= hood.objective(far, t));
      CHECK(tangentGradient(hood, fromFar, t, 1e-5).norm() < 1e-8 * scale);
    }
  }
}

TEST_CASE("robust normal: newton option refines the eigen-iteration's normal", "[robust_normal]") {
  // With a single eq. 5 solve (the plain second moments about r) the normal
  // is not a stationary point of F; Newton then minimises F itself: F never
  // rises, and the Riemannian gradient vanishes (central differences, as
  // above) where it did not.
  const auto cube = test::noisyCube(2500, 1, 0.004, 8);
  const double spacing = 0.04;
  const NeighborLists lists = grownAll(cube.points, {.radius = 2 * spacing});
  const RobustNormalOptions plain{.sigmaG = spacing, .sigmaW = 2 * spacing, .iterations = 1};
  RobustNormalOptions refined = plain;
  refined.newton = true;
  const RobustNormals a = robustNormals(cube.points, lists, plain), b = robustNormals(cube.points, lists, refined);
  std::size_t stationaryBefore = 0;
  for (std::size_t i = 0; i < cube.points.size(); ++i) {
    const RobustNeighborhood hood = neighborhoodOf(cube.points, lists, i, spacing, 2 * spacing);
    if (a.status[i] == FitStatus::undefined) continue;
    const double fa = hood.objective(a.normal[i], 0), fb = hood.objective(b.normal[i], 0);
    const double scale = fa + 1e-3 * spacing * spacing;
    REQUIRE(fb <= fa + 1e-15 * scale);
    REQUIRE(tangentGradient(hood, b.normal[i], 0, 1e-5).norm() < 1e-8 * scale);
    stationaryBefore += tangentGradient(hood, a.normal[i], 0, 1e-5).norm() < 1e-8 * scale;
  }
  CHECK(stationaryBefore < cube.points.size() / 100);
}

TEST_CASE("robust normal: too few and collinear neighbors are undefined, few are unstable", "[robust_normal]") {
  std::vector<Vec3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.1}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  NeighborLists lists;
  // point 0: itself and one other; 1: four on a plane; 2: five; 4: the line
  // 0, 1, 4, 5, 6 (collinear)
  const std::vector<std::vector<Index>> rows{{0, 1}, {1, 0, 2, 3}, {2, 0, 1, 3, 4, 5}, {3}, {4, 0, 1, 5, 6}, {}, {}};
  lists.offsets.push_back(0);
  for (const auto& row : rows) {
    lists.indices.insert(lists.indices.end(), row.begin(), row.end());
    lists.offsets.push_back(lists.indices.size());
  }
  const RobustNormals result = robustNormals(points, lists, {.sigmaG = 1, .sigmaW = 2});
  CHECK(result.status[0] == FitStatus::undefined);
  CHECK(result.status[1] == FitStatus::unstable);
  CHECK(result.status[2] == FitStatus::stable);
  CHECK(result.status[3] == FitStatus::undefined);
  CHECK(result.status[4] == FitStatus::undefined);
  CHECK(result.status[5] == FitStatus::undefined);
  for (std::size_t i : {0, 3, 4, 5, 6}) CHECK(result.normal[i] == Vec3::Zero());
  CHECK(angleDegrees(result.normal[1], Vec3::UnitZ()) < 10);
}

TEST_CASE("robust normal: identical bytes at 1 and 2 threads", "[robust_normal]") {
  const auto cube = test::noisyCube(3000, 1, 0.01, 9);
  const NeighborLists lists = grownAll(cube.points, {.radius = 0.08});
  const RobustNormalOptions options{.sigmaG = 0.04, .sigmaW = 0.08, .newton = true};
  RobustNormals one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = robustNormals(cube.points, lists, options);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = robustNormals(cube.points, lists, options);
  }
  REQUIRE(one.normal.size() == two.normal.size());
  CHECK(std::memcmp(one.normal.data(), two.normal.data(), one.normal.size() * sizeof(Vec3)) == 0);
  CHECK(one.status == two.status);
}

TEST_CASE("robust normal: bad input gets a clear error", "[robust_normal]") {
  const auto plane = test::noisyPlane(50, 1, 0, Eigen::Matrix3d::Identity(), Vec3::Zero(), 2);
  const NeighborLists lists = grownAll(plane.points, {.radius = 0.6});
  CHECK_THROWS_WITH(robustNormals(plane.points, lists, {.sigmaG = 0, .sigmaW = 1}),
                    Catch::Contains("sigma_g must be a positive finite length"));
  CHECK_THROWS_WITH(robustNormals(plane.points, lists, {.sigmaG = 1, .sigmaW = -1}),
                    Catch::Contains("sigma_w must be a positive finite length"));
  CHECK_THROWS_WITH(robustNormals(plane.points, lists, {.sigmaG = std::numeric_limits<double>::quiet_NaN(), .sigmaW = 1}),
                    Catch::Contains("sigma_g"));
  CHECK_THROWS_WITH(robustNormals(plane.points, lists, {.sigmaG = 1, .sigmaW = 1, .iterations = 0}),
                    Catch::Contains("iterations must be 1 or more"));
  const std::vector<Vec3> two{{0, 0, 0}, {1, 0, 0}};
  NeighborLists twoLists{{0, 2, 4}, {0, 1, 1, 0}};
  CHECK_THROWS_WITH(robustNormals(two, twoLists, {.sigmaG = 1, .sigmaW = 1}), Catch::Contains("at least 3 are needed"));
  auto withNan = plane.points;
  withNan[17].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(robustNormals(withNan, lists, {.sigmaG = 1, .sigmaW = 1}),
                    Catch::Contains("point 17 has a non-finite coordinate"));
  const std::vector<Vec3> fewer(plane.points.begin(), plane.points.end() - 1);
  CHECK_THROWS_WITH(robustNormals(fewer, lists, {.sigmaG = 1, .sigmaW = 1}), Catch::Contains("the cloud has 49"));
}

TEST_CASE("robust normal: within 2 h of a cube's edges the split starts pick a face", "[robust_normal]") {
  // 6 x 10000 points on [-1, 1]^3, spacing h = 0.02, noise 0.05 h along the
  // normals; sigma_g = h / 4, sigma_w = 4 h, neighborhoods of radius 4 h.
  // From the plain moments alone (n_0 = 0) eq. 5 settles between the two
  // faces for most points within 2 h of an edge; started also from the
  // half-neighborhood normals it keeps the face's plane, the lowest F.
  // Measured RMS error within 2 h: split starts 25.2 degrees, n_0 = 0 only
  // 36.8, PCA 32.1; 1 h to 2 h: 4.4, 16.8 and 23.9 (within 1 h the split
  // starts pick a face too, the other one for a part of the points, whose
  // error is then 90 degrees). Bounds: 28 degrees and 0.85 of PCA's within
  // 2 h, 6 degrees from 1 h to 2 h.
  const auto cube = test::noisyCube(10000, 1, 0.001, 23);
  const double spacing = 0.02;
  const NeighborLists lists = grownAll(cube.points, {.radius = 4 * spacing});
  const RobustNormalOptions options{.sigmaG = spacing / 4, .sigmaW = 4 * spacing, .splitStarts = true};
  RobustNormalOptions plainStart = options;
  plainStart.splitStarts = false;
  const RobustNormals split = robustNormals(cube.points, lists, options);
  const RobustNormals plain = robustNormals(cube.points, lists, plainStart);
  const PcaFrames pca = pcaFrames(cube.points, lists, {.tangentFrames = false});
  double near[3] = {0, 0, 0}, band[3] = {0, 0, 0};
  std::size_t nearCount = 0, bandCount = 0;
  for (std::size_t i = 0; i < cube.points.size(); ++i) {
    if (cube.edgeDistance[i] >= 2 * spacing) continue;
    const double errors[3] = {angleDegrees(split.normal[i], cube.normal[i]),
                              angleDegrees(plain.normal[i], cube.normal[i]),
                              angleDegrees(pca.normal[i], cube.normal[i])};
    ++nearCount;
    const bool inBand = cube.edgeDistance[i] >= spacing;
    bandCount += inBand;
    for (int e = 0; e < 3; ++e) {
      near[e] += errors[e] * errors[e];
      if (inBand) band[e] += errors[e] * errors[e];
    }
  }
  auto rmsOf = [](double sum, std::size_t count) { return std::sqrt(sum / static_cast<double>(count)); };
  INFO("RMS normal error within 2 h: split starts " << rmsOf(near[0], nearCount) << ", n_0 = 0 only "
                                                    << rmsOf(near[1], nearCount) << ", PCA " << rmsOf(near[2], nearCount)
                                                    << "; 1 h to 2 h: " << rmsOf(band[0], bandCount) << ", "
                                                    << rmsOf(band[1], bandCount) << ", " << rmsOf(band[2], bandCount));
  CHECK(nearCount > 4000);
  CHECK(rmsOf(near[0], nearCount) < 28);
  CHECK(rmsOf(near[0], nearCount) < 0.85 * rmsOf(near[2], nearCount));
  CHECK(rmsOf(band[0], bandCount) < 6);
}
