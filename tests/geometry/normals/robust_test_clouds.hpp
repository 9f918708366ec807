// Clouds with exact ground truth for the robust normal and denoising tests:
// a noisy plane (noise along its normal) and a noisy cube sampled on its six
// faces, with each point's exact normal and distance to the nearest edge.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "pcflow/geometry/types.hpp"

namespace pcflow::test {

inline double angleDegrees(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * 180 / std::numbers::pi;
}

struct TruthCloud {
  std::vector<Vec3> points;
  std::vector<Vec3> normal;      // the exact unit normal of the surface point each sample came from
  std::vector<double> noise;     // the signed offset along that normal that was added
  std::vector<double> edgeDistance;  // cube: from the sample's surface point to the nearest edge
};

// n uniform points of the square [-halfSide, halfSide]^2 of the plane
// through `centre` with normal rotation * e_z, each moved along the normal
// by N(0, sigma^2). Its spacing is 2 halfSide / sqrt(n).
inline TruthCloud noisyPlane(std::size_t n, double halfSide, double sigma, const Eigen::Matrix3d& rotation,
                             const Vec3& centre, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-halfSide, halfSide);
  std::normal_distribution<double> gauss(0, 1);
  TruthCloud cloud;
  const Vec3 normal = rotation.col(2);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = coordinate(rng), y = coordinate(rng);
    const double offset = sigma > 0 ? sigma * gauss(rng) : 0.0;
    cloud.points.push_back(centre + rotation * Vec3(x, y, 0) + offset * normal);
    cloud.normal.push_back(normal);
    cloud.noise.push_back(offset);
    cloud.edgeDistance.push_back(halfSide - std::max(std::abs(x), std::abs(y)));
  }
  return cloud;
}

// The cube [-halfSide, halfSide]^3: perFace uniform points on each face,
// each moved along its face normal by N(0, sigma^2). Spacing
// 2 halfSide / sqrt(perFace).
inline TruthCloud noisyCube(std::size_t perFace, double halfSide, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-halfSide, halfSide);
  std::normal_distribution<double> gauss(0, 1);
  TruthCloud cloud;
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const double side = face % 2 == 0 ? 1.0 : -1.0;
    const Vec3 normal = side * Vec3::Unit(axis);
    for (std::size_t i = 0; i < perFace; ++i) {
      Vec3 p;
      p[axis] = side * halfSide;
      const double u = coordinate(rng), v = coordinate(rng);
      p[(axis + 1) % 3] = u;
      p[(axis + 2) % 3] = v;
      const double offset = sigma > 0 ? sigma * gauss(rng) : 0.0;
      cloud.points.push_back(p + offset * normal);
      cloud.normal.push_back(normal);
      cloud.noise.push_back(offset);
      cloud.edgeDistance.push_back(halfSide - std::max(std::abs(u), std::abs(v)));
    }
  }
  return cloud;
}

// The exact distance from p to the surface of the cube [-halfSide, halfSide]^3.
inline double cubeDistance(const Vec3& p, double halfSide) {
  const Vec3 outside = (p.cwiseAbs().array() - halfSide).max(0.0).matrix();
  if (outside.squaredNorm() > 0) return outside.norm();
  return halfSide - p.cwiseAbs().maxCoeff();
}

}  // namespace pcflow::test
