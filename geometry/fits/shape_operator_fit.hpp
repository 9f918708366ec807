// geometry/fits/shape_operator_fit.hpp — shape operator fitting (survey
// §4.1.5, eq. 22–24; Kalogerakis et al. 2007): the 2x2 map W that best takes
// each neighbor's tangential offset d_i = P^T (p_i - x) to its tangential
// normal change v_i = P^T (n_i - n), in least squares:
//   W = (sum w v d^T) (sum w d d^T)^-1,
// symmetrised, then read as the shape operator in the tangent basis P of the
// query's normal n. Signed by the normals: n_i - n = dn (p_i - x), so an
// outward sphere gives W = I / R, H = +1/R (pcflow's convention; the
// survey's W = -dG has the other sign). It estimates no normal: the query's
// is used as the frame and returned.
#pragma once
#include <Eigen/Core>
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

class ShapeOperatorFit {
 public:
  static constexpr std::size_t minNeighbors = 3;
  static constexpr std::size_t stableNeighbors = 6;

  // `normal`: the query's oriented unit normal.
  void init(const Vec3& query, const Vec3& normal);
  void add(const Vec3& p, const Vec3& normal, double w);
  // undefined: fewer than 3 neighbors, a query normal that is not a unit
  // vector, or offsets that do not span the tangent plane (collinear);
  // unstable: fewer than 6.
  FitStatus finalize();
  FitStatus status() const { return status_; }
  SurfaceDifferential differential() const { return differential_; }

 private:
  Vec3 query_ = Vec3::Zero();
  Vec3 normal_ = Vec3::UnitZ();
  Vec3 t1_ = Vec3::UnitX(), t2_ = Vec3::UnitY();
  Eigen::Matrix2d sumVD_ = Eigen::Matrix2d::Zero();  // sum w v d^T
  Eigen::Matrix2d sumDD_ = Eigen::Matrix2d::Zero();  // sum w d d^T
  std::size_t neighborCount_ = 0;
  SurfaceDifferential differential_;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
