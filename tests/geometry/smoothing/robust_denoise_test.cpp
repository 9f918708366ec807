// Robust denoising (Mederos, Velho & de Figueiredo 2003, Algorithm 3.1,
// eqs. 6-7, Lemma 1) against exact ground truth: planes with known noise,
// a cube's sharp edges, and Fleishman et al.'s bilateral filter written out.
#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "geometry/normals/robust_test_clouds.hpp"
#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"
#include "pcflow/geometry/normals/robust_normal.hpp"
#include "pcflow/geometry/normals/pca_frames.hpp"
#include "pcflow/geometry/smoothing/projection_filter.hpp"
#include "pcflow/geometry/smoothing/robust_denoise.hpp"

using namespace pcflow;
using test::angleDegrees;

namespace {

double rms(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

}  // namespace

TEST_CASE("robust denoise: Lemma 1, the t-sequence of eq. 7 is monotone and stays in [-sigma_w, sigma_w]",
          "[robust_denoise]") {
  // Neighborhoods within sigma_w of a noisy cube with outliers: every
  // height |n.(q - r)| <= |q - r| <= sigma_w, and the t_i are convex
  // combinations of the heights. Monotone: (t_{i+1} - t_i)(t_i - t_{i-1}) >= 0
  // (up to rounding of t, 1e-15 sigma_w). The limit solves the first-order
  // condition (6), sum Psi_w Psi_g(h - t)(h - t) = 0, to rounding.
  auto cube = test::noisyCube(2500, 1, 0.02, 11);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> offset(-0.08, 0.08);
  for (std::size_t i = 0; i < cube.points.size(); i += 13) cube.points[i] += Vec3(offset(rng), offset(rng), offset(rng));
  const double sigmaG = 0.04, sigmaW = 0.08;
  const NeighborLists lists = grownAll(cube.points, {.radius = sigmaW});
  std::size_t longSequences = 0;
  for (std::size_t i = 0; i < cube.points.size(); i += 5) {
    RobustNeighborhood hood;
    hood.init(cube.points[i], sigmaG, sigmaW);
    double lowest = 0, highest = 0;
    Vec3 n;
    for (Index j : lists.of(i)) hood.add(cube.points[j]);
    if (hood.robustNormal({.sigmaG = sigmaG, .sigmaW = sigmaW}, n) == FitStatus::undefined) continue;
    for (Index j : lists.of(i)) {
      lowest = std::min(lowest, n.dot(cube.points[j] - cube.points[i]));
      highest = std::max(highest, n.dot(cube.points[j] - cube.points[i]));
    }
    std::vector<double> t{0};
    for (int step = 0; step < 200; ++step) t.push_back(hood.heightStep(n, t.back()));
    INFO("point " << i);
    for (std::size_t k = 1; k < t.size(); ++k) {
      REQUIRE(std::abs(t[k]) <= sigmaW);
      REQUIRE(t[k] >= lowest);
      REQUIRE(t[k] <= highest);
      if (k >= 2) REQUIRE((t[k] - t[k - 1]) * (t[k - 1] - t[k - 2]) >= -1e-30 * sigmaW * sigmaW);
    }
    longSequences += std::abs(t.back() - t[1]) > 1e-3 * sigmaW;
    double condition = 0, scale = 0;
    for (Index j : lists.of(i)) {
      const Vec3 d = cube.points[j] - cube.points[i];
      const double e = n.dot(d) - t.back();
      const double weight = std::exp(-d.squaredNorm() / (2 * sigmaW * sigmaW)) * std::exp(-e * e / (2 * sigmaG * sigmaG));
      condition += weight * e;
      scale += weight * sigmaW;
    }
    CHECK(std::abs(condition) < 1e-12 * scale);
    CHECK(hood.robustHeight(n, 0, 1e-14 * sigmaW, 200) == Approx(t.back()).margin(1e-12 * sigmaW));
  }
  // the outliers make the fixed point move well past its first step
  CHECK(longSequences > 20);
}

TEST_CASE("robust denoise: a noisy plane denoises to within the expected residual", "[robust_denoise]") {
  // 40000 points on a tilted 200 x 200 square, spacing h = 1, noise sigma =
  // 0.2 h along the normal; sigma_g = h, sigma_w = 2 h, grown neighborhoods
  // of radius sigma_w. With sigma << sigma_g the weights Psi_g are nearly 1,
  // and an estimator that knew the plane's normal would return the
  // w-weighted mean of the neighbors' noise: over a disk of radius 2 h
  // sum w = 8 pi (1 - e^-1/2) = 9.9, sum w^2 = 4 pi (1 - e^-1) = 7.9, so
  // N_eff = 9.9^2 / 7.9 = 12.3 and that residual is sigma / sqrt(12.3) =
  // 0.29 sigma. The test computes it exactly (the oracle below). The
  // estimators also pay for their normal's tilt, which the noise of r
  // itself causes in the plane through r (t = 0): fleishman keeps that
  // normal, mederos re-fits it with t. Measured: oracle 0.29 sigma, mederos
  // 1.19 and fleishman 1.69 times the oracle's residual. Bounds: 1.3 and
  // 1.9. Border points (within 3 sigma_w of the edge) are not scored.
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.4, Vec3(1, -1, 0.5).normalized()).toRotationMatrix();
  const double sigma = 0.2;
  const Vec3 centre(50, 20, -30);
  const auto plane = test::noisyPlane(40000, 100, sigma, rotation, centre, 13);
  const NeighborLists lists = grownAll(plane.points, {.radius = 2});
  std::vector<double> before, oracle;
  for (std::size_t i = 0; i < plane.points.size(); ++i) {
    if (plane.edgeDistance[i] < 6) continue;
    before.push_back(plane.noise[i]);
    double weighted = 0, weights = 0;
    for (Index j : lists.of(i)) {
      const double w = std::exp(-(plane.points[j] - plane.points[i]).squaredNorm() / 8);
      weighted += w * plane.noise[j];
      weights += w;
    }
    oracle.push_back(weighted / weights);
  }
  CHECK(rms(before) == Approx(sigma).epsilon(0.03));
  CHECK(rms(oracle) == Approx(sigma / std::sqrt(12.3)).epsilon(0.1));
  for (const auto& [method, bound] : {std::pair{DenoiseMethod::mederos, 1.3}, std::pair{DenoiseMethod::fleishman, 1.9}}) {
    const RobustDenoised result =
        robustDenoise(plane.points, lists, {.method = method, .sigmaG = 1, .sigmaW = 2, .tolerance = 1e-4});
    std::vector<double> after;
    std::size_t undefined = 0;
    for (std::size_t i = 0; i < plane.points.size(); ++i) {
      undefined += result.status[i] == FitStatus::undefined;
      // the move is along the normal it reports
      REQUIRE((result.position[i] - plane.points[i] - result.displacement[i] * result.normal[i]).norm() < 1e-12);
      if (plane.edgeDistance[i] >= 6) after.push_back(plane.normal[i].dot(result.position[i] - centre));
    }
    INFO("method " << static_cast<int>(method) << ": RMS height " << rms(before) << " -> " << rms(after)
                   << ", oracle " << rms(oracle));
    CHECK(rms(after) < bound * rms(oracle));
    // a few border points have fewer than 3 neighbors within 2 h
    CHECK(result.unmoved == std::vector<std::size_t>{undefined});
    CHECK(undefined < 20);
  }
}

TEST_CASE("robust denoise: zero noise moves no point of a plane by more than 1e-9 of the spacing", "[robust_denoise]") {
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.1, Vec3(0.2, 1, -0.4).normalized()).toRotationMatrix();
  const auto plane = test::noisyPlane(5000, 7, 0, rotation, Vec3(-4, 9, 2), 14);
  const double spacing = 14 / std::sqrt(5000.0);
  const NeighborLists lists = grownAll(plane.points, {.radius = 2 * spacing});
  for (const DenoiseMethod method : {DenoiseMethod::mederos, DenoiseMethod::fleishman})
    for (int passes : {1, 3}) {
      const RobustDenoised result = robustDenoise(
          plane.points, lists,
          {.method = method, .sigmaG = spacing, .sigmaW = 2 * spacing, .tolerance = 1e-6 * spacing, .passes = passes});
      double worst = 0;
      for (std::size_t i = 0; i < plane.points.size(); ++i)
        worst = std::max(worst, (result.position[i] - plane.points[i]).norm());
      INFO("method " << static_cast<int>(method) << ", passes " << passes);
      CHECK(worst <= 1e-9 * spacing);
    }
}

TEST_CASE("robust denoise: a cube's edges stay sharp where the plane projection rounds them", "[robust_denoise]") {
  // 6 x 10000 points on [-1, 1]^3, spacing h = 0.02, noise 0.1 h along the
  // normals; sigma_g = h / 4, sigma_w = 3 h, neighborhoods of radius 3 h.
  // Near the edges (within 2 h) a plane fit over both faces pulls points
  // inside the edge; the M-estimator fits the point's own face. Scored: the
  // exact distance to the cube, and the normal's angle to the face's (1 h to
  // 3 h from the edge; nearer, see the robust normal test). Measured: RMS
  // distance within 2 h of an edge, noisy 0.098 h, mederos 0.077 h (0.087 h
  // from n_0 = 0 only), MCM projection (one step, the same radius) 0.40 h;
  // RMS normal error 4.6 degrees (7.7 from n_0 = 0 only) against PCA's
  // 14.9; on the faces 0.21 sigma.
  const double spacing = 0.02, sigma = 0.1 * spacing;
  const auto cube = test::noisyCube(10000, 1, sigma, 15);
  const NeighborLists lists = grownAll(cube.points, {.radius = 3 * spacing});
  const RobustDenoised result =
      robustDenoise(cube.points, lists, {.sigmaG = spacing / 4, .sigmaW = 3 * spacing, .tolerance = 1e-4 * spacing});
  const std::vector<Vec3> projected = projectionFilter(cube.points, 3 * spacing, 1);
  const PcaFrames pca = pcaFrames(cube.points, lists, {.tangentFrames = false});
  std::vector<double> noisy, denoised, plane, normalError, pcaError, faceDistance;
  for (std::size_t i = 0; i < cube.points.size(); ++i) {
    if (cube.edgeDistance[i] < 2 * spacing) {
      noisy.push_back(test::cubeDistance(cube.points[i], 1));
      denoised.push_back(test::cubeDistance(result.position[i], 1));
      plane.push_back(test::cubeDistance(projected[i], 1));
    } else {
      faceDistance.push_back(test::cubeDistance(result.position[i], 1));
    }
    if (cube.edgeDistance[i] >= spacing && cube.edgeDistance[i] < 3 * spacing) {
      normalError.push_back(angleDegrees(result.normal[i], cube.normal[i]));
      pcaError.push_back(angleDegrees(pca.normal[i], cube.normal[i]));
    }
  }
  INFO("RMS distance near edges: noisy " << rms(noisy) << ", robust " << rms(denoised) << ", plane projection "
                                         << rms(plane) << "; RMS normal error " << rms(normalError) << " degrees, PCA "
                                         << rms(pcaError) << "; RMS distance on faces " << rms(faceDistance));
  CHECK(rms(denoised) < rms(noisy));
  CHECK(rms(denoised) < 0.3 * rms(plane));
  CHECK(rms(normalError) < 0.6 * rms(pcaError));
  // on the faces, a plane's residual: sigma / sqrt(N_eff) with N_eff = 28 for
  // sigma_w = 3 h (as in the plane test: 2 pi 9 (1 - e^-1/2) = 22.2 and
  // 2 pi 4.5 (1 - e^-1) = 17.9), 0.19 sigma; bound 0.25 sigma
  CHECK(rms(faceDistance) < 0.25 * sigma);
}

TEST_CASE("robust denoise: fleishman is Fleishman et al.'s bilateral filter, written out", "[robust_denoise]") {
  // Fleishman, Drori & Cohen-Or 2003: with the normal n at p and the
  // heights h = n.(q - p) of its neighbors,
  //   p' = p + n sum W_c(|q - p|) W_s(h) h / sum W_c(|q - p|) W_s(h),
  // W_c, W_s Gaussians of widths sigma_c = sigma_w and sigma_s = sigma_g.
  // The normal is the robust normal at t = 0 (Algorithm 3.1's first step).
  const auto cube = test::noisyCube(300, 1, 0.02, 16);
  const double sigmaG = 0.08, sigmaW = 0.2;
  const NeighborLists lists = grownAll(cube.points, {.radius = sigmaW});
  const RobustDenoised result = robustDenoise(
      cube.points, lists, {.method = DenoiseMethod::fleishman, .sigmaG = sigmaG, .sigmaW = sigmaW, .tolerance = 1e-12});
  const RobustNormals normals = robustNormals(cube.points, lists, {.sigmaG = sigmaG, .sigmaW = sigmaW});
  for (std::size_t i = 0; i < cube.points.size(); ++i) {
    const Vec3& p = cube.points[i];
    const Vec3& n = normals.normal[i];
    REQUIRE(result.normal[i] == n);
    double numerator = 0, denominator = 0;
    for (Index j : lists.of(i)) {
      const Vec3& q = cube.points[j];
      const double h = n.dot(q - p);
      const double weight = std::exp(-(q - p).squaredNorm() / (2 * sigmaW * sigmaW)) * std::exp(-h * h / (2 * sigmaG * sigmaG));
      numerator += weight * h;
      denominator += weight;
    }
    const Vec3 expected = p + n * (numerator / denominator);
    // the same formula, its exponentials rounded differently: coordinates of
    // size 1 agree to a few ulps
    REQUIRE((result.position[i] - expected).norm() < 1e-14);
  }
}

TEST_CASE("robust denoise: every point of a pass is computed from the pass's input positions", "[robust_denoise]") {
  // Reversing the cloud's order reverses the output and changes nothing
  // else; a filter that read points already moved in its pass would differ.
  const auto cube = test::noisyCube(1500, 1, 0.01, 17);
  std::vector<Vec3> reversed(cube.points.rbegin(), cube.points.rend());
  const RobustDenoiseOptions options{.sigmaG = 0.05, .sigmaW = 0.1, .tolerance = 1e-5, .passes = 2};
  const RobustDenoised forward = robustDenoise(cube.points, grownAll(cube.points, {.radius = 0.1}), options);
  const RobustDenoised backward = robustDenoise(reversed, grownAll(reversed, {.radius = 0.1}), options);
  const std::size_t n = cube.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE((forward.position[i] - backward.position[n - 1 - i]).norm() < 1e-14);
    REQUIRE(forward.displacement[i] == Approx(backward.displacement[n - 1 - i]).margin(1e-14));
  }
}

TEST_CASE("robust denoise: passes rerun the filter on neighborhoods grown on the moved points", "[robust_denoise]") {
  const auto cube = test::noisyCube(1500, 1, 0.01, 18);
  const RobustDenoiseOptions one{.sigmaG = 0.05, .sigmaW = 0.1, .tolerance = 1e-5};
  RobustDenoiseOptions two = one;
  two.passes = 2;
  const RobustDenoised first = robustDenoise(cube.points, grownAll(cube.points, {.radius = 0.2}), one);
  const RobustDenoised second = robustDenoise(first.position, grownAll(first.position, {.radius = 0.1, .kSeed = 8}), one);
  const RobustDenoised both = robustDenoise(cube.points, grownAll(cube.points, {.radius = 0.2}), two);
  REQUIRE(both.unmoved.size() == 2);
  std::size_t turned = 0;
  for (std::size_t i = 0; i < cube.points.size(); ++i) {
    REQUIRE(both.position[i] == second.position[i]);
    // a point pass 2 could not place keeps pass 1's normal
    const bool fromFirst = second.status[i] == FitStatus::undefined;
    REQUIRE(both.normal[i] == (fromFirst ? first.normal[i] : second.normal[i]));
    if (fromFirst) continue;
    // displacement is the total move, signed by the last normal: the move
    // of the second pass is along its own normal, so the total one is not
    // along either, and its component along the last normal is shorter
    const Vec3 move = second.position[i] - cube.points[i];
    const double along = move.dot(second.normal[i]);
    REQUIRE(both.displacement[i] == (along < 0 ? -move.norm() : move.norm()));
    turned += std::abs(along) < (1 - 1e-6) * move.norm();
  }
  CHECK(turned > cube.points.size() / 10);
}

TEST_CASE("robust denoise: later passes keep maxNeighbors of each grown neighborhood, the nearest", "[robust_denoise]") {
  const auto cube = test::noisyCube(1500, 1, 0.01, 18);
  const RobustDenoiseOptions one{.sigmaG = 0.05, .sigmaW = 0.15, .tolerance = 1e-5};
  RobustDenoiseOptions capped = one;
  capped.passes = 2;
  capped.maxNeighbors = 10;
  const NeighborLists lists = grownAll(cube.points, {.radius = 0.15});
  const RobustDenoised first = robustDenoise(cube.points, lists, one);
  const NeighborLists cappedLists = grownAll(first.position, {.radius = 0.15, .kSeed = 8, .maxNeighbors = 10});
  const RobustDenoised second = robustDenoise(first.position, cappedLists, one);
  const RobustDenoised both = robustDenoise(cube.points, lists, capped);
  CHECK(both.position == second.position);
  // the cap bites: uncapped lists average more than 10 points here
  const NeighborLists uncapped = grownAll(first.position, {.radius = 0.15, .kSeed = 8});
  CHECK(uncapped.indices.size() > 12 * cube.points.size());
  CHECK(cappedLists.indices.size() <= 10 * cube.points.size());
}

TEST_CASE("robust denoise: after one pass displacement is t, along the normal", "[robust_denoise]") {
  const auto cube = test::noisyCube(1000, 1, 0.01, 24);
  const RobustDenoised result =
      robustDenoise(cube.points, grownAll(cube.points, {.radius = 0.15}), {.sigmaG = 0.05, .sigmaW = 0.15, .tolerance = 1e-6});
  for (std::size_t i = 0; i < cube.points.size(); ++i)
    REQUIRE((result.position[i] - cube.points[i] - result.displacement[i] * result.normal[i]).norm() < 1e-15);
}

TEST_CASE("robust denoise: on a cloud of at most k_seed points later passes grow over all the others",
          "[robust_denoise]") {
  // k_seed nearest neighbors of a cloud of n <= k_seed points are its n - 1
  // others: k_seed is clamped to n - 1, which gives what any larger k_seed
  // would, instead of an error.
  const auto plane = test::noisyPlane(7, 1, 0.05, Eigen::Matrix3d::Identity(), Vec3::Zero(), 25);
  const NeighborLists lists = grownAll(plane.points, {.radius = 3, .kSeed = 6});
  RobustDenoiseOptions options{.sigmaG = 0.5, .sigmaW = 3, .tolerance = 1e-8, .passes = 3, .kSeed = 8};
  const RobustDenoised clamped = robustDenoise(plane.points, lists, options);
  options.kSeed = 6;
  const RobustDenoised all = robustDenoise(plane.points, lists, options);
  CHECK(clamped.position == all.position);
  CHECK(clamped.unmoved == std::vector<std::size_t>{0, 0, 0});
  CHECK(clamped.position != std::vector<Vec3>(plane.points.begin(), plane.points.end()));
}

TEST_CASE("robust denoise: near a cube's edges the split starts keep the faces' normals and positions",
          "[robust_denoise]") {
  // 6 x 10000 points on [-1, 1]^3, spacing h = 0.02, noise 0.05 h along the
  // normals, sigma_g = h / 4, sigma_w = 4 h (CAD settings: a small sigma_g,
  // a wide neighborhood, so that the other face is an outlier). Measured
  // within 2 h of an edge: RMS normal error 25.9 degrees (n_0 = 0 only
  // 39.5), from 1 h to 2 h 4.9 (15.4); RMS distance 0.053 h (n_0 = 0 only
  // 0.063 h; noisy 0.050 h: a point within 1 h that picks the other face
  // moves onto it, so at this little noise the edge band gains nothing).
  // Bounds: 29 and 6 degrees, 0.058 h.
  const double spacing = 0.02;
  const auto cube = test::noisyCube(10000, 1, 0.05 * spacing, 26);
  const NeighborLists lists = grownAll(cube.points, {.radius = 4 * spacing});
  const RobustDenoised result =
      robustDenoise(cube.points, lists,
                    {.sigmaG = spacing / 4, .sigmaW = 4 * spacing, .tolerance = 1e-4 * spacing, .splitStarts = true});
  std::vector<double> normalError, bandError, distance;
  for (std::size_t i = 0; i < cube.points.size(); ++i) {
    if (cube.edgeDistance[i] >= 2 * spacing) continue;
    normalError.push_back(angleDegrees(result.normal[i], cube.normal[i]));
    if (cube.edgeDistance[i] >= spacing) bandError.push_back(normalError.back());
    distance.push_back(test::cubeDistance(result.position[i], 1));
  }
  INFO("within 2 h: RMS normal error " << rms(normalError) << " degrees, RMS distance " << rms(distance) / spacing
                                       << " h; 1 h to 2 h: " << rms(bandError) << " degrees");
  CHECK(rms(normalError) < 29);
  CHECK(rms(bandError) < 6);
  CHECK(rms(distance) < 0.058 * spacing);
}

TEST_CASE("robust denoise: identical bytes at 1 and 2 threads", "[robust_denoise]") {
  const auto cube = test::noisyCube(3000, 1, 0.01, 19);
  const NeighborLists lists = grownAll(cube.points, {.radius = 0.08});
  const RobustDenoiseOptions options{.sigmaG = 0.04, .sigmaW = 0.08, .tolerance = 1e-6, .passes = 2};
  RobustDenoised one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = robustDenoise(cube.points, lists, options);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = robustDenoise(cube.points, lists, options);
  }
  const std::size_t n = cube.points.size();
  CHECK(std::memcmp(one.position.data(), two.position.data(), n * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(one.normal.data(), two.normal.data(), n * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(one.displacement.data(), two.displacement.data(), n * sizeof(double)) == 0);
  CHECK(one.status == two.status);
}

TEST_CASE("robust denoise: empty neighborhoods are counted and left where they are", "[robust_denoise]") {
  const auto plane = test::noisyPlane(400, 1, 0.01, Eigen::Matrix3d::Identity(), Vec3::Zero(), 20);
  NeighborLists lists = grownAll(plane.points, {.radius = 0.3});
  // empty the lists of points 5 and 9, and leave 12 only itself
  NeighborLists holed;
  holed.offsets.push_back(0);
  for (std::size_t i = 0; i < plane.points.size(); ++i) {
    if (i == 12) holed.indices.push_back(12);
    else if (i != 5 && i != 9)
      for (Index j : lists.of(i)) holed.indices.push_back(j);
    holed.offsets.push_back(holed.indices.size());
  }
  const RobustDenoised result = robustDenoise(plane.points, holed, {.sigmaG = 0.1, .sigmaW = 0.2, .tolerance = 1e-6});
  CHECK(result.unmoved == std::vector<std::size_t>{3});
  for (std::size_t i : {5, 9, 12}) {
    CHECK(result.position[i] == plane.points[i]);
    CHECK(result.normal[i] == Vec3::Zero());
    CHECK(result.displacement[i] == 0);
    CHECK(result.status[i] == FitStatus::undefined);
  }
  CHECK(result.position[6] != plane.points[6]);
}

TEST_CASE("robust denoise: progress counts every pass and rebuild, and a throwing listener cancels", "[robust_denoise]") {
  const auto cube = test::noisyCube(500, 1, 0.01, 22);
  const NeighborLists lists = grownAll(cube.points, {.radius = 0.2});
  const RobustDenoiseOptions options{.sigmaG = 0.05, .sigmaW = 0.2, .tolerance = 1e-5, .passes = 3};
  std::atomic<std::size_t> done{0};
  robustDenoise(cube.points, lists, options, [&](std::size_t items) { done += items; });
  // 3 passes and 2 rebuilds of 3000 points each
  CHECK(done == 5 * cube.points.size());
  struct Stop {};
  CHECK_THROWS_AS(robustDenoise(cube.points, lists, options, [](std::size_t) { throw Stop{}; }), Stop);
}

TEST_CASE("robust denoise: bad input gets a clear error", "[robust_denoise]") {
  const auto plane = test::noisyPlane(50, 1, 0.01, Eigen::Matrix3d::Identity(), Vec3::Zero(), 21);
  const NeighborLists lists = grownAll(plane.points, {.radius = 0.6});
  const RobustDenoiseOptions good{.sigmaG = 0.1, .sigmaW = 0.3, .tolerance = 1e-5};
  auto with = [&](auto change) {
    RobustDenoiseOptions options = good;
    change(options);
    return options;
  };
  CHECK_NOTHROW(robustDenoise(plane.points, lists, good));
  CHECK_THROWS_WITH(robustDenoise(plane.points, lists, with([](auto& o) { o.sigmaG = -0.1; })),
                    Catch::Contains("robust denoise: sigma_g must be a positive finite length"));
  CHECK_THROWS_WITH(robustDenoise(plane.points, lists, with([](auto& o) { o.sigmaW = 0; })),
                    Catch::Contains("sigma_w must be a positive finite length"));
  CHECK_THROWS_WITH(robustDenoise(plane.points, lists, with([](auto& o) { o.tolerance = 0; })),
                    Catch::Contains("tolerance must be a positive finite length"));
  CHECK_THROWS_WITH(robustDenoise(plane.points, lists, with([](auto& o) { o.maxIterations = 0; })),
                    Catch::Contains("max_iterations must be 1 or more"));
  CHECK_THROWS_WITH(robustDenoise(plane.points, lists, with([](auto& o) { o.passes = 0; })),
                    Catch::Contains("passes must be 1 or more"));
  CHECK_THROWS_WITH(robustDenoise(plane.points, lists, with([](auto& o) {
                      o.passes = 2;
                      o.kSeed = 0;
                    })),
                    Catch::Contains("k_seed nearest neighbors, which must be 1 or more"));
  const std::vector<Vec3> two{{0, 0, 0}, {1, 0, 0}};
  CHECK_THROWS_WITH(robustDenoise(two, NeighborLists{{0, 2, 4}, {0, 1, 1, 0}}, good),
                    Catch::Contains("at least 3 are needed"));
  auto withNan = plane.points;
  withNan[3].z() = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(robustDenoise(withNan, lists, good), Catch::Contains("point 3 has a non-finite coordinate"));
  CHECK_THROWS_WITH(parseDenoiseMethod("bilateral"), Catch::Contains("valid methods are mederos, fleishman"));
}

TEST_CASE("robust denoise: a point only an earlier pass moved keeps that pass's normal, unstable", "[robust_denoise]") {
  // later passes keep only the point itself (maxNeighbors 1): none of them
  // can place a point, so each keeps the first pass's move and normal
  const auto cube = test::noisyCube(1500, 1, 0.01, 18);
  const RobustDenoiseOptions one{.sigmaG = 0.05, .sigmaW = 0.15, .tolerance = 1e-5};
  RobustDenoiseOptions starved = one;
  starved.passes = 2;
  starved.maxNeighbors = 1;
  const NeighborLists lists = grownAll(cube.points, {.radius = 0.15});
  const RobustDenoised first = robustDenoise(cube.points, lists, one);
  const RobustDenoised both = robustDenoise(cube.points, lists, starved);
  CHECK(both.unmoved.back() == cube.points.size());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < cube.points.size(); ++i) {
    REQUIRE(both.position[i] == first.position[i]);
    REQUIRE(both.normal[i] == first.normal[i]);
    REQUIRE(both.displacement[i] == first.displacement[i]);
    REQUIRE(both.status[i] == (first.status[i] == FitStatus::undefined ? FitStatus::undefined : FitStatus::unstable));
    moved += first.status[i] != FitStatus::undefined;
  }
  CHECK(moved > cube.points.size() / 2);
}
