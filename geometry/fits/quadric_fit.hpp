// geometry/fits/quadric_fit.hpp — a general algebraic quadric fitted to
// positions (survey §4.2.4, "3DQuadric"; Douros & Buxton 2002, "Three-
// dimensional surface curvature estimation using quadric surface patches"):
//   f(x) = x^T A x + b^T x + c,  A symmetric (10 coefficients),
// in the query's frame x' = (x - query) / scale, its curvature read from the
// gradient and Hessian of f with Goldman's formulas (implicitSurfaceDifferential).
//
//   QuadricFit fit;
//   fit.init(p[i], r, pcaNormal);  // the hint only keeps rounding small (see frameResolution)
//   for (Index j : nbrs.of(i)) fit.add(p[j], kernelWeight(kernel, (p[j] - p[i]).norm() / r));
//   if (fit.finalize() != FitStatus::undefined) {
//     fit.orientToward(normal[i]);
//     SurfaceDifferential d = fit.differential();
//   }
//
// Normalisation (Taubin 1991): f minimises the algebraic residual sum w f(p)^2
// under sum w |grad f(p)|^2 = sum w, so |grad f| ~ 1 near the points and f is
// their signed distance (in units of scale) to first order. This depends on
// the zero set only, not on how f is written, so the fit moves with the cloud
// under rotations and translations (and with `scale` under scalings); the
// survey's benchmark code takes the smallest eigenvector of sum w phi phi^T
// instead (|coefficients| = 1), which does not. With the constant c
// eliminated (it puts the points on f = 0 on average) it is the eigenvector
// of the smallest eigenvalue of a symmetric-definite 9x9 pencil.
//
// Readout (as the benchmark code): the query is projected onto f = 0 along
// its gradient (the root of f(t grad f(0)) = 0 nearest t = 0), and the
// normal, principal curvatures and directions are those of the zero set
// there, so a noisy query gets the curvature of the fitted surface rather
// than of the level set through it; on exact data the query is on f = 0 and
// nothing moves. Where that line misses the quadric, the level set through
// the query is read instead.
//
// A plane is a quadric with A = 0 but not the only one through coplanar
// points (every f = (n.x - d) g(x), g affine, vanishes on them), so coplanar
// neighbors are fitted by their plane alone: H = K = 0 and the plane's
// normal. Points along one curve, or two planar ones (scan lines), lie on
// many quadrics too: the fit returns one of them, and a single planar curve
// reads as its own plane (normal across the surface it was sampled on).
//
// Signs: f has none of its own. The normal is turned so that H >= 0 (towards
// the outside of a fitted ellipsoid, as SphereFit), unless orientToward()
// names a direction (the query's normal, say); a plane's normal keeps the
// sign its eigenvector came with.
#pragma once
#include <Eigen/Core>
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// f(x') = x'^T a x' + b . x' + c in the frame x' = (x - query) / scale.
struct AlgebraicQuadric {
  Mat3 a = Mat3::Zero();  // symmetric
  Vec3 b = Vec3::Zero();
  double c = 0;

  double value(const Vec3& x) const { return x.dot(a * x) + b.dot(x) + c; }
  Vec3 gradient(const Vec3& x) const { return 2 * a * x + b; }
  Mat3 hessian() const { return 2 * a; }
  // f -> -f: the same surface, its normal and curvatures turned.
  void flip() {
    a = -a;
    b = -b;
    c = -c;
  }
};

class QuadricFit {
 public:
  // 9 points in general position determine a quadric (10 coefficients up to
  // a factor); with fewer than twice that the fit is called unstable.
  static constexpr std::size_t minNeighbors = 9;
  static constexpr std::size_t stableNeighbors = 18;
  // With lambda0 <= lambda1 <= lambda2 the eigenvalues of the points'
  // covariance: thickness = sqrt(lambda0 / lambda1), width = sqrt(lambda1 / lambda2).
  // The sums are exact to ~1e-16 absolute in the frame they are taken in,
  // where a quadric's terms across a thin direction are of order thin^4 (the
  // z^2 moment of a cap of thickness t, say, is t^4): for a thinner set than
  // frameResolution times the frame's tilt to that direction they are
  // rounding, and the smallest eigenvector is a rounding artefact. Measured:
  // caps tilted ~1 from the frame's axes are fitted to 2e-6 at thickness 3e-4
  // and wrongly (H off by 87%) at 9e-5; 2e-4 ~ (1e-16 / 0.05)^(1/4) is between.
  // Hence:
  //   width <= frameResolution: a line, a strip or a point, undefined (no
  //     axis of the frame is along an unknown strip);
  //   thickness <= max(coplanar, frameResolution * tilt), tilt the sine of the
  //     angle between the normal hint and the least-spread direction: a
  //     plane, fitted as such. Exactly coplanar points 10^6 from the origin
  //     keep a thickness ~1e-9 from rounding. A sphere cap of radius r is
  //     ~0.3 r / R thick: with the hint along its normal, caps down to
  //     r / R ~ 3e-6 are fitted as quadrics; with the world axes as frame
  //     (no hint, tilt ~1), down to r / R ~ 7e-4, flatter ones read as planes.
  static constexpr double frameResolution = 2e-4;
  static constexpr double coplanar = 1e-6;
  // |grad f| below this at the readout point (the Taubin normalisation makes
  // its mean square over the neighbors 1): a singular point of the quadric
  // (a cone's apex, two planes' crossing), no tangent plane.
  static constexpr double singularGradient = 1e-6;

  // scale > 0 and finite (std::invalid_argument otherwise): the neighborhood's
  // size, so the sums stay of order 1 whatever the units and offsets.
  // normalHint (non-zero and finite, any sign and length): the axis the sums
  // are taken along; the fit does not depend on it but through rounding,
  // which it keeps small on flat neighborhoods when it is near the surface
  // normal (PCA's, say; see coplanar).
  void init(const Vec3& query, double scale, const Vec3& normalHint = Vec3::UnitZ());
  // Weights that are not positive and finite are ignored.
  void add(const Vec3& p, double w);
  // undefined: fewer than 9 neighbors, points on a line or a thin strip
  // (width <= frameResolution), non-finite points, a failed factorisation or
  // a quadric singular at the readout point; unstable: fewer than 18.
  FitStatus finalize();
  // Turns f (f -> -f) so that the normal has a non-negative component along
  // `direction`; call after finalize().
  void orientToward(const Vec3& direction);
  FitStatus status() const { return status_; }
  // Coefficients in the frame x' = (x - query) / scale, normalised as above.
  const AlgebraicQuadric& quadric() const { return quadric_; }
  // Where the differential is read: the query projected onto f = 0.
  Vec3 surfacePoint() const { return query_ + scale_ * readoutPoint_; }
  // In the cloud's units; all zero when finalize() returned undefined.
  SurfaceDifferential differential() const { return differential_; }

 private:
  void readDifferential();

  Vec3 query_ = Vec3::Zero();
  double scale_ = 1;
  double weightSum_ = 0;
  Mat3 rotation_ = Mat3::Identity();       // columns: tangentBasis(hint), hint; sums use y = R^T x'
  Eigen::Matrix<double, 10, 10> moments_;  // sum w phi phi^T, phi = (1, x, y, z, x^2, y^2, z^2, 2xy, 2yz, 2xz)
  std::size_t neighborCount_ = 0;
  AlgebraicQuadric quadric_;
  Vec3 readoutPoint_ = Vec3::Zero();  // in the scaled frame
  SurfaceDifferential differential_;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
