#include "pcflow/geometry/fits/normal_covariance_fit.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <tuple>

namespace pcflow {

namespace {

// The square root of a symmetric positive semi-definite 2x2 matrix (and its
// inverse, for a definite one), through its eigen decomposition.
Eigen::Matrix2d symmetricPower(const Eigen::Matrix2d& m, double power) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(m);
  const Eigen::Vector2d values = solver.eigenvalues().cwiseMax(0.0).array().pow(power);
  return solver.eigenvectors() * values.asDiagonal() * solver.eigenvectors().transpose();
}

}  // namespace

void NormalCovarianceFit::init(const Vec3& query, const Vec3& frameNormal) {
  query_ = query;
  normal_ = frameNormal;
  std::tie(t1_, t2_) = tangentBasis(frameNormal.allFinite() ? frameNormal : Vec3::UnitZ());
  weightSum_ = 0;
  sumD_.setZero();
  sumV_.setZero();
  sumDD_.setZero();
  sumVV_.setZero();
  neighborCount_ = 0;
  differential_ = {};
  status_ = FitStatus::undefined;
}

void NormalCovarianceFit::add(const Vec3& p, const Vec3& normal, double w) {
  if (!(w > 0.0) || !(w < std::numeric_limits<double>::infinity()) || !normal.allFinite()) return;
  const Vec3 offset = p - query_;
  const Eigen::Vector2d d(t1_.dot(offset), t2_.dot(offset));
  const Eigen::Vector2d v(t1_.dot(normal), t2_.dot(normal));  // eq. 21: v_i = P^T n_i
  weightSum_ += w;
  sumD_ += w * d;
  sumV_ += w * v;
  sumDD_ += w * d * d.transpose();
  sumVV_ += w * v * v.transpose();
  ++neighborCount_;
}

FitStatus NormalCovarianceFit::finalize() {
  status_ = FitStatus::undefined;
  differential_ = {};
  if (neighborCount_ < minNeighbors || !(weightSum_ > 0) || !(std::abs(normal_.squaredNorm() - 1) < 1e-6))
    return status_;
  const Eigen::Vector2d meanD = sumD_ / weightSum_, meanV = sumV_ / weightSum_;
  const Eigen::Matrix2d c = sumDD_ / weightSum_ - meanD * meanD.transpose();
  const Eigen::Matrix2d v = sumVV_ / weightSum_ - meanV * meanV.transpose();  // eq. 21 (= P^T eq. 17 P)
  const double trace = c.trace(), det = c.determinant();
  if (!(det > 1e-10 * trace * trace) || !std::isfinite(det) || !v.allFinite()) return status_;
  const Eigen::Matrix2d root = symmetricPower(c, 0.5), inverseRoot = symmetricPower(c, -0.5);
  const Eigen::Matrix2d s = inverseRoot * symmetricPower(root * v * root, 0.5) * inverseRoot;
  differential_ = fromTangentShapeOperator(normal_, t1_, t2_, s(0, 0), 0.5 * (s(0, 1) + s(1, 0)), s(1, 1));
  status_ = neighborCount_ < stableNeighbors ? FitStatus::unstable : FitStatus::stable;
  return status_;
}

}  // namespace pcflow
