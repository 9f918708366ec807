#include "pcflow/geometry/fits/shape_operator_fit.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <tuple>

namespace pcflow {

void ShapeOperatorFit::init(const Vec3& query, const Vec3& normal) {
  query_ = query;
  normal_ = normal;
  std::tie(t1_, t2_) = tangentBasis(normal.allFinite() ? normal : Vec3::UnitZ());
  sumVD_.setZero();
  sumDD_.setZero();
  neighborCount_ = 0;
  differential_ = {};
  status_ = FitStatus::undefined;
}

void ShapeOperatorFit::add(const Vec3& p, const Vec3& normal, double w) {
  if (!(w > 0.0) || !(w < std::numeric_limits<double>::infinity()) || !normal.allFinite()) return;
  const Vec3 offset = p - query_, change = normal - normal_;
  const Eigen::Vector2d d(t1_.dot(offset), t2_.dot(offset));  // eq. 23
  const Eigen::Vector2d v(t1_.dot(change), t2_.dot(change));  // eq. 24
  sumVD_ += w * v * d.transpose();
  sumDD_ += w * d * d.transpose();
  ++neighborCount_;
}

FitStatus ShapeOperatorFit::finalize() {
  status_ = FitStatus::undefined;
  differential_ = {};
  if (neighborCount_ < minNeighbors || !(std::abs(normal_.squaredNorm() - 1) < 1e-6)) return status_;
  // collinear offsets leave sum d d^T singular (PlaneFit's threshold)
  const double trace = sumDD_.trace(), det = sumDD_.determinant();
  if (!(det > 1e-10 * trace * trace) || !std::isfinite(det)) return status_;
  const Eigen::Matrix2d w = sumVD_ * sumDD_.inverse();  // eq. 22
  const double offDiagonal = 0.5 * (w(0, 1) + w(1, 0));
  differential_ = fromTangentShapeOperator(normal_, t1_, t2_, w(0, 0), offDiagonal, w(1, 1));
  status_ = neighborCount_ < stableNeighbors ? FitStatus::unstable : FitStatus::stable;
  return status_;
}

}  // namespace pcflow
