// Per-point PCA frames (survey §4.2.1, eq. 25–28): the PCAFrame node's
// algorithm, a PlaneFit over each point's neighbor list.
#pragma once
#include <cstddef>
#include <vector>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/kernels.hpp"
#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct PcaFrameOptions {
  // Omega of eq. 57; weight of neighbor j of point i: Omega(|p_j - p_i| / radius).
  Kernel kernel = Kernel::constant;
  // Evaluation radius r of eq. 57. 0: each neighborhood's own farthest
  // neighbor distance, which gives the farthest neighbor t = 1 and so weight
  // 0 under every kernel but the constant one. That is eq. 57 as written and
  // is kept: a k-neighborhood then has k - 1 points of positive weight (with
  // includeSelf and k = 6 that is 5, an unstable fit), so ask for one more
  // neighbor with a compact kernel. Neighbors beyond a positive radius get
  // weight 0. Must be >= 0 and finite.
  double radius = 0;
  // Fill centroid, tangent, bitangent and eigenvalues too. false: normal,
  // surface variation and status only, 36 bytes a point instead of 132 (what
  // PCAFrame computes when nothing reads its `frames` output).
  bool tangentFrames = true;
};

// One entry per point; see PlaneFit for each field. Where status is
// undefined, normal, tangent and bitangent are zero vectors. centroid,
// tangent, bitangent and eigenvalues are empty without tangentFrames.
struct PcaFrames {
  std::vector<Vec3> centroid;
  std::vector<Vec3> normal;
  std::vector<Vec3> tangent;
  std::vector<Vec3> bitangent;
  std::vector<Vec3> eigenvalues;  // (lambda0, lambda1, lambda2), increasing
  std::vector<double> surfaceVariation;
  std::vector<FitStatus> status;

  std::size_t size() const { return status.size(); }
};

// The frame of every point from its neighbor list (which is used as is: it
// holds the point itself when built with includeSelf). Parallel, and
// bit-identical at any thread count. Progress counts points.
// std::invalid_argument when the lists do not match the cloud (size, or an
// index out of range) or the radius is negative or not finite.
PcaFrames pcaFrames(Positions points, const NeighborLists& neighbors,
                    const PcaFrameOptions& options = {}, const ProgressFn& progress = {});

}  // namespace pcflow
