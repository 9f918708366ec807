// geometry/fits/varifold_fit.hpp — the approximate second fundamental form
// of a point-cloud varifold (survey §4.3.3, eq. 55-56; Buet, Leonardi &
// Masnou 2022, eq. 7.2). Each neighbor i, at distance d_i = |x - p_i| with
// unit normal n_i and tangent projector P_i = I - n_i n_i^T, contributes
//   u_i = P_i (x - p_i) / d_i,   m_i = P_i n = (P_i - P) n,
//   (W_3)_jk += w_i [ u_j m_k + u_k m_j - (u_i . n) (P_i - P)_jk ],
// the tensor W_perp of eq. 56 contracted with the query's normal n (eq. 55),
// with w_i = Omega'(d_i / r) the DERIVATIVE of the kernel (negative), and
// the sum divided by sum w_i (d_i / r): eq. 56's factor r / sum w_i d_i. The
// quotient makes the signs of w_i cancel; that factor r makes W_perp
// dimensionless (r times the second fundamental form), so the shape operator
// is W_3 / r. W_3 is symmetric term by term (no symmetrisation is needed);
// its block in the tangent plane of n is read by fromTangentShapeOperator.
//
// Sign: near x the bracket is (d_j (S d)_k + d_k (S d)_j) / |d| + O(|d|^2)
// for the tangential offset d and the shape operator S = dn, and an isotropic
// neighborhood averages d d^T / |d|^2 to I / 2: the quotient is S. An outward
// sphere gives H = +1/R (pcflow's convention), exactly what its normals say.
// The method estimates no normal: the query's is the frame and is returned.
//
// Bias on a sphere of radius R: the trace of neighbor i's term is
// |x - p_i| (2/R) cos^2(theta_i / 2) (1 + cos^2 theta_i) / 2 (theta_i the
// angle between p_i and x seen from the centre), and the weights w_i d_i all
// have one sign, so H is an average of cos^2(theta/2) (1 + cos^2 theta) / (2R)
// over the ball: between 1/R and its value at the rim, 1/R - 3 theta_r^2 /
// (4R) + O(theta_r^4), whatever the sampling. On a uniformly sampled surface
// the bias is O(r^2); on a sampling that is not angularly balanced around x
// the kmin/kmax split is off by that imbalance (the estimate is an average,
// not a fit).
#pragma once
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/kernels.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

class VarifoldFit {
 public:
  // Counted neighbors are those with a nonzero kernel derivative (0 < d < r).
  // Fewer than minNeighbors: undefined; fewer than stableNeighbors: unstable,
  // as an average over a handful of directions reports their imbalance as
  // anisotropy.
  static constexpr std::size_t minNeighbors = 3;
  static constexpr std::size_t stableNeighbors = 12;

  // `normal`: the query's oriented unit normal; `radius` > 0 and finite, the
  // kernel's support; `kernel`: bump by default (the survey's, Table 2). The
  // method differentiates the kernel, so it needs one that is continuously
  // differentiable with compact support: bump, biweight or wendland.
  // std::invalid_argument for another kernel (constant has no derivative,
  // the truncated gaussian jumps at t = 1) or a bad radius.
  void init(const Vec3& query, const Vec3& normal, double radius, Kernel kernel = Kernel::bump);
  // A neighbor and its oriented unit normal (used as given). The weight is the
  // method's own, Omega'(|p - query| / radius): neighbors at the query or
  // beyond the radius, and non-finite inputs, contribute nothing and are not
  // counted.
  void add(const Vec3& p, const Vec3& normal);
  // undefined: fewer than 3 neighbors, a query normal that is not a unit
  // vector, or offsets that do not span the tangent plane (collinear);
  // unstable: fewer than 12.
  FitStatus finalize();
  FitStatus status() const { return status_; }
  SurfaceDifferential differential() const { return differential_; }

 private:
  Vec3 query_ = Vec3::Zero();
  Vec3 normal_ = Vec3::UnitZ();
  Vec3 t1_ = Vec3::UnitX(), t2_ = Vec3::UnitY();
  double radius_ = 1;
  Kernel kernel_ = Kernel::bump;
  Mat3 sumW3_ = Mat3::Zero();                                  // sum w_i [bracket]_i, eq. 55-56
  double sumWeightDistance_ = 0;                               // sum w_i d_i / r
  Eigen::Matrix2d directionSpread_ = Eigen::Matrix2d::Zero();  // sum |w_i| t_i e e^T, e = (x - p_i) / d_i in (t1, t2)
  std::size_t neighborCount_ = 0;
  SurfaceDifferential differential_;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
