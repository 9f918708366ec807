// geometry/fits/sphere_fit.hpp — algebraic spheres (survey §4.2.3):
// f(x) = u_c + u_l . x + u_q |x|^2 (eq. 44), Pratt-normalised so that
// |grad f| = 1 on the sphere (|u_l|^2 - 4 u_c u_q = 1), read at the query:
// n = u_l / |u_l| (eq. 45), H = 2 u_q (eq. 46), kmin = kmax = H.
//
//   SphereFit          Pratt 1987: positions only, the sphere minimising
//                      sum w f(p)^2 under the Pratt normalisation (the
//                      smallest non-negative eigenvalue of A u = lambda C u).
//   OrientedSphereFit  Guennebaud & Gross 2007 (APSS): positions and oriented
//                      normals, the closed form that fits grad f to the
//                      normals and f = 0 to the points.
//   UnorientedSphereFit  Chen et al. 2013: positions and normals of any sign,
//                      the gradient field most aligned with the normal lines:
//                      max sum w (n . grad f(p))^2 under sum w |grad f(p)|^2 = 1,
//                      then u_c puts the points on f = 0.
//
// Both work in the query's frame, scaled by the neighborhood size (`scale`),
// so the sums stay of order 1 whatever the units and offsets. An algebraic
// sphere degenerates smoothly into a plane (u_q -> 0): a flat neighborhood
// gives H = 0, not an overflow. Signs: OrientedSphereFit's normal follows the
// input normals; SphereFit has none to follow and is turned so that u_q >= 0
// (H >= 0, the normal towards the outside of the fitted sphere), unless
// orientToward() names a direction (the query's normal, say).
#pragma once
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// u_c, u_l, u_q of eq. 44 in the frame x' = (x - query) / scale.
struct AlgebraicSphere {
  double uc = 0;
  Vec3 ul = Vec3::Zero();
  double uq = 0;

  double prattNorm2() const { return ul.squaredNorm() - 4 * uc * uq; }
  // Divides by the Pratt norm; false (and unchanged) when it is not positive.
  bool normalize();
  // u -> -u: the same sphere, its normal and curvature turned.
  void flip() {
    uc = -uc;
    ul = -ul;
    uq = -uq;
  }
  // Flips when the normal at the query has a negative component along `direction`.
  void orientToward(const Vec3& direction) {
    if (ul.dot(direction) < 0) flip();
  }
  // Normal, curvatures and (umbilic: tangentBasis) directions at the query,
  // in the cloud's units.
  SurfaceDifferential differential(double scale) const;
  // The nearest point of the sphere (or plane) to the query, as an offset
  // from the query in the cloud's units. Requires normalize().
  Vec3 queryProjection(double scale) const;
};

// Neighbors a sphere needs (4 points determine one), and the count below
// which a fit is called unstable.
inline constexpr std::size_t sphereMinNeighbors = 4;
inline constexpr std::size_t sphereStableNeighbors = 8;

class SphereFit {
 public:
  // scale > 0 and finite (std::invalid_argument otherwise).
  void init(const Vec3& query, double scale);
  void add(const Vec3& p, double w);
  // undefined: fewer than 4 neighbors, collinear points, or no admissible
  // eigenvector; unstable: fewer than 8 neighbors.
  FitStatus finalize();
  // Turns the sphere (u -> -u) so that its normal at the query has a
  // non-negative component along `direction`; call after finalize().
  void orientToward(const Vec3& direction) { sphere_.orientToward(direction); }
  FitStatus status() const { return status_; }
  const AlgebraicSphere& sphere() const { return sphere_; }
  SurfaceDifferential differential() const { return sphere_.differential(scale_); }
  Vec3 projection() const { return query_ + sphere_.queryProjection(scale_); }

 private:
  Vec3 query_ = Vec3::Zero();
  double scale_ = 1;
  double weightSum_ = 0;
  Eigen::Matrix<double, 5, 5> moments_;  // sum w a a^T, a = (1, q, |q|^2)
  std::size_t neighborCount_ = 0;
  AlgebraicSphere sphere_;
  FitStatus status_ = FitStatus::undefined;
};

class OrientedSphereFit {
 public:
  void init(const Vec3& query, double scale);
  // `normal` is the neighbor's oriented unit normal.
  void add(const Vec3& p, const Vec3& normal, double w);
  // undefined: fewer than 4 neighbors, all at one place, or a degenerate
  // sphere; unstable: fewer than 8.
  FitStatus finalize();
  FitStatus status() const { return status_; }
  const AlgebraicSphere& sphere() const { return sphere_; }
  SurfaceDifferential differential() const { return sphere_.differential(scale_); }
  Vec3 projection() const { return query_ + sphere_.queryProjection(scale_); }

 private:
  Vec3 query_ = Vec3::Zero();
  double scale_ = 1;
  double weightSum_ = 0;
  Vec3 sumP_ = Vec3::Zero();
  Vec3 sumN_ = Vec3::Zero();
  double sumDotPN_ = 0;
  double sumDotPP_ = 0;
  std::size_t neighborCount_ = 0;
  AlgebraicSphere sphere_;
  FitStatus status_ = FitStatus::undefined;
};

class UnorientedSphereFit {
 public:
  void init(const Vec3& query, double scale);
  // `normal`: the neighbor's unit normal, either sign.
  void add(const Vec3& p, const Vec3& normal, double w);
  // undefined: fewer than 4 neighbors, all at one place, or no admissible
  // eigenvector (the survey's pitfall: the guard is here, not a NaN later);
  // unstable: fewer than 8.
  FitStatus finalize();
  // As SphereFit::orientToward: the fit has no sign of its own.
  void orientToward(const Vec3& direction) { sphere_.orientToward(direction); }
  FitStatus status() const { return status_; }
  const AlgebraicSphere& sphere() const { return sphere_; }
  SurfaceDifferential differential() const { return sphere_.differential(scale_); }
  Vec3 projection() const { return query_ + sphere_.queryProjection(scale_); }

 private:
  Vec3 query_ = Vec3::Zero();
  double scale_ = 1;
  double weightSum_ = 0;
  Eigen::Matrix4d alignment_;  // sum w a a^T, a = (n, 2 n.p): n . grad f = a . (u_l, u_q)
  Eigen::Matrix4d gradientNorm_;  // sum w B^T B, B = [I | 2p]: grad f = B (u_l, u_q)
  Vec3 sumP_ = Vec3::Zero();
  double sumDotPP_ = 0;
  std::size_t neighborCount_ = 0;
  AlgebraicSphere sphere_;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
