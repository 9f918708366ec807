#include "pcflow/geometry/sampling/noise.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/random.hpp"

namespace pcflow {
namespace {

// deriveSeed purpose tag: "noise" in ASCII.
constexpr std::uint64_t kNoiseSeedPurpose = 0x6E6F697365ULL;

void requireSigma(double value, const char* name) {
  if (!(value >= 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("addNoise: ") + name +
                                " must be a finite number >= 0 (absolute units), got " +
                                std::to_string(value));
}

void requireProbability(double value, const char* name) {
  if (!(value >= 0 && value <= 1))
    throw std::invalid_argument(std::string("addNoise: ") + name + " must lie in [0, 1], got " +
                                std::to_string(value));
}

// With direction normal, each point's unit normal; std::invalid_argument
// where there is none.
std::vector<Vec3> unitDirections(Positions positions, std::span<const Vec3> normals) {
  if (normals.empty())
    throw std::invalid_argument("addNoise: position noise along the normal needs one normal per point, got none");
  std::vector<Vec3> directions(positions.size());
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const double length = normals[i].norm();
    if (!(length > 0) || !std::isfinite(length))
      throw std::invalid_argument("addNoise: position noise along the normal needs a nonzero finite normal; point " +
                                  std::to_string(i) + " has none");
    directions[i] = normals[i] / length;
  }
  return directions;
}

Vec3 gaussianVector(Random& rng) {
  const double x = rng.normal();
  const double y = rng.normal();
  const double z = rng.normal();
  return {x, y, z};
}

}  // namespace

NoiseDirection parseNoiseDirection(std::string_view name) {
  if (name == "isotropic") return NoiseDirection::isotropic;
  if (name == "normal") return NoiseDirection::normal;
  throw std::invalid_argument("unknown noise direction '" + std::string(name) + "' (expected isotropic or normal)");
}

NoiseResult addNoise(Positions positions, std::span<const Vec3> normals,
                     const NoiseOptions& options, const ProgressFn& progress) {
  requireSigma(options.positionSigma, "positionSigma");
  requireSigma(options.normalSigma, "normalSigma");
  requireSigma(options.outlierSigma, "outlierSigma");
  requireProbability(options.flipProbability, "flipProbability");
  requireProbability(options.outlierProbability, "outlierProbability");
  const std::size_t count = positions.size();
  const bool hasNormals = !normals.empty();
  if (hasNormals && normals.size() != count)
    throw std::invalid_argument("addNoise: got " + std::to_string(normals.size()) +
                                " normals for " + std::to_string(count) +
                                " points (give one per point, or none)");

  const bool alongNormal = options.positionDirection == NoiseDirection::normal && options.positionSigma > 0;
  const std::vector<Vec3> directions = alongNormal ? unitDirections(positions, normals) : std::vector<Vec3>();

  NoiseResult result;
  result.positions.resize(count);
  if (hasNormals) result.normals.resize(count);
  result.isOutlier.assign(count, 0);

  const std::uint64_t seed = deriveSeed(options.seed, kNoiseSeedPurpose);
  parallelFor(
      count,
      [&](std::size_t i) {
        Random rng(seed, i);
        // All deviates are drawn, in a fixed order, whatever the options
        // (see the header: common random numbers across a noise sweep).
        const Vec3 positionDeviate = gaussianVector(rng);
        const Vec3 normalDeviate = gaussianVector(rng);
        const bool flip = rng.bernoulli(options.flipProbability);
        const bool outlier = rng.bernoulli(options.outlierProbability);
        const Vec3 outlierDeviate = gaussianVector(rng);

        // Zero sigmas add nothing at all (not 0 · z, which would turn -0.0
        // into +0.0), so zero options are the identity bit for bit.
        Vec3 position = positions[i];
        if (alongNormal)
          position += (options.positionSigma * positionDeviate.x()) * directions[i];
        else if (options.positionSigma > 0)
          position += options.positionSigma * positionDeviate;
        if (outlier && options.outlierSigma > 0) position += options.outlierSigma * outlierDeviate;
        result.positions[i] = position;
        result.isOutlier[i] = outlier ? 1 : 0;

        if (!hasNormals) return;
        Vec3 normal = normals[i];
        if (options.normalSigma > 0) {
          const Vec3 perturbed = normal + options.normalSigma * normalDeviate;
          const double length = perturbed.norm();
          // length = 0 has probability 0; the normal is then kept as it was.
          if (length > 0) normal = perturbed / length;
        }
        if (flip) normal = -normal;
        result.normals[i] = normal;
      },
      progress);
  return result;
}

}  // namespace pcflow
