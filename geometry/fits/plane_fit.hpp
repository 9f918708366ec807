// geometry/fits/plane_fit.hpp — weighted covariance plane (survey §4.2.1,
// eq. 25–28): the plane through the weighted barycenter, orthogonal to the
// direction of least weighted variance.
#pragma once
#include <cstddef>
#include <limits>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// A Ponca-style accumulator: init(query), add(neighbor, weight) for each
// neighbor, finalize(), then read the frame.
//
//   PlaneFit fit;
//   fit.init(p[i]);
//   for (Index j : nbrs.of(i)) fit.add(p[j], kernelWeight(kernel, (p[j] - p[i]).norm() / r));
//   if (fit.finalize() != FitStatus::undefined) normal[i] = fit.normal();
//
// Sums are taken in a frame centred at the query (p - query), so a cloud
// 10^6 units from the origin gives the normals it gives at the origin: the
// moments stay of the size of the neighborhood instead of 10^12.
class PlaneFit {
 public:
  // Fewer neighbors of positive weight: undefined (a plane needs 3 points).
  static constexpr std::size_t minNeighbors = 3;
  // Fewer: unstable. With 3 to 5 points the smallest eigenvalue is decided by
  // one or two points, so noise of the size of the spread flips the normal.
  static constexpr std::size_t stableNeighbors = 6;
  // lambda1 <= degenerateSpread * lambda2: undefined. The points are then on a
  // line (or all identical, lambda2 = 0), and every direction orthogonal to
  // the line fits equally well. Rounding alone leaves lambda1 / lambda2 of
  // order 1e-14 on exactly collinear points; a genuine strip 10^-5 times as
  // wide as it is long still counts as a line.
  static constexpr double degenerateSpread = 1e-10;

  // Starts a fit at `query` (usually the point whose frame is wanted).
  void init(const Vec3& query) {
    query_ = query;
    weightSum_ = 0;
    sum_.setZero();
    xx_ = xy_ = xz_ = yy_ = yz_ = zz_ = 0;
    neighborCount_ = 0;
    status_ = FitStatus::undefined;
  }

  // One neighbor with its kernel weight. Weights that are not positive and
  // finite (0 outside the kernel's support, NaN) contribute nothing and are
  // not counted.
  void add(const Vec3& p, double w) {
    if (!(w > 0.0) || !(w < std::numeric_limits<double>::infinity())) return;
    const Vec3 q = p - query_;
    const Vec3 wq = w * q;
    weightSum_ += w;
    sum_ += wq;
    xx_ += wq.x() * q.x();
    xy_ += wq.x() * q.y();
    xz_ += wq.x() * q.z();
    yy_ += wq.y() * q.y();
    yz_ += wq.y() * q.z();
    zz_ += wq.z() * q.z();
    ++neighborCount_;
  }

  // Solves for the frame. undefined: fewer than minNeighbors neighbors of
  // positive weight, a degenerate spread (see degenerateSpread) or non-finite
  // input; unstable: fewer than stableNeighbors; stable otherwise.
  FitStatus finalize();

  FitStatus status() const { return status_; }

  // u0 (eq. 26): unit, unoriented; the zero vector when undefined.
  Vec3 normal() const { return normal_; }
  // u1 (eq. 27), the direction of middle variance; zero when undefined.
  Vec3 tangent() const { return tangent_; }
  // u2 (eq. 28), taken as normal() x tangent() so that (u0, u1, u2) is a
  // right-handed frame; zero when undefined.
  Vec3 bitangent() const { return bitangent_; }

  // The weighted barycenter, in the cloud's coordinates (the query when the
  // weight sum is 0).
  Vec3 centroid() const { return centroid_; }
  // lambda0 <= lambda1 <= lambda2 of eq. 25 (normalised by the weight sum),
  // clamped at 0 against rounding; reported whenever the weight sum is
  // positive, even if the status is undefined; zero otherwise.
  Vec3 eigenvalues() const { return eigenvalues_; }
  // lambda0 / (lambda0 + lambda1 + lambda2): 0 on a plane, 1/3 at most
  // (isotropic); 0 when the trace is 0.
  double surfaceVariation() const { return surfaceVariation_; }

  // Neighbors added with a positive weight.
  std::size_t neighborCount() const { return neighborCount_; }
  double weightSum() const { return weightSum_; }

 private:
  Vec3 query_ = Vec3::Zero();
  double weightSum_ = 0;
  Vec3 sum_ = Vec3::Zero();                                // sum w q, q = p - query
  double xx_ = 0, xy_ = 0, xz_ = 0, yy_ = 0, yz_ = 0, zz_ = 0;  // sum w q q^T
  std::size_t neighborCount_ = 0;

  FitStatus status_ = FitStatus::undefined;
  Vec3 normal_ = Vec3::Zero();
  Vec3 tangent_ = Vec3::Zero();
  Vec3 bitangent_ = Vec3::Zero();
  Vec3 centroid_ = Vec3::Zero();
  Vec3 eigenvalues_ = Vec3::Zero();
  double surfaceVariation_ = 0;
};

}  // namespace pcflow
