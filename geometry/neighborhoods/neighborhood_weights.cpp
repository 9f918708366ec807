#include "pcflow/geometry/neighborhoods/neighborhood_weights.hpp"

#include <algorithm>

namespace pcflow {

double neighborhoodWeights(Positions points, std::span<const Index> neighbors, const Vec3& query, Kernel kernel,
                           double radius, std::vector<double>& weights) {
  weights.resize(neighbors.size());
  double farthest = 0;
  for (std::size_t j = 0; j < neighbors.size(); ++j) {
    weights[j] = (points[neighbors[j]] - query).norm();  // the distance, for now
    farthest = std::max(farthest, weights[j]);
  }
  const double r = radius > 0 ? radius : farthest;
  for (double& w : weights) w = kernelWeight(kernel, r > 0 ? w / r : 0.0);
  return r;
}

}  // namespace pcflow
