#include "pcflow/geometry/normals/normal_transport.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/fits/ball_plane_fits.hpp"
#include "pcflow/geometry/normals/orientation.hpp"

namespace pcflow {

TransportedNormals transportNormals(Positions points, double radius, std::span<const Vec3> reference,
                                    const ProgressFn& progress) {
  if (reference.size() != points.size())
    throw std::invalid_argument("normal transport: " + std::to_string(reference.size()) + " reference normals for " +
                                std::to_string(points.size()) + " points");
  const KdTree tree(points, KdTree::defaultLeafSize, progress);
  TransportedNormals transported;
  transported.normal.assign(reference.begin(), reference.end());
  std::vector<std::uint8_t> kept(points.size(), 0);
  forEachBallPlane(tree, radius, 0, {}, [&](Index i, const PlaneFit& fit) {
    if (fit.status() == FitStatus::undefined) kept[i] = 1;
    else transported.normal[i] = fit.normal();
  }, progress);
  for (std::uint8_t k : kept) transported.kept += k;
  // §4: "the chosen orientation is the one which has positive scalar product with the previous normals"
  orientLike(transported.normal, {}, reference);
  return transported;
}

}  // namespace pcflow
