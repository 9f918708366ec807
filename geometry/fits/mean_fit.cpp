#include "pcflow/geometry/fits/mean_fit.hpp"

#include <cmath>
#include <limits>

namespace pcflow {

void MeanFit::init(const Vec3& query) {
  query_ = query;
  weightSum_ = 0;
  sumP_.setZero();
  sumN_.setZero();
  sumQQ_.setZero();
  neighborCount_ = 0;
  normal_.setZero();
  meanCurvature_ = 0;
  status_ = FitStatus::undefined;
}

void MeanFit::add(const Vec3& p, const Vec3& normal, double w) {
  if (!(w > 0.0) || !(w < std::numeric_limits<double>::infinity()) || !normal.allFinite()) return;
  const Vec3 q = p - query_;
  weightSum_ += w;
  sumP_ += w * q;
  sumN_ += w * normal;
  sumQQ_ += w * q * q.transpose();
  ++neighborCount_;
}

FitStatus MeanFit::finalize() {
  status_ = FitStatus::undefined;
  normal_.setZero();
  meanCurvature_ = 0;
  if (neighborCount_ < minNeighbors || !(weightSum_ > 0) || !(sumN_.squaredNorm() > 0)) return status_;
  const Vec3 normal = sumN_.normalized();  // eq. 16
  const Vec3 offset = sumP_ / weightSum_;  // eq. 13: p̄ - x
  // m2 = mean |q|^2 - mean (q . n)^2, the tangential part of the second moment
  const double m2 = (sumQQ_.trace() - normal.dot(sumQQ_ * normal)) / weightSum_;
  if (!(m2 > 0) || !std::isfinite(m2)) return status_;
  normal_ = normal;
  meanCurvature_ = -2 * offset.dot(normal) / m2;  // eq. 15, signed (see the header)
  status_ = neighborCount_ < stableNeighbors ? FitStatus::unstable : FitStatus::stable;
  return status_;
}

}  // namespace pcflow
