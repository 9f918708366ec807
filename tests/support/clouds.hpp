// Deterministic point sets for geometry tests.
#pragma once
#include <cstddef>
#include <vector>

#include "pcflow/geometry/types.hpp"

namespace pcflow::test {

// Golden-spiral (Fibonacci) points of the sphere of radius `radius`:
// z_i = 1 - (2i + 1)/n (equal-area bands), azimuth i times the golden
// angle pi (3 - sqrt 5).
std::vector<Vec3> fibonacciSphere(std::size_t n, double radius = 1);

}  // namespace pcflow::test
