// The perturbation models of the survey's robustness experiments (§6.2) on
// plain arrays: Gaussian position noise, Gaussian normal noise, normal
// flips, and outliers with an extra Gaussian displacement.
//
//   const double diagonal = boundingBoxDiagonal(points);
//   NoiseResult noisy = addNoise(points, normals, {.positionSigma = 0.005 * diagonal, .seed = 3});
//
// Per point i, in this order: p += σ_p z_p (isotropic) or p += σ_p z n
// (along the normal: z the first coordinate of z_p, n the point's unit
// normal); if outlier (probability
// outlierProbability) p += σ_o z_o; n ← (n + σ_n z_n) / |n + σ_n z_n|; with
// probability flipProbability n ← -n; the z are independent N(0, I_3).
// (The survey's σ_n = 0.025 ... 0.15 give a mean angular deviation of
// σ_n sqrt(π/2): its 1.79° ... 10.77°.)
//
// Determinism: point i draws from Random(deriveSeed(seed, "noise" tag), i)
// alone (a seed derived from `seed`, so that sampling and noise run with the
// same user seed stay independent), at any thread count. Every point draws
// all its deviates whatever the options, so each perturbation's realisation
// depends only on (seed, i): doubling positionSigma doubles every
// displacement exactly, and turning on flips leaves the position noise as it
// was (common random numbers across a noise sweep).
#pragma once
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// Where position noise goes: N(0, σ^2) on each coordinate (isotropic), or
// N(0, σ^2) times the point's unit normal (along the normal: the noise of the
// Mederos et al. 2003 figures, and of scanners measuring depth along the
// surface normal).
enum class NoiseDirection { isotropic, normal };

// "isotropic" or "normal"; std::invalid_argument naming both otherwise.
NoiseDirection parseNoiseDirection(std::string_view name);

struct NoiseOptions {
  double positionSigma = 0;       // absolute units: N(0, σ^2) added to each coordinate,
                                  // or along the normal (positionDirection)
  NoiseDirection positionDirection = NoiseDirection::isotropic;
  double normalSigma = 0;         // N(0, σ^2) added to each coordinate of the unit normal,
                                  // which is then renormalised
  double flipProbability = 0;     // probability that a normal is negated
  double outlierProbability = 0;  // probability that a point becomes an outlier
  double outlierSigma = 0;        // absolute: extra N(0, σ^2) per coordinate of outliers
  std::uint64_t seed = 0;
};

struct NoiseResult {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;            // empty when no normals were given
  std::vector<std::uint8_t> isOutlier;  // 1 for outliers, 0 otherwise; one per point
};

// Perturbs positions (and normals, when given: empty or one per point) in
// parallel; progress receives the number of points finished. All-zero
// options return the input bit for bit. With positionDirection normal, point
// i moves along normals[i] / |normals[i]| (the normals before any normal
// noise), drawing the same deviates as isotropic noise, so that switching
// direction changes nothing else. Throws std::invalid_argument for a
// negative or non-finite sigma, a probability outside [0, 1], a normals
// array whose size is neither 0 nor positions.size(), or, with direction
// normal and positionSigma > 0, no normals or a zero or non-finite one.
NoiseResult addNoise(Positions positions, std::span<const Vec3> normals,
                     const NoiseOptions& options, const ProgressFn& progress = {});

}  // namespace pcflow
