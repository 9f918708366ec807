// TEMPORARY (lead's local stand-in until the helper's lands): uniform weights only.
#include "pcflow/geometry/holes/floater_parameterization.hpp"
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include "pcflow/geometry/fits/plane_fit.hpp"
namespace pcflow {
FloaterParameterization floaterParameterize(Positions points, const NeighborLists& neighbors,
                                            std::span<const Index> loop, const FloaterOptions& o) {
  const std::size_t n = points.size();
  std::vector<int> bidx(n, -1);
  for (std::size_t k = 0; k < loop.size(); ++k) bidx[loop[k]] = int(k);
  std::vector<double> cum(loop.size() + 1, 0);
  for (std::size_t k = 0; k < loop.size(); ++k) cum[k + 1] = cum[k] + (points[loop[(k + 1) % loop.size()]] - points[loop[k]]).norm();
  FloaterParameterization out;
  out.uv.assign(n, Eigen::Vector2d::Zero());
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const double a = 2 * std::numbers::pi * cum[k] / cum.back();
    out.uv[loop[k]] = {std::cos(a), std::sin(a)};
  }
  if (o.boundary == FloaterBoundary::free) {  // stand-in: PCA projection
    PlaneFit fit; fit.init(points[0]); for (const Vec3& p : points) fit.add(p, 1); fit.finalize();
    for (std::size_t i = 0; i < n; ++i) { Vec3 d = points[i] - points[0]; out.uv[i] = {d.dot(fit.tangent()), d.dot(fit.bitangent())}; }
    out.stretch = 1; return out;
  }
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd bu = Eigen::VectorXd::Zero(n), bv = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < n; ++i) {
    t.emplace_back(i, i, 1.0);
    if (bidx[i] >= 0) { bu[i] = out.uv[i].x(); bv[i] = out.uv[i].y(); continue; }
    std::vector<Index> nb;
    for (Index j : neighbors.of(i)) if (j != i) nb.push_back(j);
    if (nb.size() < 3) throw std::invalid_argument("point " + std::to_string(i) + " has fewer than 3 neighbors");
    for (Index j : nb) t.emplace_back(i, j, -1.0 / nb.size());
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  if (lu.info() != Eigen::Success) throw std::invalid_argument("singular");
  Eigen::VectorXd u = lu.solve(bu), v = lu.solve(bv);
  for (std::size_t i = 0; i < n; ++i) out.uv[i] = {u[i], v[i]};
  out.stretch = 1;
  return out;
}
std::vector<Index> orderBoundaryLoop(Positions points, std::span<const Index> boundary) {
  PlaneFit fit; fit.init(points[0]);
  for (const Vec3& p : points) fit.add(p, 1);
  fit.finalize();
  Vec3 c = Vec3::Zero(); for (Index i : boundary) c += points[i]; c /= double(boundary.size());
  std::vector<std::pair<double, Index>> a;
  for (Index i : boundary) { Vec3 d = points[i] - c; a.emplace_back(std::atan2(d.dot(fit.bitangent()), d.dot(fit.tangent())), i); }
  std::sort(a.begin(), a.end());
  std::vector<Index> out; for (auto& [x, i] : a) out.push_back(i);
  return out;
}
}
