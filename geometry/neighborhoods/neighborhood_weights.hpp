// The kernel weight of each neighbor of a query (survey eq. 57): what every
// fit over a neighbor list is fed, computed once here.
#pragma once
#include <span>
#include <vector>

#include "pcflow/geometry/kernels.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// weights[j] = Omega(|p_j - query| / r) for the j-th of `neighbors`, with
// r = radius, or, when radius is 0, the farthest neighbor's distance (which
// gives that neighbor t = 1, so weight 0 under every kernel but the constant
// one: eq. 57 as written). t = d / r is a division, not a product with 1 / r,
// so the farthest neighbor gets t = 1 exactly; when every neighbor sits on
// the query (r = 0), t = 0 for all of them. Returns r.
double neighborhoodWeights(Positions points, std::span<const Index> neighbors, const Vec3& query, Kernel kernel,
                           double radius, std::vector<double>& weights);

}  // namespace pcflow
