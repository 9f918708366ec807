#include "pcflow/geometry/normals/normal_transport.hpp"

#include <stdexcept>
#include <string>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/geometry/normals/pca_frames.hpp"

namespace pcflow {

TransportedNormals transportNormals(Positions points, double radius, std::span<const Vec3> reference,
                                    const ProgressFn& progress) {
  if (reference.size() != points.size())
    throw std::invalid_argument("normal transport: " + std::to_string(reference.size()) + " reference normals for " +
                                std::to_string(points.size()) + " points");
  const NeighborLists balls = radiusAll(points, radius, 0, true, progress);
  PcaFrames frames = pcaFrames(points, balls, {.tangentFrames = false}, progress);
  TransportedNormals transported;
  transported.normal = std::move(frames.normal);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (frames.status[i] == FitStatus::undefined) {
      transported.normal[i] = reference[i];
      ++transported.kept;
    }
  // §4: "the chosen orientation is the one which has positive scalar product with the previous normals"
  orientLike(transported.normal, {}, reference);
  return transported;
}

}  // namespace pcflow
