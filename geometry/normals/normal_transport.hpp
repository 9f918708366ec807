// Carrying an orientation from one scale to another (Digne et al. §4, the
// last step of Algorithm 2): at the target scale each point's normal is the
// PCA normal of its ball B(p, r) there, with the sign that agrees with the
// normal the point had at the scale it comes from.
#pragma once
#include <span>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct TransportedNormals {
  std::vector<Vec3> normal;  // unit; the reference's where the ball is degenerate
  std::size_t kept = 0;      // points whose ball gave no plane (fewer than 3 points, collinear)
};

// `points`: the positions at the target scale; `reference`: each point's
// oriented normal at the other scale. std::invalid_argument for sizes that
// disagree or a radius that is not positive and finite. Parallel,
// deterministic; progress counts points (2 n: the balls, then the fits).
TransportedNormals transportNormals(Positions points, double radius, std::span<const Vec3> reference,
                                    const ProgressFn& progress = {});

}  // namespace pcflow
