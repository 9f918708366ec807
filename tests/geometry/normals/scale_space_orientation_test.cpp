// orientByScaleSpace (Digne et al. Algorithms 1-2) and projectionFilter: the
// filter moves a sphere's points inward by about H r^2 / 4, and orienting a
// smoothed copy gets the signs of noisy PCA normals right at least as often
// as a spanning tree on the raw normals.
#include <catch2/catch.hpp>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/normals/pca_frames.hpp"
#include "pcflow/geometry/smoothing/projection_filter.hpp"
#include "pcflow/geometry/normals/scale_space_orientation.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"

using namespace pcflow;

namespace {

// The larger of the agreements with the truth and with its negation: the
// sign is defined up to one global flip.
double agreement(const std::vector<Vec3>& normals, const std::vector<Vec3>& truth) {
  std::size_t agree = 0;
  for (std::size_t i = 0; i < normals.size(); ++i) agree += normals[i].dot(truth[i]) > 0 ? 1 : 0;
  const double fraction = static_cast<double>(agree) / static_cast<double>(normals.size());
  return std::max(fraction, 1 - fraction);
}

}  // namespace

TEST_CASE("projectionFilter moves a sphere's points inward by about r^2 / (4 R)", "[orientation]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 20000, .seed = 1});
  const double r = 0.2;
  const std::vector<Vec3> moved = projectionFilter(sphere.positions, r, 1);
  double mean = 0;
  for (const Vec3& p : moved) mean += 1 - p.norm();
  mean /= static_cast<double>(moved.size());
  // Digne Thm 2: a step moves a point by H r^2 / 4 along the normal; on the
  // unit sphere (|H| = 1, as the paper's H counts) that is r^2 / 4 inward
  CHECK(mean == Approx(r * r / 4).epsilon(0.1));
}

TEST_CASE("orientByScaleSpace orients noisy PCA normals at least as well as the spanning tree", "[orientation]") {
  for (Shape shape : {Shape::sphere, Shape::torus, Shape::ellipsoid}) {
    const SampledShape sample = sampleShape({.shape = shape, .count = 20000, .seed = 2});
    const double diagonal = boundingBoxDiagonal(sample.positions);
    for (double sigma : {0.0025, 0.005}) {
      std::vector<Vec3> noisy = sample.positions;
      for (std::size_t i = 0; i < noisy.size(); ++i) {
        Random r(3, i);
        noisy[i] += sigma * diagonal * Vec3(r.normal(), r.normal(), r.normal());
      }
      const NeighborLists knn = knnAll(noisy, {.k = 16});
      const PcaFrames frames = pcaFrames(noisy, knn);
      const double radius = radiusForNeighbors(estimateSpacing(noisy), 60);
      const Orientation mst = orientByMst(noisy, frames.normal, knn);
      const Orientation scale = orientByScaleSpace(noisy, frames.normal, {.radius = radius});
      const double tree = agreement(mst.normals, sample.normal), smoothed = agreement(scale.normals, sample.normal);
      INFO(shapeName(shape) << " sigma " << sigma << ": mst " << tree << ", scale space " << smoothed);
      // measured at 20k points: scale space 1 at 0.25%, 0.9994-0.9999 at 0.5%
      // (mst 0.9962-0.998 there)
      CHECK(smoothed >= (sigma < 0.004 ? 0.9999 : 0.999));
      CHECK(smoothed >= tree);
      CHECK(scale.unoriented == 0);
    }
  }
}
