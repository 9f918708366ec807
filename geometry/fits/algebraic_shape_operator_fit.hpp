// geometry/fits/algebraic_shape_operator_fit.hpp — the Algebraic Shape
// Operator (survey §4.2.3, eq. 47–50; Lejemble, Coeurjolly, Barthe & Mellado
// 2021, "Stable and efficient differential estimators on oriented point
// clouds"). The oriented algebraic sphere of APSS (OrientedSphereFit, eq. 44)
// is fitted at every evaluation point y with the weights w_i(y) =
// Omega(|p_i - y| / r) (eq. 57), which defines the scalar field
//   f(y) = u_c(y) + u_l(y) . y + u_q(y) |y|^2;
// ASO differentiates it at the query x, through u's own dependence on y:
// grad f (eq. 47) and Hess f (eq. 48), then n = grad f / |grad f| (eq. 49)
// and W = P^T Hess f P / |grad f| (eq. 50). A sphere fit reads one curvature
// (H = 2 u_q); ASO's W has two, and its normal is the field's.
//
//   AlgebraicShapeOperatorFit fit;
//   fit.init(query, r);                  // biweight, the survey's kernel
//   for (Index j : nbrs.of(i)) fit.add(p[j], n[j]);
//   if (fit.finalize() != FitStatus::undefined) SurfaceDifferential d = fit.differential();
//
// The kernel is part of the method (its derivatives are), so the fit takes
// the kernel and the radius and weighs each neighbor itself: add() computes
// w, grad w and Hess w with respect to x by the chain rule through
// t = |p - x| / r, and accumulates the weighted sums and their derivatives
// (13 x 9 numbers). finalize() evaluates the APSS closed form once on
// second-order jets (value, gradient, Hessian) whose leaves are those sums,
// so eq. 47–48 are exact derivatives, not transcribed quotient rules.
//
// The Pratt normalisation is NOT applied before differentiating (as in
// Ponca, the reference implementation of ASO): the field is APSS's own
// closed form, which fits grad f to the unit normals and so is already of
// unit gradient on its data; on an exact sphere with unit normals it is
// (|y - c|^2 - R^2) / 2R whatever the weights, i.e. Pratt-normalised. Dividing
// by the Pratt norm nu(y) adds to Hess f the terms -(grad f grad nu^T +
// grad nu grad f^T) / nu^2, which P^T . P removes, and f(x) (2 grad nu
// grad nu^T / nu^3 - Hess nu / nu^2), which it does not: the two fields share
// their zero set, their normal and W wherever f(x) = 0, and differ by O(f(x))
// at a query off the fitted surface (noise). The raw field keeps the
// estimate a rational function of the sums (no square root to
// differentiate) and gives Ponca's numbers.
//
// Sums are taken in the query's frame scaled by r, so the result does not
// depend on where the cloud sits or on its units. Kernels: every kernel of
// kernels.hpp works; the constant kernel has no derivatives and gives APSS's
// readout (grad f = u_l, Hess f = 2 u_q I), and the truncated Gaussian's step
// at t = 1 is not seen by the derivatives (neighbors crossing the support
// change f by a jump, not through grad f). Omega'(0) = 0 for all of them, so
// a neighbor at the query contributes Hess w = Omega''(0) I / r^2.
//
// The class is a template on the scalar so that tests can differentiate the
// very same code in long double; algorithms use AlgebraicShapeOperatorFit
// (double). Both are instantiated in the .cpp.
#pragma once
#include <Eigen/Core>
#include <concepts>
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/kernels.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

template <std::floating_point Scalar>
class BasicAlgebraicShapeOperatorFit {
 public:
  using Vector = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix = Eigen::Matrix<Scalar, 3, 3>;

  // APSS's counts (sphereMinNeighbors, sphereStableNeighbors): neighbors with
  // a positive weight, i.e. strictly inside the kernel's support.
  static constexpr std::size_t minNeighbors = 4;
  static constexpr std::size_t stableNeighbors = 8;

  // radius: the kernel's support r, also the frame's scale; positive and
  // finite (std::invalid_argument otherwise).
  void init(const Vector& query, Scalar radius, Kernel kernel = Kernel::biweight);
  // `normal`: the neighbor's oriented unit normal. Neighbors at or beyond the
  // support (weight 0), non-finite ones and non-finite normals are ignored.
  void add(const Vector& p, const Vector& normal);
  // undefined: fewer than 4 neighbors in the support, all at one place, a
  // non-finite result, or a gradient |grad f| <= 1e-8 (normals cancelling
  // out: the query at a sphere's centre, two facing sheets; grad f fits unit
  // normals, so it is about 1 wherever a normal is defined); unstable: fewer
  // than 8.
  FitStatus finalize();
  FitStatus status() const { return status_; }

  // The field and its derivatives at the query, in the cloud's units (0 when
  // undefined): f(x) (about the signed distance to the fitted surface, since
  // |grad f| is about 1), grad f (eq. 47) and Hess f (eq. 48, 1 / length).
  Scalar potential() const { return potential_; }
  const Vector& gradient() const { return gradient_; }
  const Matrix& hessian() const { return hessian_; }
  // eq. 49–50, read by implicitSurfaceDifferential (W = P^T Hess f P / |grad f|
  // in tangentBasis(n), then fromTangentShapeOperator): pcflow's signs, an
  // outward sphere, whose field grows outwards, has H = +1/R.
  const SurfaceDifferential& differential() const { return differential_; }

 private:
  Vector query_ = Vector::Zero();
  Scalar radius_ = 1;
  Kernel kernel_ = Kernel::biweight;
  // Row blocks: the weight's jet (w, grad w, Hess w column-major) with
  // respect to the scaled evaluation point; columns: the attributes
  // (1, q, n, q . n, |q|^2) of q = (p - x) / r. Each column is one of APSS's
  // weighted sums as a second-order jet.
  Eigen::Matrix<Scalar, 13, 9> moments_ = Eigen::Matrix<Scalar, 13, 9>::Zero();
  std::size_t neighborCount_ = 0;
  Scalar potential_ = 0;
  Vector gradient_ = Vector::Zero();
  Matrix hessian_ = Matrix::Zero();
  SurfaceDifferential differential_;
  FitStatus status_ = FitStatus::undefined;
};

extern template class BasicAlgebraicShapeOperatorFit<double>;
extern template class BasicAlgebraicShapeOperatorFit<long double>;

using AlgebraicShapeOperatorFit = BasicAlgebraicShapeOperatorFit<double>;

}  // namespace pcflow
