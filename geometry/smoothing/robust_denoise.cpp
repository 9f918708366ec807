#include "pcflow/geometry/smoothing/robust_denoise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"
#include "pcflow/geometry/normals/robust_normal.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {
namespace {

void checkOptions(const RobustDenoiseOptions& options) {
  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("robust denoise: the tolerance must be a positive finite length, got " +
                                std::to_string(options.tolerance));
  if (options.maxIterations < 1)
    throw std::invalid_argument("robust denoise: max_iterations must be 1 or more, got " +
                                std::to_string(options.maxIterations));
  if (options.normalIterations < 1)
    throw std::invalid_argument("robust denoise: the normal's iterations must be 1 or more, got " +
                                std::to_string(options.normalIterations));
  if (options.passes < 1)
    throw std::invalid_argument("robust denoise: passes must be 1 or more, got " + std::to_string(options.passes));
  if (options.passes > 1 && options.kSeed == 0)
    throw std::invalid_argument("robust denoise: the passes after the first grow neighborhoods by steps to k_seed "
                                "nearest neighbors, which must be 1 or more, got 0");
}

// Algorithm 3.1 at one point; the status of its neighborhood. Where that is
// undefined, r stays and the normal is zero.
FitStatus denoisePoint(const RobustNeighborhood& hood, const Vec3& r, const RobustDenoiseOptions& options,
                       const RobustNormalOptions& normalOptions, Vec3& position, Vec3& normal) {
  Vec3 n;
  const FitStatus status = hood.robustNormal(normalOptions, n);  // i) with t_0 = 0
  position = r;
  normal = n;
  if (status == FitStatus::undefined) return status;
  double t = 0;
  if (options.method == DenoiseMethod::fleishman) {
    t = hood.heightStep(n, 0);  // eq. 7, one step from t_0 = 0: Fleishman's filter
  } else {
    for (int k = 0; k < options.maxIterations; ++k) {
      if (k > 0) n = hood.newtonNormal(n, t, normalOptions.newtonIterations, normalOptions.angleTolerance);  // i)
      const double next = hood.robustHeight(n, t, options.tolerance, options.maxIterations);             // ii)
      const bool settled = std::abs(next - t) < options.tolerance;
      t = next;
      if (settled) break;
    }
  }
  position = r + t * n;  // Q(r) = r + t n
  normal = n;
  return status;
}

}  // namespace

DenoiseMethod parseDenoiseMethod(std::string_view name) {
  if (name == "mederos") return DenoiseMethod::mederos;
  if (name == "fleishman") return DenoiseMethod::fleishman;
  throw std::invalid_argument("unknown denoising method \"" + std::string(name) +
                              "\"; valid methods are mederos, fleishman");
}

RobustDenoised robustDenoise(Positions points, const NeighborLists& neighbors, const RobustDenoiseOptions& options,
                             const ProgressFn& progress) {
  checkRobustInputs("robust denoise", points, neighbors, options.sigmaG, options.sigmaW);
  const std::size_t n = points.size();
  checkOptions(options);
  const RobustNormalOptions normalOptions{.sigmaG = options.sigmaG,
                                          .sigmaW = options.sigmaW,
                                          .iterations = options.normalIterations,
                                          .splitStarts = options.splitStarts};
  // a cloud's n - 1 other points are all the nearest neighbors there are
  const std::size_t kSeed = std::min(options.kSeed, n - 1);

  RobustDenoised result;
  result.normal.assign(n, Vec3::Zero());
  result.status.assign(n, FitStatus::undefined);
  std::vector<Vec3> current(points.begin(), points.end());
  std::vector<Vec3> next(n);
  std::vector<Vec3> passNormal(n);
  std::vector<FitStatus> passStatus(n);
  NeighborLists grown;
  for (int pass = 0; pass < options.passes; ++pass) {
    if (pass > 0)
      grown = grownAll(current,
                       {.radius = options.sigmaW, .kSeed = kSeed, .maxNeighbors = options.maxNeighbors,
                        .includeSelf = true},
                       progress);
    const NeighborLists& lists = pass == 0 ? neighbors : grown;
    // reads `current` only, writes `next`: no point sees another's move
    parallelFor(
        n,
        [&](std::size_t i) {
          thread_local RobustNeighborhood hood;
          hood.init(current[i], options.sigmaG, options.sigmaW);
          for (Index j : lists.of(i)) hood.add(current[j]);
          passStatus[i] = denoisePoint(hood, current[i], options, normalOptions, next[i], passNormal[i]);
        },
        progress);
    std::size_t unmoved = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (passStatus[i] != FitStatus::undefined) {
        result.status[i] = passStatus[i];
        result.normal[i] = passNormal[i];
      } else {
        ++unmoved;
        // moved by an earlier pass, not by this one: keep that pass's
        // normal, and say the point's last pass could not place it
        if (result.status[i] != FitStatus::undefined) result.status[i] = FitStatus::unstable;
      }
    }
    result.unmoved.push_back(unmoved);
    current.swap(next);
  }

  result.displacement.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 move = current[i] - points[i];
    result.displacement[i] = move.dot(result.normal[i]) < 0 ? -move.norm() : move.norm();
  }
  result.position = std::move(current);
  return result;
}

}  // namespace pcflow
