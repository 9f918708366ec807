#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using pcflow::Vec3;

// Tagged [noise]: the box diagonal is what noise levels are fractions of.
TEST_CASE("bounding box and diagonal of a few points", "[noise][bounding_box]") {
  const std::vector<Vec3> points = {{1, 2, 3}, {-1, 5, 0}, {0.5, -2, 7}};
  const pcflow::BoundingBox box = pcflow::boundingBox(points);
  CHECK(box.min == Vec3(-1, -2, 0));
  CHECK(box.max == Vec3(1, 5, 7));
  CHECK_FALSE(box.empty());
  // Extents (2, 7, 7): diagonal sqrt(4 + 49 + 49) = sqrt(102).
  CHECK(pcflow::boundingBoxDiagonal(points) == Approx(std::sqrt(102.0)).epsilon(1e-15));

  const std::vector<Vec3> single = {{4, 5, 6}};
  CHECK(pcflow::boundingBox(single).min == pcflow::boundingBox(single).max);
  CHECK(pcflow::boundingBoxDiagonal(single) == 0);
}

TEST_CASE("the empty cloud has the empty box and diagonal 0, NaN is skipped", "[noise][bounding_box]") {
  const pcflow::BoundingBox empty = pcflow::boundingBox({});
  CHECK(empty.empty());
  CHECK(empty.min.x() == std::numeric_limits<double>::infinity());
  CHECK(empty.max.x() == -std::numeric_limits<double>::infinity());
  CHECK(pcflow::boundingBoxDiagonal({}) == 0);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vec3> withNan = {{nan, 0, 0}, {1, 1, 1}, {2, nan, 3}};
  const pcflow::BoundingBox box = pcflow::boundingBox(withNan);
  CHECK(box.min == Vec3(1, 0, 0));
  CHECK(box.max == Vec3(2, 1, 3));
}

TEST_CASE("the unit sphere's box approaches [-1, 1]^3", "[noise][bounding_box]") {
  // 10^5 area-uniform samples: the cap beyond 1 - ε about each axis holds a
  // fraction ε/2 of the area, so the chance that none of N samples lands
  // within ε = 1e-3 of an extreme is (1 - 5e-4)^N ≈ e^-50.
  const pcflow::SampledShape sphere =
      pcflow::sampleShape({.shape = pcflow::Shape::sphere, .count = 100000, .seed = 3});
  const pcflow::BoundingBox box = pcflow::boundingBox(sphere.positions);
  CHECK((box.max.array() <= 1).all());
  CHECK((box.min.array() >= -1).all());
  CHECK((box.max.array() > 1 - 1e-3).all());
  CHECK((box.min.array() < -1 + 1e-3).all());
  CHECK(pcflow::boundingBoxDiagonal(sphere.positions) == Approx(2 * std::sqrt(3.0)).epsilon(1e-3));
}
