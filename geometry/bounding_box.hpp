// Axis-aligned bounding box of a cloud, and its diagonal: the length that
// "fraction of the diagonal" parameters (noise sigmas, radii in the survey's
// experiments) are multiples of.
#pragma once
#include <limits>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct BoundingBox {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  // True for the box of no points (min > max); its diagonal is 0.
  bool empty() const { return (min.array() > max.array()).any(); }
};

// Componentwise min and max of the positions; the empty box (min = +inf,
// max = -inf) for no positions. NaN coordinates are skipped.
BoundingBox boundingBox(Positions positions);

// |max - min| of boundingBox(positions); 0 for no positions.
double boundingBoxDiagonal(Positions positions);

}  // namespace pcflow
