// geometry/fits/normal_covariance_fit.hpp — the covariance of the neighbors'
// normals (survey §4.1.2, eq. 17, NormCov3D; §4.1.4, eq. 21, NormCov2D).
// Near the query the normals change as n_i = n + S d_i (S the shape operator,
// d_i the tangential offset), so in the tangent frame P of the query's normal
// the normals' covariance is V = P^T W_3 P = S C S, C the covariance of the
// offsets. Projecting the normals first (eq. 21) or the 3D covariance after
// (eq. 17 read through eq. 10) is the same matrix; the survey finds the two
// equal too (§6.1) and this file computes it once.
//
// The readout solves S C S = V for the positive semi-definite S:
//   S = C^-1/2 (C^1/2 V C^1/2)^1/2 C^-1/2,
// exact for a quadratic patch sampled on any (not only isotropic) disk. The
// covariance is blind to the normals' signs as a whole and to the sign of
// S: these estimators are unsigned, kmin and kmax are the magnitudes
// |k| (0 <= kmin <= kmax), H >= 0, K >= 0.
#pragma once
#include <Eigen/Core>
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

class NormalCovarianceFit {
 public:
  static constexpr std::size_t minNeighbors = 3;
  static constexpr std::size_t stableNeighbors = 6;

  // `frameNormal`: the unit normal whose tangent plane P is used (PCA's, as
  // in the survey's experiments).
  void init(const Vec3& query, const Vec3& frameNormal);
  // `normal`: the neighbor's unit normal (oriented consistently with the
  // others: the covariance of a flipped normal is not that of the normal).
  void add(const Vec3& p, const Vec3& normal, double w);
  // undefined: fewer than 3 neighbors, or offsets that do not span the
  // tangent plane; unstable: fewer than 6.
  FitStatus finalize();
  FitStatus status() const { return status_; }
  SurfaceDifferential differential() const { return differential_; }

 private:
  Vec3 query_ = Vec3::Zero();
  Vec3 normal_ = Vec3::UnitZ();
  Vec3 t1_ = Vec3::UnitX(), t2_ = Vec3::UnitY();
  double weightSum_ = 0;
  Eigen::Vector2d sumD_ = Eigen::Vector2d::Zero(), sumV_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sumDD_ = Eigen::Matrix2d::Zero(), sumVV_ = Eigen::Matrix2d::Zero();
  std::size_t neighborCount_ = 0;
  SurfaceDifferential differential_;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
