// Mean curvature motion on a raw point set (Digne, Morel et al., "Scale space
// meshing of raw data point sets", §2, Theorem 2): each step projects every
// point onto the regression plane of its neighbors within radius r,
//   p <- p - ((p - c) . n) n,    c, n: centroid and normal of PCA on B(p, r),
// which moves it by H r^2 / 4 along the normal (H the mean curvature).
// Points keep their index, so anything computed on the smoothed cloud
// transports back to the raw one (BackTrack).
#pragma once
#include <cstddef>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// `iterations` steps; a point whose ball holds fewer than 3 points, or whose
// neighbors are collinear, stays where it is for that step. Parallel and
// deterministic. std::invalid_argument for a radius that is not positive and
// finite, or a non-finite point.
// maxNeighbors > 0: each ball keeps only its nearest that many. Progress
// counts points, n per step (iterations * n in all).
std::vector<Vec3> projectionFilter(Positions points, double radius, std::size_t iterations,
                                   std::size_t maxNeighbors = 0, const ProgressFn& progress = {});

}  // namespace pcflow
