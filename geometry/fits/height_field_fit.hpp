// geometry/fits/height_field_fit.hpp — a polynomial height field over a
// tangent frame, fitted by weighted least squares (survey §4.2.2, eq. 30–31):
// h(u, v) = sum_{i+j<=d} b_ij u^i v^j (eq. 38). Degree 2 is the 2.5D
// quadric of 2-Monge (eq. 32–34), degrees 1..4 the osculating jets of
// Cazals & Pouget 2005.
//
//   HeightFieldFit fit;
//   fit.init(query, frame, {.degree = 2, .scale = r});
//   for (Index j : nbrs.of(i)) fit.add(p[j], w_j);
//   if (fit.finalize() != FitStatus::undefined) SurfaceDifferential d = fit.differential();
//
// The frame is centred at the query, (u, v) along its tangent and bitangent
// and h along its normal. Coordinates are divided by `scale` (the
// neighborhood's size) before the normal equations are formed, so their
// conditioning does not depend on the cloud's units. The surface is read at
// the query's own parameter point (u, v) = (0, 0), with the unit normal of the
// fitted surface there: the fitted frame may be tilted against it, and the
// shape operator I^-1 II is then not symmetric in (u, v); differential()
// takes its principal curvatures in an orthonormal basis of the surface's
// own tangent plane, where it is.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// An orthonormal right-handed frame: tangent × bitangent = normal.
struct TangentFrame {
  Vec3 tangent = Vec3::UnitX();
  Vec3 bitangent = Vec3::UnitY();
  Vec3 normal = Vec3::UnitZ();
};

struct HeightFieldOptions {
  int degree = 2;      // 1..4
  double scale = 1;    // > 0: the neighborhood's size, for conditioning
};

// Normal, principal curvatures and directions at (0, 0) of the graph
// h(u, v) over `frame` whose first derivatives there are `gradient`
// (h_u, h_v) and second ones `hessian` (h_uu, h_uv, h_vv); the normal is on
// the side of the frame's. Shared by every height-field model.
SurfaceDifferential heightFieldDifferential(const TangentFrame& frame, const Eigen::Vector2d& gradient,
                                            const Eigen::Vector3d& hessian);

class HeightFieldFit {
 public:
  static constexpr int maxDegree = 4;
  static constexpr int maxCoefficients = (maxDegree + 1) * (maxDegree + 2) / 2;

  // Coefficients of a polynomial of degree d in two variables: (d+1)(d+2)/2,
  // the fewest neighbors that can determine it.
  static constexpr int coefficientCount(int degree) { return (degree + 1) * (degree + 2) / 2; }

  // std::invalid_argument for a degree outside 1..4 or a scale that is not
  // positive and finite.
  void init(const Vec3& query, const TangentFrame& frame, const HeightFieldOptions& options);
  // Weights that are not positive and finite are ignored.
  void add(const Vec3& p, double w);
  // undefined: fewer neighbors than coefficients, or normal equations too
  // ill-conditioned to solve (points on a line, say); unstable: fewer than
  // twice the coefficients.
  FitStatus finalize();
  FitStatus status() const { return status_; }

  // h and its first and second derivatives at (0, 0), in the frame's units:
  // b00, (h_u, h_v), (h_uu, h_uv, h_vv).
  double height() const;
  // p's height above the fitted surface (along the frame's normal), in the
  // frame's units: the residual of eq. 31 at p.
  double residual(const Vec3& p) const;
  Eigen::Vector2d gradient() const;
  Eigen::Vector3d hessian() const;
  // height() is linear in the neighbors' heights h_j: sum_j l_j h_j, with
  // l_j = w_j phi_j^T (Phi^T W Phi)^-1 e_0. This is sqrt(sum_j l_j^2), the
  // standard deviation of height() per unit of independent noise in each h_j
  // (Gauss-Markov): below 1 the fit averages the noise out, above 1 it
  // amplifies it (a near-interpolating fit). `points` and `weights`: those
  // given to add(). Requires a finalize() that did not return undefined.
  double heightNoiseGain(std::span<const Vec3> points, std::span<const double> weights) const;
  // sqrt(e_0^T (Phi^T W Phi)^-1 e_0), with no pass over the points: an upper
  // bound of heightNoiseGain when every weight is at most 1 (then
  // Phi^T W^2 Phi <= Phi^T W Phi). Same requirement.
  double heightNoiseGainBound() const;
  // The fitted surface's unit normal at (0, 0), on the side of the frame's
  // normal.
  Vec3 surfaceNormal() const;
  // Normal, principal curvatures and directions of the fitted surface at
  // (0, 0), curvature positive where it bends away from surfaceNormal()
  // (implicit_curvature.hpp). Degree 1 has no curvature: 0. Requires a
  // finalize() that did not return undefined.
  SurfaceDifferential differential() const;
  const TangentFrame& frame() const { return frame_; }
  std::size_t neighborCount() const { return neighborCount_; }

 private:
  using Basis = Eigen::Matrix<double, maxCoefficients, 1>;
  // Monomials u^i v^j in the order (0,0), (1,0), (0,1), (2,0), (1,1), (0,2), ...
  int basis(double u, double v, Basis& phi) const;
  int coefficientIndex(int i, int j) const;

  Vec3 query_ = Vec3::Zero();
  TangentFrame frame_;
  int degree_ = 2;
  double scale_ = 1;
  Eigen::Matrix<double, maxCoefficients, maxCoefficients> normalMatrix_;
  Basis rightHandSide_;
  Basis coefficients_;
  std::size_t neighborCount_ = 0;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
