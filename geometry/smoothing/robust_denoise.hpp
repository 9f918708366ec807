// Feature-preserving denoising by the robust smoothing operator
// Q(r) = r + t n (Mederos, Velho & de Figueiredo 2003, "Point cloud
// denoising", §3, Algorithm 3.1): the RobustDenoise node's algorithm.
//
// Each point r moves along n by t, where (n, t) minimises the M-estimator
// (1), f(n, t) = sum g(n.(q - r) - t) w(|q - r|) over r's neighbors q (see
// geometry/normals/robust_normal.hpp for g, w and the t = 0 normal).
// Algorithm 3.1 alternates from t_0 = 0:
//   i)  n_{k+1} minimises f(., t_k): for k = 0 the robust normal (eq. 5);
//       after that Newton's method on S^2 (Algorithm 4.1) from n_k, since
//       with t != 0 the Lagrange condition, M_t(n) n - t sum Psi_g Psi_w d =
//       lambda n, is no longer an eigenproblem;
//  ii)  t_{k+1} minimises f(n_{k+1}, .): the fixed point of eq. 7 from t_k;
// until t changes by less than the tolerance. One alternation with one step
// of eq. 7 from t_0 = 0 is Fleishman et al.'s bilateral filter (the remark
// after eq. 7).
#pragma once
#include <cstddef>
#include <string_view>
#include <vector>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

enum class DenoiseMethod {
  mederos,    // Algorithm 3.1 iterated to convergence
  fleishman,  // one alternation, one step of eq. 7 from t_0 = 0 (Fleishman et al. 2003)
};

// "mederos" or "fleishman"; std::invalid_argument naming both otherwise.
DenoiseMethod parseDenoiseMethod(std::string_view name);

struct RobustDenoiseOptions {
  DenoiseMethod method = DenoiseMethod::mederos;
  double sigmaG = 0;  // as RobustNormalOptions: must be set, positive and finite
  double sigmaW = 0;  // as RobustNormalOptions: must be set, positive and finite
  // mederos: Algorithm 3.1, and each eq. 7 iteration within it, stop once t
  // moves by less than this length. Must be set: positive and finite.
  double tolerance = 0;
  // mederos: alternations of Algorithm 3.1 at most, and eq. 7 steps at most
  // within each. At least 1.
  int maxIterations = 20;
  // Eq. 5 solves for the first normal (RobustNormalOptions::iterations).
  int normalIterations = 5;
  // The first normal also from the half-neighborhood starts, keeping the
  // lowest F (RobustNormalOptions::splitStarts): what keeps sharp edges.
  bool splitStarts = false;
  // The whole filter this many times. Pass 1 uses the given neighbor lists;
  // each later pass grows fresh ones on the positions the pass before made
  // (radius sigma_w, kSeed steps: §3, geometry/neighborhoods/grown_neighborhoods.hpp).
  int passes = 1;
  // At least 1. On a cloud of n <= kSeed points the steps go to all n - 1
  // others, which is what a larger kSeed would give there.
  std::size_t kSeed = 8;
  // Later passes: > 0 keeps that many of each grown neighborhood, the
  // nearest (GrownOptions::maxNeighbors); 0 keeps them all.
  std::size_t maxNeighbors = 0;
};

// One entry per point.
struct RobustDenoised {
  std::vector<Vec3> position;
  // The total signed move: |position - input position|, with the sign of
  // (position - input position) . normal. After one pass that is t, and
  // position = input + displacement * normal; after several, the move's
  // length (each pass moves along its own normal).
  std::vector<double> displacement;
  // The last pass's n: unit, unoriented. Where the last pass could not
  // place the point but an earlier one did, that earlier pass's n (status
  // unstable); zero where no pass placed it (status undefined: the point
  // never moved).
  std::vector<Vec3> normal;
  // The last pass's neighborhood, graded as RobustNeighborhood::robustNormal;
  // unstable where only an earlier pass placed the point, undefined where
  // none did.
  std::vector<FitStatus> status;
  // Per pass, the points whose neighborhood was undefined (fewer than 3
  // neighbors, or degenerate): those stayed where they were in that pass.
  std::vector<std::size_t> unmoved;
};

// Every point's new position, each computed from the positions its pass
// started with (never from points already moved in the pass), so the result
// is independent of the order and bit-identical at any thread count.
// Progress counts points: n per pass, and n for each of the passes - 1
// neighborhood rebuilds. std::invalid_argument for the inputs
// checkRobustInputs rejects, a tolerance that is not positive and finite,
// maxIterations, normalIterations or passes below 1, or kSeed 0 when
// passes > 1.
RobustDenoised robustDenoise(Positions points, const NeighborLists& neighbors, const RobustDenoiseOptions& options,
                             const ProgressFn& progress = {});

}  // namespace pcflow
