// geometry/fits/parabolic_cylinder_fit.hpp — PC-MLS (Ridet et al. 2015;
// survey §4.2.2.2, eq. 35–37): the quadric height field of 2-Monge with its
// Hessian reduced to its dominant direction u1 (the eigenvector of the
// quadric's Hessian with the largest |eigenvalue|):
//   h(q) = c + l . q + a (u1 . q)^2,
// a parabolic cylinder, so K = 0 (eq. 36) and H follows from eq. 37, which
// is the graph's mean curvature that heightFieldDifferential reads.
#pragma once
#include <Eigen/Core>
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/fits/height_field_fit.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// u1 of a Hessian (h_uu, h_uv, h_vv): the unit eigenvector of the
// eigenvalue of largest magnitude; (1, 0) for a zero Hessian.
Eigen::Vector2d dominantDirection(const Eigen::Vector3d& hessian);

class ParabolicCylinderFit {
 public:
  static constexpr std::size_t minNeighbors = 4;  // c, l (2), a
  static constexpr std::size_t stableNeighbors = 8;

  // `direction`: u1 in the frame's (tangent, bitangent) coordinates, unit.
  void init(const Vec3& query, const TangentFrame& frame, const Eigen::Vector2d& direction, double scale);
  void add(const Vec3& p, double w);
  // undefined: fewer than 4 neighbors or singular normal equations (all
  // points on a line across u1, say); unstable: fewer than 8.
  FitStatus finalize();
  FitStatus status() const { return status_; }
  SurfaceDifferential differential() const;

 private:
  Vec3 query_ = Vec3::Zero();
  TangentFrame frame_;
  Eigen::Vector2d direction_ = Eigen::Vector2d::UnitX();
  double scale_ = 1;
  Eigen::Matrix4d normalMatrix_ = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rightHandSide_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d coefficients_ = Eigen::Vector4d::Zero();  // c, l0, l1, a (scaled)
  std::size_t neighborCount_ = 0;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
