#include "pcflow/geometry/normals/pca_frames.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/neighborhoods/neighborhood_weights.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {
namespace {

void checkInputs(Positions points, const NeighborLists& neighbors, const PcaFrameOptions& options) {
  if (!(options.radius >= 0) || !std::isfinite(options.radius))
    throw std::invalid_argument("PCA frames: the radius must be 0 (each neighborhood's own) or a "
                                "positive finite number, got " +
                                std::to_string(options.radius));
  checkNeighborLists("PCA frames", neighbors, points.size());
}

}  // namespace

PcaFrames pcaFrames(Positions points, const NeighborLists& neighbors,
                    const PcaFrameOptions& options, const ProgressFn& progress) {
  checkInputs(points, neighbors, options);
  const std::size_t n = points.size();
  PcaFrames frames;
  frames.normal.resize(n);
  frames.surfaceVariation.resize(n);
  if (options.tangentFrames) {
    frames.centroid.resize(n);
    frames.tangent.resize(n);
    frames.bitangent.resize(n);
    frames.eigenvalues.resize(n);
  }
  frames.status.resize(n);

  parallelFor(
      n,
      [&](std::size_t i) {
        const std::span<const Index> nbrs = neighbors.of(i);
        const Vec3& query = points[i];
        thread_local std::vector<double> weights;
        neighborhoodWeights(points, nbrs, query, options.kernel, options.radius, weights);
        PlaneFit fit;
        fit.init(query);
        for (std::size_t j = 0; j < nbrs.size(); ++j) fit.add(points[nbrs[j]], weights[j]);
        frames.status[i] = fit.finalize();
        frames.normal[i] = fit.normal();
        frames.surfaceVariation[i] = fit.surfaceVariation();
        if (!options.tangentFrames) return;
        frames.centroid[i] = fit.centroid();
        frames.tangent[i] = fit.tangent();
        frames.bitangent[i] = fit.bitangent();
        frames.eigenvalues[i] = fit.eigenvalues();
      },
      progress);
  return frames;
}

}  // namespace pcflow
