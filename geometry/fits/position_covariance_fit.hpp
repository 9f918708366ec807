// geometry/fits/position_covariance_fit.hpp — the covariance of the
// height-scaled tangential offsets (survey §4.1.3, eq. 18-20, Cov2D;
// Berkmann & Caelli 1994, analysed by Digne & Morel 2014):
//   s_i = n . (p_i - x),   r_i = s_i P^T (p_i - x),   W = cov_w(r_i),
// in the tangent plane P of the caller's unit normal n (PCA's, as in the
// survey's experiments).
//
// Directions: W's eigenvectors. On a patch h = q^T A q / 2 tangent to P at
// the query, r = h(q) q and W holds sixth moments of the offsets q. If the
// neighbors are symmetric under the reflection across one principal axis,
// W's off-diagonal entry is odd under it and vanishes: the eigenvectors are
// the principal directions exactly, whatever the curvatures. For a uniform
// disk W ~ diag(5 k1^2 + 2 k1 k2 + k2^2, k1^2 + 2 k1 k2 + 5 k2^2): the larger
// eigenvalue lies along the larger |k|, and k1 = k2 (umbilic) or k1 = -k2
// (a symmetric saddle) leave W isotropic, with no direction to read. Eq. 19
// measures heights from the query: W assumes it lies on the surface.
//
// Values: W's eigenvalues are quadratic in the curvatures, blind to their
// common sign and weighted by the sampling's sixth moments, so they are not
// curvatures (the survey: Cov2D "does not properly estimate the curvature
// values"). The values here come from the same neighbors' height-weighted
// second moments sum w (s - s̄) q q^T instead, which are LINEAR in A through
// the offsets' (centred) fourth moments: solving that 3x3 system is the
// least-squares fit of h = c + q^T A q / 2 (a constant and a Hessian, no
// slope), exact on any quadric patch tangent to P, for any sampling and any
// height c of the query above it. Signs: S = -A (implicit_curvature.hpp).
// In a frame tilted against the surface by a slope g, the term g . q adds
// third moments to the system (zero for neighbors symmetric about the query,
// O(|g| / size) of A otherwise), and A is the Hessian in that frame, not the
// shape operator: O(|g|^2) off, as wave_jet.hpp derives.
//
// dmin is the eigenvector of W on which S is smaller (kmin's side), dmax =
// n x dmin. Where W is isotropic to rounding, or its heights are at the
// rounding level of the coordinates (a plane), the directions are NaN: Cov2D
// does not give them. The sums are taken relative to the query, so a cloud
// 10^6 from the origin gives the moments it gives at the origin; they are
// homogeneous in the lengths (degrees 3, 4 and 6), so no scale is needed for
// their conditioning.
//
//   PositionCovarianceFit fit;
//   fit.init(p[i], pcaNormal);
//   for (Index j : nbrs.of(i)) fit.add(p[j], w_j);
//   if (fit.finalize() != FitStatus::undefined) SurfaceDifferential d = fit.differential();
#pragma once
#include <Eigen/Core>
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

class PositionCovarianceFit {
 public:
  // A constant and three Hessian entries: 4 neighbors determine them.
  static constexpr std::size_t minNeighbors = 4;
  static constexpr std::size_t stableNeighbors = 8;

  // `frameNormal`: the unit normal whose tangent plane P is used.
  void init(const Vec3& query, const Vec3& frameNormal);
  // Weights that are not positive and finite are ignored.
  void add(const Vec3& p, double w);
  // undefined: fewer than 4 neighbors, a frame normal that is not a unit
  // vector, non-finite input, or offsets that do not determine c and A (all
  // on one conic c' + q^T B q = 0 centred at the query: two lines through it,
  // or a ring around it, which cannot tell c from the trace of A); unstable:
  // fewer than 8 neighbors.
  FitStatus finalize();
  FitStatus status() const { return status_; }
  // Normal: the frame normal (Cov2D estimates none). Values from the
  // height-weighted moments, directions from W (NaN where W gives none, see
  // above).
  SurfaceDifferential differential() const { return differential_; }
  // eq. 18: W in the basis tangentBasis(frameNormal); zero until finalize().
  const Eigen::Matrix2d& covariance() const { return covariance_; }

 private:
  Vec3 query_ = Vec3::Zero();
  Vec3 normal_ = Vec3::UnitZ();
  Vec3 t1_ = Vec3::UnitX(), t2_ = Vec3::UnitY();
  double weightSum_ = 0;
  double sumSquaredOffset_ = 0;  // sum w |d|^2, d = P^T (p - x)
  Eigen::Vector2d sumR_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sumRR_ = Eigen::Matrix2d::Zero();
  // The values' moments, a = (d_u^2, d_u d_v, d_v^2): sum w a, sum w a a^T
  // (the fourth moments), sum w s, sum w s a (the height-weighted second ones)
  Eigen::Vector3d sumA_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sumAA_ = Eigen::Matrix3d::Zero();
  double sumS_ = 0;
  Eigen::Vector3d sumSA_ = Eigen::Vector3d::Zero();
  std::size_t neighborCount_ = 0;
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Zero();
  SurfaceDifferential differential_;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
