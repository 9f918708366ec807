// geometry/fits/mean_fit.hpp — local averaging (survey §4.1.1, eq. 13–16).
// The weighted barycentre p̄ of a query's neighbors sits below the surface
// by H r^2 / 4 (eq. 14, [PWY*07, Theorem 6]) along the mean n̄ of their
// oriented normals (eq. 16), so H = 4 |p̄ - x| / r^2 (eq. 15).
//
// Two departures, both for the same estimator in expectation:
//   - signed: H = -4 (p̄ - x) . n̄ / r^2, positive where the surface bends
//     away from n̄ (an outward sphere: +1/R), pcflow's convention;
//   - r^2 / 4 is 1/2 of the mean squared tangential distance of a uniform
//     disk of radius r; this fit uses the neighbors' own weighted mean
//     m2 = sum w |P (p - x)|^2 / sum w (P the projection on n̄'s plane), so
//     H = -2 (p̄ - x) . n̄ / m2 holds for any kernel and for k-nearest
//     neighborhoods, whose radius is not a parameter.
// The barycentre is that of the neighbors alone: seeding it with the query
// biases H by the query's own weight (the survey's pitfall).
// Only H and the normal are estimated: no principal curvatures or directions.
#pragma once
#include <cstddef>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

class MeanFit {
 public:
  static constexpr std::size_t minNeighbors = 3;
  static constexpr std::size_t stableNeighbors = 6;

  void init(const Vec3& query);
  // `normal` is the neighbor's oriented unit normal.
  void add(const Vec3& p, const Vec3& normal, double w);
  // undefined: fewer than 3 neighbors, normals that cancel out, or every
  // neighbor on the query's normal line (m2 = 0); unstable: fewer than 6.
  FitStatus finalize();
  FitStatus status() const { return status_; }
  Vec3 normal() const { return normal_; }              // eq. 16; zero when undefined
  double meanCurvature() const { return meanCurvature_; }  // 0 when undefined

 private:
  Vec3 query_ = Vec3::Zero();
  double weightSum_ = 0;
  Vec3 sumP_ = Vec3::Zero();  // sum w q, q = p - query
  Vec3 sumN_ = Vec3::Zero();
  Mat3 sumQQ_ = Mat3::Zero();  // sum w q q^T
  std::size_t neighborCount_ = 0;
  Vec3 normal_ = Vec3::Zero();
  double meanCurvature_ = 0;
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
