#include "pcflow/geometry/bounding_box.hpp"

#include <cmath>

namespace pcflow {

BoundingBox boundingBox(Positions positions) {
  // Sequential: one pass at memory bandwidth, exact, and min/max do not
  // depend on the order anyway.
  BoundingBox box;
  for (const Vec3& p : positions)
    for (int axis = 0; axis < 3; ++axis) {
      const double value = p[axis];
      // Written as comparisons so that NaN (false in both) is skipped.
      if (value < box.min[axis]) box.min[axis] = value;
      if (value > box.max[axis]) box.max[axis] = value;
    }
  return box;
}

double boundingBoxDiagonal(Positions positions) {
  const BoundingBox box = boundingBox(positions);
  return box.empty() ? 0.0 : (box.max - box.min).norm();
}

}  // namespace pcflow
