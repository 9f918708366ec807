// Scale-space orientation (Digne, Morel et al. §4, Algorithms 1 and 2):
// orient the normals of a smoothed copy of the cloud, where the surface is
// calm enough for propagation to be safe, then carry the signs back to the
// raw normals.
//
//   1. smooth: projectionFilter(points, r, iterations);
//   2. on the smoothed points, PCA normals over B(p, r);
//   3. seed: the point of least surface variation (a flat area), normal +z;
//      then Algorithm 1 for each point taken from a queue: with n̄ the unit
//      mean of its oriented neighbors' normals in B(p, r), orient n(p) along
//      n̄ when (n̄ . n)^2 > t, and queue its unoriented neighbors. When the
//      queue runs dry, the flattest point with no oriented neighbor seeds
//      the next region (a part the balls do not connect);
//   4. Algorithm 2, steps 8-12: while unoriented points remain and the last
//      round oriented some, r <- alpha r and try each of them again (at
//      most maxGrowth rounds);
//   5. back at scale 0: each raw normal takes the sign that agrees with its
//      point's smoothed normal.
// Points still unoriented after step 4 (isolated ones) keep their raw
// normal and are counted. Sequential propagation in index order:
// deterministic.
#pragma once
#include <cstddef>
#include <span>

#include "pcflow/geometry/normals/orientation.hpp"

namespace pcflow {

struct ScaleSpaceOptions {
  double radius = 0;           // r: the smoothing and propagation radius
  std::size_t iterations = 4;  // projection steps
  double threshold = 0.7;      // t in (0, 1)
  double alpha = 1.5;          // radius growth, > 1
  std::size_t maxGrowth = 8;   // rounds of step 4 at most
  // Each ball keeps at most this many points, the nearest, so that the dense
  // parts of a scan (near the scanner) cost what the others do.
  std::size_t maxNeighbors = 128;
};

// std::invalid_argument for sizes that disagree or options out of range.
// Progress counts (iterations + 3) n items (orientByScaleSpaceWork): n for
// each projection step, for the balls, for their normals, and for the
// propagation (steps 3-4: each point as it is oriented, the rest at the end).
Orientation orientByScaleSpace(Positions points, std::span<const Vec3> normals, const ScaleSpaceOptions& options,
                               const ProgressFn& progress = {});
inline std::size_t orientByScaleSpaceWork(std::size_t pointCount, const ScaleSpaceOptions& options) {
  return (options.iterations + 3) * pointCount;
}

}  // namespace pcflow
