#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "pcflow/geometry/sampling/noise.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using pcflow::NoiseOptions;
using pcflow::NoiseResult;
using pcflow::Vec3;

namespace {

constexpr double kPi = 3.141592653589793;
constexpr std::size_t kCount = 100000;

// A unit sphere with exact outward normals: the clean input of every test.
const pcflow::SampledShape& cleanSphere() {
  static const pcflow::SampledShape sphere =
      pcflow::sampleShape({.shape = pcflow::Shape::sphere, .count = kCount, .seed = 11});
  return sphere;
}

NoiseResult noisy(const NoiseOptions& options) {
  return pcflow::addNoise(cleanSphere().positions, cleanSphere().normal, options);
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool sameBits(const NoiseResult& a, const NoiseResult& b) {
  return sameBits(a.positions, b.positions) && sameBits(a.normals, b.normals) &&
         sameBits(a.isOutlier, b.isOutlier);
}

// |estimate - expected| <= 5 standard errors (false alarm ~6e-7 per check).
void checkWithinFiveStandardErrors(double estimate, double expected, double standardError) {
  INFO("estimate " << estimate << ", expected " << expected << ", standard error "
                   << standardError);
  CHECK(std::abs(estimate - expected) <= 5 * standardError);
}

}  // namespace

TEST_CASE("zero noise options return the input bit for bit", "[noise]") {
  // Includes -0.0 coordinates, which 0 · z added to them would turn into +0.0.
  std::vector<Vec3> positions = {{-0.0, 1, 2}, {3, -0.0, -0.0}, {1e300, -1e-300, 5}};
  std::vector<Vec3> normals = {{0, 0, 1}, {-0.0, 1, 0}, {0.6, 0, 0.8}};
  const NoiseResult withNormals = pcflow::addNoise(positions, normals, {.seed = 4});
  CHECK(sameBits(withNormals.positions, positions));
  CHECK(sameBits(withNormals.normals, normals));
  CHECK(withNormals.isOutlier == std::vector<std::uint8_t>(3, 0));

  const NoiseResult withoutNormals = pcflow::addNoise(positions, {}, {});
  CHECK(sameBits(withoutNormals.positions, positions));
  CHECK(withoutNormals.normals.empty());
  CHECK(withoutNormals.isOutlier.size() == 3);

  CHECK(pcflow::addNoise({}, {}, {.positionSigma = 1}).positions.empty());
}

TEST_CASE("position noise has standard deviation positionSigma per coordinate", "[noise]") {
  // d = p' - p ~ N(0, σ^2 I_3). Over N = 10^5 points: the mean of each
  // coordinate has SE σ/sqrt(N); the mean of d_c^2 estimates σ^2 with
  // SE σ^2 sqrt(2/N) per coordinate, sqrt(2/(3N)) pooled. Rounding of p' - p
  // (~1e-16) is negligible against σ = 0.01.
  const double sigma = 0.01, n = static_cast<double>(kCount);
  const NoiseResult result = noisy({.positionSigma = sigma, .seed = 1});
  Vec3 sum = Vec3::Zero(), sumSquares = Vec3::Zero();
  double sumCross = 0;
  for (std::size_t i = 0; i < kCount; ++i) {
    const Vec3 d = result.positions[i] - cleanSphere().positions[i];
    sum += d;
    sumSquares += d.cwiseProduct(d);
    sumCross += d.x() * d.y();
  }
  for (int axis = 0; axis < 3; ++axis) {
    checkWithinFiveStandardErrors(sum[axis] / n, 0, sigma / std::sqrt(n));
    checkWithinFiveStandardErrors(sumSquares[axis] / n, sigma * sigma,
                                  sigma * sigma * std::sqrt(2 / n));
  }
  checkWithinFiveStandardErrors(std::sqrt(sumSquares.sum() / (3 * n)), sigma,
                                sigma * std::sqrt(1 / (6 * n)));  // delta method: SE(s) = SE(s^2)/(2σ)
  // Independent coordinates: E[d_x d_y] = 0 with SD σ^2, SE σ^2/sqrt(N).
  checkWithinFiveStandardErrors(sumCross / n, 0, sigma * sigma / std::sqrt(n));
  // Normals untouched, no outliers.
  CHECK(sameBits(result.normals, cleanSphere().normal));
  CHECK(std::count(result.isOutlier.begin(), result.isOutlier.end(), 1) == 0);
}

TEST_CASE("normal noise keeps normals unit with mean angle σ sqrt(π/2)", "[noise]") {
  // n' = (n + σ z) / |n + σ z|: the angle is θ = atan2(σ|z_t|, 1 + σ z_n)
  // with z_t the tangential part (Rayleigh |z_t|) and z_n ~ N(0, 1). Its
  // mean, integrated numerically below, equals σ sqrt(π/2) to ~1e-11 for
  // σ <= 0.15: the survey's 1.79°, 3.59°, ... 10.77° (§6.2) are exactly
  // these. The sample mean over N = 10^5 has SE = sample SD / sqrt(N).
  const double sigma = 0.05;
  const NoiseResult result = noisy({.normalSigma = sigma, .seed = 2});
  const double n = static_cast<double>(kCount);
  double worstLength = 0, sum = 0, sumSquares = 0;
  for (std::size_t i = 0; i < kCount; ++i) {
    const Vec3& original = cleanSphere().normal[i];
    const Vec3& perturbed = result.normals[i];
    worstLength = std::max(worstLength, std::abs(perturbed.norm() - 1));
    const double angle = std::atan2(original.cross(perturbed).norm(), original.dot(perturbed));
    sum += angle;
    sumSquares += angle * angle;
  }
  CHECK(worstLength < 1e-15);

  // E θ by the midpoint rule on z_n in [-9, 9], |z_t| in [0, 9] (the tails
  // beyond 9 weigh < 1e-17); 800^2 nodes resolve the Gaussians to ~1e-12.
  const int steps = 800;
  double expected = 0;
  for (int a = 0; a < steps; ++a) {
    const double zn = -9 + (a + 0.5) * 18.0 / steps;
    const double normalWeight = std::exp(-zn * zn / 2) / std::sqrt(2 * kPi) * 18.0 / steps;
    for (int b = 0; b < steps; ++b) {
      const double zt = (b + 0.5) * 9.0 / steps;
      const double rayleighWeight = zt * std::exp(-zt * zt / 2) * 9.0 / steps;
      expected += normalWeight * rayleighWeight * std::atan2(sigma * zt, 1 + sigma * zn);
    }
  }
  CHECK(expected == Approx(sigma * std::sqrt(kPi / 2)).epsilon(1e-9));
  const double mean = sum / n;
  const double sampleSd = std::sqrt(sumSquares / n - mean * mean);
  checkWithinFiveStandardErrors(mean, expected, sampleSd / std::sqrt(n));
  CHECK(sameBits(result.positions, cleanSphere().positions));
}

TEST_CASE("normals flip with probability flipProbability", "[noise]") {
  // Without normal noise a normal is either exactly n or exactly -n; the
  // flipped fraction is binomial with SE sqrt(p(1-p)/N).
  const double p = 0.1, n = static_cast<double>(kCount);
  const NoiseResult result = noisy({.flipProbability = p, .seed = 3});
  std::size_t flipped = 0;
  bool exact = true;
  for (std::size_t i = 0; i < kCount; ++i) {
    const Vec3& original = cleanSphere().normal[i];
    const bool isFlipped = result.normals[i] == -original;
    if (isFlipped) ++flipped;
    exact = exact && (isFlipped || result.normals[i] == original);
  }
  CHECK(exact);
  checkWithinFiveStandardErrors(static_cast<double>(flipped) / n, p, std::sqrt(p * (1 - p) / n));
}

TEST_CASE("outliers appear with outlierProbability and move by outlierSigma", "[noise]") {
  // isOutlier is binomial (SE sqrt(p(1-p)/N)). An outlier's displacement is
  // N(0, (σ_p^2 + σ_o^2) I_3), an inlier's N(0, σ_p^2 I_3): the mean squared
  // displacement per coordinate over m points has SE σ^2 sqrt(2/(3m)).
  const double p = 0.05, positionSigma = 0.005, outlierSigma = 0.2, n = static_cast<double>(kCount);
  const NoiseResult result = noisy({.positionSigma = positionSigma,
                                    .outlierProbability = p,
                                    .outlierSigma = outlierSigma,
                                    .seed = 5});
  double outlierSquares = 0, inlierSquares = 0;
  std::size_t outliers = 0;
  for (std::size_t i = 0; i < kCount; ++i) {
    const double squared = (result.positions[i] - cleanSphere().positions[i]).squaredNorm();
    if (result.isOutlier[i]) {
      ++outliers;
      outlierSquares += squared;
    } else {
      inlierSquares += squared;
    }
  }
  checkWithinFiveStandardErrors(static_cast<double>(outliers) / n, p, std::sqrt(p * (1 - p) / n));
  const double outlierCount = static_cast<double>(outliers), inlierCount = n - outlierCount;
  const double outlierVariance = positionSigma * positionSigma + outlierSigma * outlierSigma;
  const double inlierVariance = positionSigma * positionSigma;
  checkWithinFiveStandardErrors(outlierSquares / (3 * outlierCount), outlierVariance,
                                outlierVariance * std::sqrt(2 / (3 * outlierCount)));
  checkWithinFiveStandardErrors(inlierSquares / (3 * inlierCount), inlierVariance,
                                inlierVariance * std::sqrt(2 / (3 * inlierCount)));
}

TEST_CASE("each perturbation's realisation depends only on (seed, i)", "[noise]") {
  // Common random numbers (noise.hpp): doubling σ doubles each displacement
  // (to the rounding of p + σz - p, ~1e-16), and switching the other
  // perturbations on leaves the positions of inliers as they were.
  const NoiseResult single = noisy({.positionSigma = 0.005, .seed = 9});
  const NoiseResult twice = noisy({.positionSigma = 0.01, .seed = 9});
  const NoiseResult everything = noisy({.positionSigma = 0.005,
                                        .normalSigma = 0.1,
                                        .flipProbability = 0.5,
                                        .outlierProbability = 0.1,
                                        .outlierSigma = 0.1,
                                        .seed = 9});
  double worst = 0;
  bool inliersUnchanged = true;
  for (std::size_t i = 0; i < kCount; ++i) {
    const Vec3& p = cleanSphere().positions[i];
    worst = std::max(worst, ((twice.positions[i] - p) - 2 * (single.positions[i] - p)).norm());
    if (!everything.isOutlier[i])
      inliersUnchanged = inliersUnchanged && everything.positions[i] == single.positions[i];
  }
  CHECK(worst < 1e-15);
  CHECK(inliersUnchanged);
}

TEST_CASE("addNoise is deterministic across thread counts and seeds", "[noise]") {
  const NoiseOptions options{.positionSigma = 0.01,
                             .normalSigma = 0.05,
                             .flipProbability = 0.1,
                             .outlierProbability = 0.05,
                             .outlierSigma = 0.15,
                             .seed = 17};
  NoiseResult oneThread, twoThreads;
  tbb::task_arena(1).execute([&] { oneThread = noisy(options); });
  tbb::task_arena(2).execute([&] { twoThreads = noisy(options); });
  CHECK(sameBits(oneThread, twoThreads));
  CHECK(sameBits(oneThread, noisy(options)));

  NoiseOptions reseeded = options;
  reseeded.seed = 18;
  const NoiseResult other = noisy(reseeded);
  std::size_t equalPositions = 0;
  for (std::size_t i = 0; i < kCount; ++i)
    if (other.positions[i] == oneThread.positions[i]) ++equalPositions;
  CHECK(equalPositions == 0);

  // Noise seeded like the sampler is still independent of it: the noise
  // stream is derived from the seed, so point i does not reuse the stream
  // that placed it. With seed 11 (the sphere's), the z displacement is
  // uncorrelated with z: E[d_z z] = 0 with SD σ sqrt(E z^2) = σ/sqrt(3), SE σ/sqrt(3N).
  const double sigma = 0.01;
  const NoiseResult sameSeed = noisy({.positionSigma = sigma, .seed = 11});
  double sumProducts = 0;
  for (std::size_t i = 0; i < kCount; ++i) {
    const Vec3& p = cleanSphere().positions[i];
    sumProducts += (sameSeed.positions[i] - p).z() * p.z();
  }
  checkWithinFiveStandardErrors(sumProducts / static_cast<double>(kCount), 0,
                                sigma / std::sqrt(3.0 * static_cast<double>(kCount)));

  std::atomic<std::size_t> done{0};
  pcflow::addNoise(cleanSphere().positions, {}, options, [&](std::size_t items) { done += items; });
  CHECK(done == kCount);
}

TEST_CASE("invalid noise options are rejected with a clear message", "[noise]") {
  const std::vector<Vec3> positions(4, Vec3::Zero());
  const std::vector<Vec3> normals(4, Vec3::UnitZ());
  const auto rejects = [&](const NoiseOptions& options, const std::string& message) {
    CHECK_THROWS_MATCHES(pcflow::addNoise(positions, normals, options), std::invalid_argument,
                         Catch::Matchers::Message(message));
  };
  rejects({.positionSigma = -0.1},
          "addNoise: positionSigma must be a finite number >= 0 (absolute units), got -0.100000");
  CHECK_THROWS_AS(pcflow::addNoise(positions, normals, {.normalSigma = -1}), std::invalid_argument);
  CHECK_THROWS_AS(pcflow::addNoise(positions, normals,
                                   {.outlierSigma = std::numeric_limits<double>::infinity()}),
                  std::invalid_argument);
  CHECK_THROWS_AS(pcflow::addNoise(positions, normals, {.normalSigma = std::nan("")}),
                  std::invalid_argument);
  rejects({.flipProbability = 1.5}, "addNoise: flipProbability must lie in [0, 1], got 1.500000");
  CHECK_THROWS_AS(pcflow::addNoise(positions, normals, {.flipProbability = -0.01}),
                  std::invalid_argument);
  CHECK_THROWS_AS(pcflow::addNoise(positions, normals, {.outlierProbability = std::nan("")}),
                  std::invalid_argument);
  CHECK_THROWS_WITH(pcflow::addNoise(positions, std::vector<Vec3>(3, Vec3::UnitZ()), {}),
                    "addNoise: got 3 normals for 4 points (give one per point, or none)");
  // The boundaries are valid: probability exactly 0 or 1, sigma 0.
  const NoiseResult allFlipped = pcflow::addNoise(positions, normals, {.flipProbability = 1});
  CHECK(allFlipped.normals == std::vector<Vec3>(4, -Vec3::UnitZ()));
}

TEST_CASE("position noise along the normal moves each point by N(0, σ^2) along its unit normal", "[noise]") {
  // d = p' - p = σ z n with z ~ N(0, 1): no tangential part, d.n has SD σ.
  // It draws the deviates isotropic noise draws: z is the x deviate there.
  const double sigma = 0.01, n = static_cast<double>(kCount);
  const NoiseResult along =
      noisy({.positionSigma = sigma, .positionDirection = pcflow::NoiseDirection::normal, .seed = 1});
  const NoiseResult isotropic = noisy({.positionSigma = sigma, .seed = 1});
  double sumSquares = 0, largestTangential = 0, largestDeviateGap = 0;
  for (std::size_t i = 0; i < kCount; ++i) {
    const Vec3& normal = cleanSphere().normal[i];
    const Vec3 d = along.positions[i] - cleanSphere().positions[i];
    const double normalPart = d.dot(normal);
    sumSquares += normalPart * normalPart;
    largestTangential = std::max(largestTangential, (d - normalPart * normal).norm());
    const double isotropicX = isotropic.positions[i].x() - cleanSphere().positions[i].x();
    largestDeviateGap = std::max(largestDeviateGap, std::abs(normalPart - isotropicX));
  }
  CHECK(largestTangential < 1e-15);
  CHECK(largestDeviateGap < 1e-15);
  checkWithinFiveStandardErrors(sumSquares / n, sigma * sigma, sigma * sigma * std::sqrt(2 / n));
  CHECK(sameBits(along.normals, cleanSphere().normal));

  // Non-unit normals give the same direction.
  std::vector<Vec3> scaled = cleanSphere().normal;
  for (Vec3& normal : scaled) normal *= 3;
  const NoiseResult fromScaled = pcflow::addNoise(
      cleanSphere().positions, scaled,
      {.positionSigma = sigma, .positionDirection = pcflow::NoiseDirection::normal, .seed = 1});
  for (std::size_t i = 0; i < kCount; i += 997)
    CHECK((fromScaled.positions[i] - along.positions[i]).norm() < 1e-15);
}

TEST_CASE("position noise along the normal needs a nonzero finite normal at every point", "[noise]") {
  const std::vector<Vec3> positions(4, Vec3::Zero());
  std::vector<Vec3> normals(4, Vec3::UnitZ());
  const NoiseOptions options{.positionSigma = 0.1, .positionDirection = pcflow::NoiseDirection::normal};
  CHECK_THROWS_WITH(pcflow::addNoise(positions, {}, options),
                    "addNoise: position noise along the normal needs one normal per point, got none");
  normals[2] = Vec3::Zero();
  CHECK_THROWS_WITH(pcflow::addNoise(positions, normals, options),
                    "addNoise: position noise along the normal needs a nonzero finite normal; point 2 has none");
  normals[2] = Vec3(std::nan(""), 0, 1);
  CHECK_THROWS_AS(pcflow::addNoise(positions, normals, options), std::invalid_argument);
  // Without position noise there is nothing to direct: no normals needed.
  CHECK(pcflow::addNoise(positions, {}, {.positionDirection = pcflow::NoiseDirection::normal}).positions == positions);
  CHECK(pcflow::parseNoiseDirection("normal") == pcflow::NoiseDirection::normal);
  CHECK_THROWS_WITH(pcflow::parseNoiseDirection("radial"),
                    "unknown noise direction 'radial' (expected isotropic or normal)");
}
