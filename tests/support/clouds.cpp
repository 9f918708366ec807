#include "support/clouds.hpp"

#include <cmath>
#include <numbers>

namespace pcflow::test {

std::vector<Vec3> fibonacciSphere(std::size_t n, double radius) {
  const double goldenAngle = std::numbers::pi * (3 - std::sqrt(5.0));
  std::vector<Vec3> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1 - (2.0 * double(i) + 1) / double(n);
    const double rho = std::sqrt(1 - z * z);
    const double phi = goldenAngle * double(i);
    points[i] = radius * Vec3(rho * std::cos(phi), rho * std::sin(phi), z);
  }
  return points;
}

}  // namespace pcflow::test
