#include "pcflow/geometry/fits/parabolic_cylinder_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcflow {

Eigen::Vector2d dominantDirection(const Eigen::Vector3d& hessian) {
  Eigen::Matrix2d h;
  h << hessian[0], hessian[1], hessian[1], hessian[2];
  if (!(h.cwiseAbs().maxCoeff() > 0)) return Eigen::Vector2d::UnitX();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(h);
  const int k = std::abs(solver.eigenvalues()[1]) >= std::abs(solver.eigenvalues()[0]) ? 1 : 0;
  return solver.eigenvectors().col(k);
}

void ParabolicCylinderFit::init(const Vec3& query, const TangentFrame& frame, const Eigen::Vector2d& direction,
                                double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw std::invalid_argument("parabolic cylinder fit: the scale must be a positive finite number");
  query_ = query;
  frame_ = frame;
  direction_ = direction.normalized();
  scale_ = scale;
  normalMatrix_.setZero();
  rightHandSide_.setZero();
  coefficients_.setZero();
  neighborCount_ = 0;
  status_ = FitStatus::undefined;
}

void ParabolicCylinderFit::add(const Vec3& p, double w) {
  if (!(w > 0.0) || !(w < std::numeric_limits<double>::infinity())) return;
  const Vec3 q = (p - query_) / scale_;
  const double u = q.dot(frame_.tangent), v = q.dot(frame_.bitangent);
  const double along = direction_.x() * u + direction_.y() * v;
  const Eigen::Vector4d phi(1, u, v, along * along);  // eq. 35
  normalMatrix_ += w * phi * phi.transpose();
  rightHandSide_ += w * q.dot(frame_.normal) * phi;
  ++neighborCount_;
}

FitStatus ParabolicCylinderFit::finalize() {
  status_ = FitStatus::undefined;
  coefficients_.setZero();
  if (neighborCount_ < minNeighbors) return status_;
  const double trace = normalMatrix_.trace();
  if (!(trace > 0) || !std::isfinite(trace)) return status_;
  const Eigen::LLT<Eigen::Matrix4d> solver(normalMatrix_ / trace);
  if (solver.info() != Eigen::Success) return status_;
  const Eigen::Vector4d pivots = solver.matrixLLT().diagonal().cwiseAbs2();
  if (!(pivots.minCoeff() > 1e-10 * pivots.maxCoeff())) return status_;
  coefficients_ = solver.solve(rightHandSide_ / trace);
  if (!coefficients_.allFinite()) {
    coefficients_.setZero();
    return status_;
  }
  status_ = neighborCount_ < stableNeighbors ? FitStatus::unstable : FitStatus::stable;
  return status_;
}

SurfaceDifferential ParabolicCylinderFit::differential() const {
  // h_ab = 2 a u1_a u1_b (scaled coordinates: / scale in the frame's units)
  const double a2 = 2 * coefficients_[3] / scale_;
  const Eigen::Vector3d hessian(a2 * direction_.x() * direction_.x(), a2 * direction_.x() * direction_.y(),
                                a2 * direction_.y() * direction_.y());
  return heightFieldDifferential(frame_, coefficients_.segment<2>(1), hessian);
}

}  // namespace pcflow
