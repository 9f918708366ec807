#include "pcflow/geometry/fits/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>

namespace pcflow {

FitStatus PlaneFit::finalize() {
  status_ = FitStatus::undefined;
  normal_.setZero();
  tangent_.setZero();
  bitangent_.setZero();
  eigenvalues_.setZero();
  surfaceVariation_ = 0;
  centroid_ = query_;
  if (!(weightSum_ > 0)) return status_;

  // eq. 25 in the query frame: C = sum w q q^T / sum w - m m^T, where
  // m = sum w q / sum w is the barycenter relative to the query.
  const Vec3 m = sum_ / weightSum_;
  centroid_ = query_ + m;
  Mat3 covariance;
  covariance(0, 0) = xx_ / weightSum_ - m.x() * m.x();
  covariance(0, 1) = xy_ / weightSum_ - m.x() * m.y();
  covariance(0, 2) = xz_ / weightSum_ - m.x() * m.z();
  covariance(1, 1) = yy_ / weightSum_ - m.y() * m.y();
  covariance(1, 2) = yz_ / weightSum_ - m.y() * m.z();
  covariance(2, 2) = zz_ / weightSum_ - m.z() * m.z();
  covariance(1, 0) = covariance(0, 1);
  covariance(2, 0) = covariance(0, 2);
  covariance(2, 1) = covariance(1, 2);
  if (!covariance.allFinite()) {
    centroid_ = query_;
    return status_;
  }

  // compute(), not computeDirect(): the closed-form cubic loses the small
  // eigenvalue's eigenvector when lambda0 << lambda2, which is the case that
  // matters here (flat neighborhoods); the tridiagonal QL iteration keeps it
  // to rounding (tests/geometry/fits/plane_fit_test.cpp compares them).
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance, Eigen::ComputeEigenvectors);
  if (solver.info() != Eigen::Success) return status_;
  // Sorted increasingly by the solver; rounding can leave lambda0 at -1e-20.
  for (int j = 0; j < 3; ++j) eigenvalues_[j] = std::max(solver.eigenvalues()[j], 0.0);
  const double trace = eigenvalues_.sum();
  if (trace > 0) surfaceVariation_ = eigenvalues_[0] / trace;

  if (neighborCount_ < minNeighbors) return status_;
  if (!(eigenvalues_[1] > degenerateSpread * eigenvalues_[2])) return status_;

  normal_ = solver.eigenvectors().col(0);   // eq. 26
  tangent_ = solver.eigenvectors().col(1);  // eq. 27
  bitangent_ = normal_.cross(tangent_);     // eq. 28, up to sign
  status_ = neighborCount_ < stableNeighbors ? FitStatus::unstable : FitStatus::stable;
  return status_;
}

}  // namespace pcflow
