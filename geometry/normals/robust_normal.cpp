#include "pcflow/geometry/normals/robust_normal.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/parallel.hpp"

namespace pcflow {
namespace {

// An orthonormal basis (u, v) of the tangent plane T_n S^2, |n| = 1, from
// the coordinate axis least aligned with n.
void tangentBasis(const Vec3& n, Vec3& u, Vec3& v) {
  const Vec3 axis = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  u = (axis - axis.dot(n) * n).normalized();
  v = n.cross(u);
}

}  // namespace

void RobustNeighborhood::init(const Vec3& r, double sigmaG, double sigmaW) {
  r_ = r;
  sigmaG_ = sigmaG;
  halfInvSqSigmaG_ = 0.5 / (sigmaG * sigmaG);
  sigmaW_ = sigmaW;
  halfInvSqSigmaW_ = 0.5 / (sigmaW * sigmaW);
  offsets_.clear();
  weights_.clear();
}

void RobustNeighborhood::add(const Vec3& q) {
  const Vec3 d = q - r_;
  offsets_.push_back(d);
  weights_.push_back(std::exp(-d.squaredNorm() * halfInvSqSigmaW_));  // Psi_w = w
}

double RobustNeighborhood::psiG(double x) const { return std::exp(-x * x * halfInvSqSigmaG_); }

double RobustNeighborhood::objective(const Vec3& n, double t) const {
  // g(x) = sigma_g^2 (1 - exp(-x^2 / (2 sigma_g^2))), through expm1 so that
  // small heights keep their digits.
  double sum = 0;
  for (std::size_t j = 0; j < offsets_.size(); ++j) {
    const double e = n.dot(offsets_[j]) - t;
    sum += -std::expm1(-e * e * halfInvSqSigmaG_) * weights_[j];
  }
  return sigmaG_ * sigmaG_ * sum;
}

Mat3 RobustNeighborhood::weightedMoments(const Vec3& n) const {
  // eq. 4, the upper triangle accumulated
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (std::size_t j = 0; j < offsets_.size(); ++j) {
    const Vec3& d = offsets_[j];
    const double c = weights_[j] * psiG(n.dot(d));
    const Vec3 cd = c * d;
    xx += cd.x() * d.x();
    xy += cd.x() * d.y();
    xz += cd.x() * d.z();
    yy += cd.y() * d.y();
    yz += cd.y() * d.z();
    zz += cd.z() * d.z();
  }
  Mat3 m;
  m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return m;
}

bool RobustNeighborhood::smallestEigenvector(const Mat3& m, const Vec3& side, Vec3& smallest, Vec3* middle) {
  if (!m.allFinite()) return false;
  // compute(), not computeDirect(): the closed-form roots lose the smallest
  // eigenvector on flat neighborhoods (lambda0 << lambda2), the case that
  // matters; see PlaneFit::finalize and its test.
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(m, Eigen::ComputeEigenvectors);
  if (solver.info() != Eigen::Success) return false;
  const Vec3& lambda = solver.eigenvalues();
  if (!(lambda[1] > degenerateSpread * lambda[2])) return false;
  const Vec3 column = solver.eigenvectors().col(0);
  smallest = column.dot(side) < 0 ? Vec3(-column) : column;
  if (middle) *middle = solver.eigenvectors().col(1);
  return true;
}

bool RobustNeighborhood::eigenStep(const Vec3& n, Vec3& next) const {
  return smallestEigenvector(weightedMoments(n), n, next);
}

Vec3 RobustNeighborhood::eigenIteration(Vec3 n, const RobustNormalOptions& options) const {
  for (int k = 1; k < options.iterations; ++k) {
    Vec3 next;
    // a degenerate M(n_k) (the heights' weights all but vanish) keeps n_k
    if (!eigenStep(n, next)) break;
    const bool settled = (next - n).norm() < options.angleTolerance;
    n = next;
    if (settled) break;
  }
  return n;
}

void RobustNeighborhood::halfNormals(const Vec3& axis, Vec3 (&normals)[2], bool (&found)[2]) const {
  // per half: sum w, sum w d, sum w d d^T (r itself, d = 0, in neither)
  double weight[2] = {0, 0};
  std::size_t count[2] = {0, 0};
  Vec3 first[2] = {Vec3::Zero(), Vec3::Zero()};
  Mat3 second[2] = {Mat3::Zero(), Mat3::Zero()};
  for (std::size_t j = 0; j < offsets_.size(); ++j) {
    const Vec3& d = offsets_[j];
    const double along = d.dot(axis);
    if (along == 0) continue;
    const int half = along > 0 ? 0 : 1;
    weight[half] += weights_[j];
    ++count[half];
    first[half] += weights_[j] * d;
    second[half].noalias() += weights_[j] * (d * d.transpose());
  }
  for (int half = 0; half < 2; ++half) {
    found[half] = false;
    if (count[half] < minNeighbors || !(weight[half] > 0)) continue;
    const Vec3 centroid = first[half] / weight[half];
    const Mat3 covariance = second[half] / weight[half] - centroid * centroid.transpose();
    if (!covariance.allFinite()) continue;
    // a start only, which eq. 5 refines: the closed-form roots suffice
    Eigen::SelfAdjointEigenSolver<Mat3> solver;
    solver.computeDirect(covariance, Eigen::ComputeEigenvectors);
    const Vec3& lambda = solver.eigenvalues();
    if (!(lambda[1] > degenerateSpread * lambda[2])) continue;
    normals[half] = solver.eigenvectors().col(0);
    found[half] = normals[half].allFinite();
  }
}

FitStatus RobustNeighborhood::robustNormal(const RobustNormalOptions& options, Vec3& normal) const {
  normal.setZero();
  if (offsets_.size() < minNeighbors) return FitStatus::undefined;
  Vec3 first, middleAxis;
  // eq. 5 from n_0 = 0: the plain second moments M(0)
  if (!smallestEigenvector(weightedMoments(Vec3::Zero()), Vec3::Zero(), first, &middleAxis))
    return FitStatus::undefined;
  Vec3 n = eigenIteration(first, options);
  if (options.splitStarts) {
    // Near an edge M(0) mixes both faces: its smallest eigenvector tilts
    // towards their bisector and its middle one points across the edge, so
    // the half of the neighborhood away from the edge lies on r's face. The
    // lowest F of the three stationary points is the dominant plane.
    // A start within sigma_g / sigma_w radians of n moves no height by more
    // than sigma_g within sigma_w of r: the weights Psi_g that eq. 5 starts
    // from are those n already settled with, the basin n's own. Skipping it
    // spares the iterations on faces, where every half agrees.
    const double sameBasin = std::cos(sigmaG_ / sigmaW_);
    Vec3 halves[2];
    bool found[2];
    halfNormals(middleAxis, halves, found);
    double lowest = objective(n, 0);
    for (int half = 0; half < 2; ++half) {
      if (!found[half] || std::abs(halves[half].dot(n)) > sameBasin) continue;
      const Vec3 candidate = eigenIteration(halves[half], options);
      const double value = objective(candidate, 0);
      if (value < lowest) {
        lowest = value;
        n = candidate;
      }
    }
  }
  if (options.newton) n = newtonNormal(n, 0, options.newtonIterations, options.angleTolerance);
  normal = n;
  return offsets_.size() < stableNeighbors ? FitStatus::unstable : FitStatus::stable;
}

double RobustNeighborhood::derivatives(const Vec3& n, double t, Vec3& gradient, Mat3& hessian) const {
  // g(e) = sigma_g^2 (1 - Psi_g(e)), g'(e) = e Psi_g(e), g''(e) = Psi_g(e) (1 - e^2 / sigma_g^2)
  double value = 0;
  gradient.setZero();
  hessian.setZero();
  for (std::size_t j = 0; j < offsets_.size(); ++j) {
    const Vec3& d = offsets_[j];
    const double e = n.dot(d) - t;
    const double psi = psiG(e);
    const double c = weights_[j] * psi;
    value += weights_[j] - c;
    gradient += (c * e) * d;
    hessian.noalias() += (c * (1 - 2 * e * e * halfInvSqSigmaG_)) * (d * d.transpose());
  }
  return sigmaG_ * sigmaG_ * value;
}

Vec3 RobustNeighborhood::newtonNormal(Vec3 n, double t, int maxIterations, double angleTolerance) const {
  // The scale of f's curvature, sum w |d|^2, sets the damping's floor and
  // first increase; sum w sigma_g^2 bounds f, and so its rounding.
  double curvatureScale = 0, weightSum = 0;
  for (std::size_t j = 0; j < offsets_.size(); ++j) {
    curvatureScale += weights_[j] * offsets_[j].squaredNorm();
    weightSum += weights_[j];
  }
  if (!(curvatureScale > 0)) return n;
  const double dampingFloor = 1e-9 * curvatureScale;
  const double rounding = 64 * std::numeric_limits<double>::epsilon() * weightSum * sigmaG_ * sigmaG_;
  constexpr int maxRejections = 20;
  double damping = 0;
  Vec3 gradient, candidateGradient;
  Mat3 hessian, candidateHessian;
  double value = derivatives(n, t, gradient, hessian);
  for (int step = 0; step < maxIterations; ++step) {
    // §4.2: on T_n S^2 the gradient is (I - n n^T) grad f and the Hessian
    // H_f - lambda I, lambda = n . grad f; in the basis (u, v) the system of
    // Algorithm 4.1 step i) is 2x2, so n's own direction, which makes the
    // paper's 3x3 systems singular, never enters.
    const double lambda = n.dot(gradient);
    Vec3 u, v;
    tangentBasis(n, u, v);
    const Eigen::Vector2d b(u.dot(gradient), v.dot(gradient));
    if (b.isZero(0)) return n;
    const Vec3 hu = hessian * u, hv = hessian * v;
    const double a00 = u.dot(hu) - lambda, a01 = u.dot(hv), a11 = v.dot(hv) - lambda;
    // Levenberg-Marquardt: damping makes A + damping I positive definite
    // (its smallest eigenvalue at least dampingFloor), so the step descends.
    const double smallest = 0.5 * (a00 + a11) - std::hypot(0.5 * (a00 - a11), a01);
    damping = std::max(damping, dampingFloor - smallest);
    bool accepted = false;
    for (int attempt = 0; attempt <= maxRejections && !accepted; ++attempt) {
      const double d00 = a00 + damping, d11 = a11 + damping;
      const double det = d00 * d11 - a01 * a01;
      const Eigen::Vector2d x(-(d11 * b[0] - a01 * b[1]) / det, -(d00 * b[1] - a01 * b[0]) / det);
      const Vec3 tangent = x[0] * u + x[1] * v;
      const double angle = tangent.norm();
      if (!std::isfinite(angle)) return n;
      // Algorithm 4.1 step ii): the geodesic exp_n(tangent)
      const Vec3 candidate = (std::cos(angle) * n + std::sin(angle) / angle * tangent).normalized();
      // a step this short changes f by less than its rounding: the last one
      if (angle < angleTolerance) return candidate;
      const double candidateValue = derivatives(candidate, t, candidateGradient, candidateHessian);
      if (candidateValue <= value + rounding) {
        accepted = true;
        n = candidate;
        value = std::min(value, candidateValue);
        gradient = candidateGradient;
        hessian = candidateHessian;
        damping *= 0.25;
      } else {
        damping = std::max(4 * damping, 1e-3 * curvatureScale);
      }
    }
    if (!accepted) return n;  // no descent left that rounding can see
  }
  return n;
}

double RobustNeighborhood::heightStep(const Vec3& n, double t) const {
  double numerator = 0, denominator = 0;
  for (std::size_t j = 0; j < offsets_.size(); ++j) {
    const double h = n.dot(offsets_[j]);
    const double c = psiG(h - t) * weights_[j];
    numerator += c * h;
    denominator += c;
  }
  return denominator > 0 ? numerator / denominator : t;
}

double RobustNeighborhood::robustHeight(const Vec3& n, double t, double tolerance, int maxSteps) const {
  for (int step = 0; step < maxSteps; ++step) {
    const double next = heightStep(n, t);
    const bool settled = std::abs(next - t) < tolerance;
    t = next;
    if (settled) break;
  }
  return t;
}

void checkRobustInputs(const char* who, Positions points, const NeighborLists& neighbors, double sigmaG,
                       double sigmaW) {
  const std::string prefix = std::string(who) + ": ";
  if (!(sigmaG > 0) || !std::isfinite(sigmaG))
    throw std::invalid_argument(prefix + "sigma_g must be a positive finite length, got " + std::to_string(sigmaG));
  if (!(sigmaW > 0) || !std::isfinite(sigmaW))
    throw std::invalid_argument(prefix + "sigma_w must be a positive finite length, got " + std::to_string(sigmaW));
  checkFinitePoints(who, points, 3);
  checkNeighborLists(who, neighbors, points.size());
}

RobustNormals robustNormals(Positions points, const NeighborLists& neighbors, const RobustNormalOptions& options,
                            const ProgressFn& progress) {
  checkRobustInputs("robust normals", points, neighbors, options.sigmaG, options.sigmaW);
  if (options.iterations < 1)
    throw std::invalid_argument("robust normals: iterations must be 1 or more, got " +
                                std::to_string(options.iterations));
  if (options.newtonIterations < 0)
    throw std::invalid_argument("robust normals: newtonIterations must be 0 or more, got " +
                                std::to_string(options.newtonIterations));
  if (!(options.angleTolerance >= 0) || !std::isfinite(options.angleTolerance))
    throw std::invalid_argument("robust normals: the angle tolerance must be 0 or a positive finite number");
  const std::size_t n = points.size();
  RobustNormals result;
  result.normal.resize(n);
  result.status.resize(n);
  parallelFor(
      n,
      [&](std::size_t i) {
        thread_local RobustNeighborhood hood;
        hood.init(points[i], options.sigmaG, options.sigmaW);
        for (Index j : neighbors.of(i)) hood.add(points[j]);
        result.status[i] = hood.robustNormal(options, result.normal[i]);
      },
      progress);
  return result;
}

}  // namespace pcflow
