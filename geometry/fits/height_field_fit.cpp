#include "pcflow/geometry/fits/height_field_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pcflow {

namespace {

// Smallest squared Cholesky pivot, relative to the largest, below which the
// normal equations are called singular: points spread over a disk give about
// 1e-4 at degree 4; points on a line leave a whole direction of the
// polynomial space unconstrained (1e-16, rounding).
constexpr double minPivotRatio = 1e-10;

}  // namespace

void HeightFieldFit::init(const Vec3& query, const TangentFrame& frame, const HeightFieldOptions& options) {
  if (options.degree < 1 || options.degree > maxDegree)
    throw std::invalid_argument("height field fit: the degree must be 1 to 4, got " + std::to_string(options.degree));
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    throw std::invalid_argument("height field fit: the scale must be a positive finite number");
  query_ = query;
  frame_ = frame;
  degree_ = options.degree;
  scale_ = options.scale;
  normalMatrix_.setZero();
  rightHandSide_.setZero();
  coefficients_.setZero();
  neighborCount_ = 0;
  status_ = FitStatus::undefined;
}

int HeightFieldFit::coefficientIndex(int i, int j) const {
  const int total = i + j;  // monomials of lower total degree come first
  return total * (total + 1) / 2 + j;
}

int HeightFieldFit::basis(double u, double v, Basis& phi) const {
  // degree by degree: the monomials of total degree t + 1 are those of
  // degree t times u, and the last one times v (the order of coefficientIndex)
  phi[0] = 1;
  int first = 0;  // index of u^t, the first monomial of degree t
  for (int total = 1; total <= degree_; ++total) {
    const int next = first + total;
    for (int j = 0; j < total; ++j) phi[next + j] = phi[first + j] * u;
    phi[next + total] = phi[first + total - 1] * v;
    first = next;
  }
  return coefficientCount(degree_);
}

void HeightFieldFit::add(const Vec3& p, double w) {
  if (!(w > 0.0) || !(w < std::numeric_limits<double>::infinity())) return;
  const Vec3 q = (p - query_) / scale_;  // eq. 30, in the query's frame
  Basis phi;
  const int count = basis(q.dot(frame_.tangent), q.dot(frame_.bitangent), phi);
  // the lower triangle of the degree's own block only (21 products for degree 2, not 15 x 15),
  // column by column: contiguous in the column-major matrix (each entry gets the same
  // single product whatever the order)
  const double h = q.dot(frame_.normal);
  Basis weighted;
  for (int a = 0; a < count; ++a) weighted[a] = w * phi[a];
  for (int b = 0; b < count; ++b)
    for (int a = b; a < count; ++a) normalMatrix_(a, b) += weighted[a] * phi[b];
  for (int a = 0; a < count; ++a) rightHandSide_[a] += weighted[a] * h;
  ++neighborCount_;
}

FitStatus HeightFieldFit::finalize() {
  status_ = FitStatus::undefined;
  coefficients_.setZero();
  const int count = coefficientCount(degree_);
  if (neighborCount_ < static_cast<std::size_t>(count)) return status_;
  // eq. 31 as normal equations on the degree's own block (a fixed-capacity
  // matrix: no allocation), scaled to unit trace.
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, maxCoefficients, maxCoefficients>;
  const double trace = normalMatrix_.topLeftCorner(count, count).trace();
  if (!(trace > 0) || !std::isfinite(trace)) return status_;
  const Block m = normalMatrix_.topLeftCorner(count, count) / trace;  // LLT reads the lower triangle, the one filled
  const Eigen::LLT<Block> solver(m);
  if (solver.info() != Eigen::Success) return status_;
  const auto pivots = solver.matrixLLT().diagonal().cwiseAbs2();
  if (!(pivots.minCoeff() > minPivotRatio * pivots.maxCoeff())) return status_;
  coefficients_.head(count) = solver.solve(rightHandSide_.head(count) / trace);
  if (!coefficients_.allFinite()) {
    coefficients_.setZero();
    return status_;
  }
  status_ = neighborCount_ < static_cast<std::size_t>(2 * count) ? FitStatus::unstable : FitStatus::stable;
  return status_;
}

namespace {

using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, HeightFieldFit::maxCoefficients,
                            HeightFieldFit::maxCoefficients>;
using BlockColumn = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, HeightFieldFit::maxCoefficients, 1>;

// (Phi^T W Phi)^-1 e_0 by the factorisation finalize() accepted (of the
// matrix scaled to unit trace)
template <typename Matrix>
BlockColumn heightFunctional(const Matrix& normalMatrix, int count) {
  const double trace = normalMatrix.topLeftCorner(count, count).trace();
  const Block m = normalMatrix.topLeftCorner(count, count) / trace;
  return Eigen::LLT<Block>(m).solve(BlockColumn::Unit(count, 0)) / trace;
}

}  // namespace

double HeightFieldFit::heightNoiseGain(std::span<const Vec3> points, std::span<const double> weights) const {
  const int count = coefficientCount(degree_);
  const BlockColumn functional = heightFunctional(normalMatrix_, count);
  double sum = 0;
  for (std::size_t j = 0; j < points.size(); ++j) {
    const double w = weights[j];
    if (!(w > 0.0) || !(w < std::numeric_limits<double>::infinity())) continue;  // as add() ignores them
    const Vec3 q = (points[j] - query_) / scale_;
    Basis phi;
    basis(q.dot(frame_.tangent), q.dot(frame_.bitangent), phi);
    const double l = w * phi.head(count).dot(functional);
    sum += l * l;
  }
  return std::sqrt(sum);
}

double HeightFieldFit::heightNoiseGainBound() const {
  return std::sqrt(std::max(heightFunctional(normalMatrix_, coefficientCount(degree_))[0], 0.0));
}

// In scaled coordinates (u~ = u / s, h~ = h / s): h = s h~, h_u = h~_u~,
// h_uu = h~_u~u~ / s.
double HeightFieldFit::height() const { return scale_ * coefficients_[0]; }

double HeightFieldFit::residual(const Vec3& p) const {
  const Vec3 q = (p - query_) / scale_;
  Basis phi;
  const int count = basis(q.dot(frame_.tangent), q.dot(frame_.bitangent), phi);
  return scale_ * (q.dot(frame_.normal) - phi.head(count).dot(coefficients_.head(count)));
}

Eigen::Vector2d HeightFieldFit::gradient() const {
  return {coefficients_[coefficientIndex(1, 0)], coefficients_[coefficientIndex(0, 1)]};
}

Eigen::Vector3d HeightFieldFit::hessian() const {
  if (degree_ < 2) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d(2 * coefficients_[coefficientIndex(2, 0)], coefficients_[coefficientIndex(1, 1)],
                         2 * coefficients_[coefficientIndex(0, 2)]) /
         scale_;
}

Vec3 HeightFieldFit::surfaceNormal() const { return differential().normal; }

SurfaceDifferential HeightFieldFit::differential() const { return heightFieldDifferential(frame_, gradient(), hessian()); }

SurfaceDifferential heightFieldDifferential(const TangentFrame& frame, const Eigen::Vector2d& g,
                                            const Eigen::Vector3d& hs) {
  // X(u, v) = query + u t + v b + h(u, v) n: X_u = t + h_u n, X_v = b + h_v n.
  const Vec3 xu = frame.tangent + g.x() * frame.normal;
  const Vec3 xv = frame.bitangent + g.y() * frame.normal;
  const Vec3 normal = (frame.normal - g.x() * frame.tangent - g.y() * frame.bitangent).normalized();
  // Second fundamental form with the fitted surface's unit normal N, signed
  // as pcflow signs curvature: II_ab = -X_ab . N = -h_ab (n . N).
  const double nDotN = frame.normal.dot(normal);
  Eigen::Matrix2d second;
  second << -hs[0] * nDotN, -hs[1] * nDotN, -hs[1] * nDotN, -hs[2] * nDotN;
  // In an orthonormal basis (e1, e2) of the tangent plane, where the shape
  // operator I^-1 II is the symmetric G^-T II G^-1 with G = [e_i . X_a].
  const Vec3 e1 = xu.normalized();
  const Vec3 e2 = normal.cross(e1);
  Eigen::Matrix2d frameChange;
  frameChange << e1.dot(xu), e1.dot(xv), e2.dot(xu), e2.dot(xv);
  const Eigen::Matrix2d inverse = frameChange.inverse();
  const Eigen::Matrix2d shape = inverse.transpose() * second * inverse;
  return fromTangentShapeOperator(normal, e1, e2, shape(0, 0), 0.5 * (shape(0, 1) + shape(1, 0)), shape(1, 1));
}

}  // namespace pcflow
