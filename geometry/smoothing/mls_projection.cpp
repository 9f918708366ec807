#include "pcflow/geometry/smoothing/mls_projection.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/fits/height_field_fit.hpp"
#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {
namespace {

// Everything below works on the offsets a_i = (p_i - r) / L, in units of the
// reach L = min(h, farthest neighbor distance), in which
// theta(d) = exp(-c |a|^2) with c = (L / h)^2 in (0, 1] (exactly 1 for the
// default h, the farthest neighbor), and t is in units of L: the energy and
// its derivatives are then of order 1 whatever the cloud's units and h.
// Scaling by h instead broke on wide kernels: with h = 3 diagonals every
// |a| < 1/3, the quadric's x^2 terms below 1e-2 of the constant one, its
// normal equations' pivots below the singularity threshold 1e-10, and every
// point came out undefined.

// Right-handed orthonormal frame (e_x, e_y, n) around a unit n, continuous
// away from n_z = 0 (Duff et al. 2017, "Building an orthonormal basis,
// revisited").
TangentFrame frameAround(const Vec3& n) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  const Vec3 tangent(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  const Vec3 bitangent(b, sign + n.y() * n.y() * a, -n.y());
  return {tangent, bitangent, n};
}

// The PCA start of step 1: at t = 0, E(n, 0) = n^T (sum theta_i a_i a_i^T) n,
// minimised over unit n by the smallest eigenvector (the notes' "t = 0,
// solve for the initial n"). Covariance about r,
// not about the centroid: that is E at t = 0. computeDirect (closed form):
// its small eigenvector is only good to a few digits when the neighborhood
// is flat, which the Newton steps then refine to rounding.
struct PcaStart {
  Vec3 normal = Vec3::Zero();
  bool defined = false;
};

PcaStart pcaStart(std::span<const Vec3> offsets, double c, std::span<double> weights) {
  Mat3 moments = Mat3::Zero();
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const Vec3& a = offsets[i];
    weights[i] = std::exp(-c * a.squaredNorm());
    moments.selfadjointView<Eigen::Lower>().rankUpdate(a, weights[i]);
  }
  moments = moments.selfadjointView<Eigen::Lower>();
  if (!moments.allFinite()) return {};
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(moments);
  const Vec3 lambda = solver.eigenvalues();
  // on a line (or a point) every normal of the line fits: no plane
  if (!(lambda[1] > PlaneFit::degenerateSpread * lambda[2])) return {};
  const Vec3 normal = solver.eigenvectors().col(0).normalized();
  if (!normal.allFinite()) return {};
  return {normal, true};
}

// E, its gradient and Hessian in the coordinates (u_x, u_y, t) at u = 0,
// where n(u) = exp_n(u_x e_x + u_y e_y) turns n on S^2; to second order
// n(u) = n + u_x e_x + u_y e_y - |u|^2 n / 2.
struct PlaneTerms {
  double energy = 0;
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
};

// weights: theta(|a_i - t n|) of each neighbor; read when `knownWeights`
// (t = 0, from the PCA start), written otherwise.
PlaneTerms planeTerms(std::span<const Vec3> offsets, const TangentFrame& frame, double t, double c,
                      std::span<double> weights, bool knownWeights) {
  // Each term is F(d, t) = e^2 w with d = n.a, e = d - t and
  // w = exp(phi), phi = -c |a - t n|^2 = -c (|a|^2 - 2 t d + t^2):
  // phi_d = 2ct, phi_t = 2ce, phi_dd = 0, phi_dt = 2c, phi_tt = -2c, so
  //   F_d  = 2 w e (1 + c e t)                F_t  = 2 w e (c e^2 - 1)
  //   F_dd = w (2 + 8 c e t + 4 c^2 t^2 e^2)  F_dt = w (6 c e^2 + 4 c^2 t e^3 - 4 c e t - 2)
  //   F_tt = w (4 c^2 e^4 - 10 c e^2 + 2),
  // and with d(u) = d + u.b - |u|^2 d / 2, b = (e_x.a, e_y.a):
  //   dF/du = F_d b, d2F/du2 = F_dd b b^T - F_d d I, d2F/du dt = F_dt b.
  PlaneTerms terms;
  double huu = 0, huv = 0, hvv = 0, hut = 0, hvt = 0, htt = 0, gu = 0, gv = 0, gt = 0, curvature = 0;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const Vec3& a = offsets[i];
    const double d = frame.normal.dot(a);
    const double bu = frame.tangent.dot(a);
    const double bv = frame.bitangent.dot(a);
    const double e = d - t;
    if (!knownWeights) weights[i] = std::exp(-c * (a - t * frame.normal).squaredNorm());
    const double w = weights[i];
    const double we = w * e;
    const double ce = c * e;
    const double fd = 2 * we * (1 + ce * t);
    const double fdd = w * (2 + 4 * ce * t * (2 + ce * t));
    const double fdt = w * (6 * ce * e + 4 * t * ce * ce * e - 4 * ce * t - 2);
    terms.energy += we * e;
    gu += fd * bu;
    gv += fd * bv;
    gt += 2 * we * (ce * e - 1);
    huu += fdd * bu * bu;
    huv += fdd * bu * bv;
    hvv += fdd * bv * bv;
    curvature += fd * d;
    hut += fdt * bu;
    hvt += fdt * bv;
    htt += w * (4 * ce * ce * e * e - 10 * ce * e + 2);
  }
  terms.gradient << gu, gv, gt;
  terms.hessian << huu - curvature, huv, hut,  //
      huv, hvv - curvature, hvt,               //
      hut, hvt, htt;
  return terms;
}

// n turned by the tangent vector u_x e_x + u_y e_y (the exponential map).
Vec3 turned(const TangentFrame& frame, double ux, double uy) {
  const double angle = std::hypot(ux, uy);
  if (angle == 0) return frame.normal;
  const Vec3 direction = (ux * frame.tangent + uy * frame.bitangent) / angle;
  return (std::cos(angle) * frame.normal + std::sin(angle) * direction).normalized();
}

// x solving (H + mu I) x = b by Cholesky; false when H + mu I is not
// positive definite.
bool solvePositiveDefinite(const Eigen::Matrix3d& hessian, double mu, const Eigen::Vector3d& b, Eigen::Vector3d& x) {
  const double l00s = hessian(0, 0) + mu;
  if (!(l00s > 0)) return false;
  const double l00 = std::sqrt(l00s);
  const double l10 = hessian(1, 0) / l00, l20 = hessian(2, 0) / l00;
  const double l11s = hessian(1, 1) + mu - l10 * l10;
  if (!(l11s > 0)) return false;
  const double l11 = std::sqrt(l11s);
  const double l21 = (hessian(2, 1) - l20 * l10) / l11;
  const double l22s = hessian(2, 2) + mu - l20 * l20 - l21 * l21;
  if (!(l22s > 0)) return false;
  const double l22 = std::sqrt(l22s);
  const double y0 = b[0] / l00, y1 = (b[1] - l10 * y0) / l11, y2 = (b[2] - l20 * y0 - l21 * y1) / l22;
  x[2] = y2 / l22;
  x[1] = (y1 - l21 * x[2]) / l11;
  x[0] = (y0 - l10 * x[1] - l20 * x[2]) / l00;
  return x.allFinite();
}

// Levenberg-Marquardt damping of a Newton step whose Hessian is not
// positive definite or which does not lower E: H + mu I. Each step first
// tries mu = 0 (plain Newton, quadratic convergence near the minimum), then
// the damping that worked last divided by 4, times 4 for each failure; mu
// starts at 1e-6 of H's largest diagonal term. Kept from step to step, it
// saves the climb from 1e-6 where the Hessian stays indefinite for several
// steps (neighborhoods whose noise is of the order of h).
constexpr int maxDampings = 16;
constexpr double firstDamping = 1e-6;
constexpr double dampingFactor = 4;
// A step is kept when it lowers E, or raises it by no more than the sum's
// rounding: near the minimum a step of 1e-8 changes E by 1e-16 of itself,
// below what a sum of a few dozen terms resolves, and the step is still
// worth taking (Newton's next one is then 1e-16).
constexpr double energyRounding = 1e-13;

// Why a fit that needs `needed` neighbors failed on them. Only the
// neighbors at a distinct position other than the point's count: the point
// (a = 0) weighs 1 whatever h and tells nothing about the plane through it,
// and copies of one position add no information. The kernel is too narrow
// when Kish's effective number of the others, (sum w)^2 / sum w^2, is below
// `needed` and below half their number: the default kernel (h the farthest
// neighbor, every w in [e^-1, 1]) never goes below 4 e^-1 / (1 + e^-1)^2 =
// 0.79 of it, so only a kernel narrower than the neighborhood does.
// Kish's effective number of the neighbors other than the point itself,
// (sum w)^2 / sum w^2, and how many they are.
struct WeightedOthers {
  double effective = 0;
  std::size_t count = 0;
};

WeightedOthers weightedOthers(std::span<const Vec3> offsets, std::span<const double> weights) {
  WeightedOthers others;
  double sum = 0, squares = 0;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (offsets[i] == Vec3::Zero()) continue;
    ++others.count;
    sum += weights[i];
    squares += weights[i] * weights[i];
  }
  others.effective = squares > 0 ? sum * sum / squares : 0;
  return others;
}

MlsUndefinedCause failureCause(std::span<const Vec3> offsets, std::span<const double> weights, std::size_t needed) {
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < offsets.size(); ++i)
    distinct += offsets[i] != Vec3::Zero() &&
                std::find(offsets.begin(), offsets.begin() + std::ptrdiff_t(i), offsets[i]) == offsets.begin() + std::ptrdiff_t(i);
  if (distinct < needed) return MlsUndefinedCause::tooFewNeighbors;
  const WeightedOthers others = weightedOthers(offsets, weights);
  return others.effective < double(needed) && others.effective < 0.5 * double(others.count)
             ? MlsUndefinedCause::narrowKernel
             : MlsUndefinedCause::degenerate;
}

// Step 1 on scaled offsets (kernel exp(-c |a|^2)): Newton's method with
// Levenberg-Marquardt damping, every step kept inside |t| < h (1 / sqrt(c)
// in units of the reach), the basin of the local minimum near r (on a plane
// E(t) ~ t^2 exp(-t^2 / h^2) grows up to |t| = h and falls beyond it).
// `weights` ends with theta(|a_i - t n|) at the plane found (step 2's
// weights); `trialWeights` is scratch of the same size.
MlsReferencePlane referencePlane(std::span<const Vec3> offsets, double c, const MlsProjectionOptions& options,
                                 std::vector<double>& weights, std::vector<double>& trialWeights) {
  MlsReferencePlane plane;
  if (offsets.size() < PlaneFit::minNeighbors) return plane;
  const PcaStart start = pcaStart(offsets, c, weights);
  if (!start.defined) {
    plane.cause = failureCause(offsets, weights, PlaneFit::minNeighbors);
    return plane;
  }
  const double offsetLimit = 1 / std::sqrt(c);  // h in units of the reach; infinite when c underflows to 0
  TangentFrame frame = frameAround(start.normal);
  double t = 0;
  PlaneTerms terms = options.maxIterations > 0 ? planeTerms(offsets, frame, t, c, weights, true) : PlaneTerms{};
  double lastDamping = 0;
  while (plane.iterations < options.maxIterations) {
    const double smallest = firstDamping * std::max(terms.hessian.diagonal().cwiseAbs().maxCoeff(), 1e-300);
    bool stepped = false;
    double mu = 0;
    for (int damping = 0; damping <= maxDampings && !stepped; ++damping) {
      Eigen::Vector3d step;
      const bool solved = solvePositiveDefinite(terms.hessian, mu, -terms.gradient, step);
      // converged: an undamped step this small moves the plane by rounding only
      if (solved && mu == 0 && step.head<2>().norm() < options.tolerance && std::abs(step[2]) < options.tolerance) {
        plane.converged = true;
        break;
      }
      if (solved && std::abs(t + step[2]) < offsetLimit) {
        const TangentFrame trialFrame = frameAround(turned(frame, step[0], step[1]));
        const PlaneTerms trial = planeTerms(offsets, trialFrame, t + step[2], c, trialWeights, false);
        if (trial.energy <= terms.energy * (1 + energyRounding)) {
          weights.swap(trialWeights);
          frame = trialFrame;
          t += step[2];
          terms = trial;
          stepped = true;
          lastDamping = mu;
        }
      }
      mu = mu == 0 ? std::max(lastDamping / dampingFactor, smallest) : dampingFactor * mu;
    }
    if (!stepped) break;
    ++plane.iterations;
  }
  // maxIterations = 0 keeps the start, which is what was asked for
  plane.converged = plane.converged || options.maxIterations == 0;
  plane.normal = frame.normal;
  plane.offset = t;
  plane.status = plane.converged ? (offsets.size() < PlaneFit::stableNeighbors ? FitStatus::unstable : FitStatus::stable)
                                 : FitStatus::unstable;
  plane.cause = MlsUndefinedCause::none;
  return plane;
}

FitStatus worse(FitStatus a, FitStatus b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

// Steps 1 and 2 on offsets in units of the reach; `reach` turns the results
// back into lengths.
MlsPointProjection projectOffsets(std::span<const Vec3> offsets, const Vec3& query, double reach, double c,
                                  const MlsProjectionOptions& options) {
  MlsPointProjection result;
  result.position = query;
  thread_local std::vector<double> weights, trialWeights;
  weights.resize(offsets.size());
  trialWeights.resize(offsets.size());
  MlsReferencePlane plane = referencePlane(offsets, c, options, weights, trialWeights);
  if (plane.status == FitStatus::undefined) {
    plane.offset *= reach;
    result.plane = plane;
    result.cause = plane.cause;
    return result;
  }
  // Step 2: g over the frame centred at q = t n (scaled), weights
  // theta(|p_i - q|): those of step 1 at its last plane.
  const TangentFrame frame = frameAround(plane.normal);
  const Vec3 q = plane.offset * plane.normal;
  HeightFieldFit fit;
  fit.init(q, frame, {.degree = options.degree, .scale = 1});
  for (std::size_t i = 0; i < offsets.size(); ++i) fit.add(offsets[i], weights[i]);
  const FitStatus heightStatus = fit.finalize();
  // q + g(0, 0) n - r, in units of the reach: a move along n
  const double move = plane.offset + fit.height();
  plane.offset *= reach;
  result.plane = plane;
  if (heightStatus == FitStatus::undefined) {
    result.cause = failureCause(offsets, weights, std::size_t(HeightFieldFit::coefficientCount(options.degree)));
    return result;
  }
  // A fit that does not reduce the neighbors' noise, or moves the point out of the
  // ball they lie in, says less about the surface than the point itself.
  // (theta <= 1, so the bound holds and spares the pass over the neighbors
  // where it is below 1: nearly everywhere with enough neighbors)
  if (!options.extrapolate && !(fit.heightNoiseGainBound() < 1) && !(fit.heightNoiseGain(offsets, weights) < 1)) {
    result.cause = MlsUndefinedCause::noNoiseReduction;
    return result;
  }
  if (!(std::abs(move) <= 1)) {
    result.cause = MlsUndefinedCause::beyondReach;
    return result;
  }
  const Eigen::Vector2d slope = fit.gradient();
  // the graph's normal at (0, 0), as heightFieldDifferential takes it
  const Vec3 normal = (frame.normal - slope.x() * frame.tangent - slope.y() * frame.bitangent).normalized();
  const Vec3 position = query + (reach * move) * plane.normal;
  if (!position.allFinite() || !normal.allFinite()) {
    result.cause = MlsUndefinedCause::notFinite;
    return result;
  }
  result.position = position;
  result.displacement = reach * move;
  result.normal = normal;
  double weightSum = 0, squareSum = 0;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const double r = fit.residual(offsets[i]);
    weightSum += weights[i];
    squareSum += weights[i] * r * r;
  }
  result.residual = weightSum > 0 ? reach * std::sqrt(squareSum / weightSum) : 0;
  // a kernel narrower than the neighborhood leaves fewer neighbors carrying
  // weight than the polynomial has coefficients: a fit, but a shaky one
  const bool fewWeighted =
      weightedOthers(offsets, weights).effective < double(HeightFieldFit::coefficientCount(options.degree));
  result.status = worse(worse(plane.status, heightStatus), fewWeighted ? FitStatus::unstable : FitStatus::stable);
  result.cause = MlsUndefinedCause::none;
  return result;
}

void checkOptions(const MlsProjectionOptions& options) {
  if (!(options.radius >= 0) || !std::isfinite(options.radius))
    throw std::invalid_argument("MLS projection: the radius must be 0 (each neighborhood's farthest neighbor) or a "
                                "positive finite length, got " + std::to_string(options.radius));
  if (options.degree != 1 && options.degree != 2)
    throw std::invalid_argument("MLS projection: the degree must be 1 or 2, got " + std::to_string(options.degree));
  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("MLS projection: the tolerance must be a positive finite number, got " +
                                std::to_string(options.tolerance));
  if (options.maxIterations < 0)
    throw std::invalid_argument("MLS projection: the iteration limit must be >= 0, got " +
                                std::to_string(options.maxIterations));
}

void checkCloud(Positions points, const NeighborLists& neighbors, std::span<const Vec3> orientation) {
  const std::size_t n = points.size();
  checkFinitePoints("MLS projection", points, 3);
  checkNeighborLists("MLS projection", neighbors, n);
  if (!orientation.empty() && orientation.size() != n)
    throw std::invalid_argument("MLS projection: " + std::to_string(orientation.size()) +
                                " orientation normals for a cloud of " + std::to_string(n) + " points");
}

// The reach min(h, farthest neighbor distance) of a neighborhood of offsets
// p_i - r (unscaled), for a kernel of width h (0: the farthest neighbor).
double reachOf(std::span<const Vec3> offsets, double h) {
  double farthest = 0;
  for (const Vec3& a : offsets) farthest = std::max(farthest, a.squaredNorm());
  farthest = std::sqrt(farthest);
  return h > 0 ? std::min(h, farthest) : farthest;
}

// c = (reach / h)^2 of the scaled kernel exp(-c |a|^2), exactly 1 when the
// reach is h.
double kernelFactor(double reach, double h) { return h > 0 && reach != h ? (reach / h) * (reach / h) : 1.0; }

// Scales the offsets in place by 1 / reach and projects.
MlsPointProjection projectNeighborhood(std::vector<Vec3>& offsets, const Vec3& query,
                                       const MlsProjectionOptions& options) {
  const double reach = reachOf(offsets, options.radius);
  if (!(reach > 0) || !std::isfinite(reach)) {
    // no neighbors, or every one at the point itself
    MlsPointProjection unmoved;
    unmoved.position = query;
    unmoved.cause = offsets.size() < PlaneFit::minNeighbors ? MlsUndefinedCause::tooFewNeighbors
                                                            : MlsUndefinedCause::degenerate;
    return unmoved;
  }
  for (Vec3& a : offsets) a /= reach;
  return projectOffsets(offsets, query, reach, kernelFactor(reach, options.radius), options);
}

}  // namespace

std::string_view mlsUndefinedCauseText(MlsUndefinedCause cause) {
  switch (cause) {
    case MlsUndefinedCause::none: return "defined";
    case MlsUndefinedCause::tooFewNeighbors:
      return "with fewer neighbors (other than the point and its duplicates) than the fit needs (3, or 6 for degree 2)";
    case MlsUndefinedCause::degenerate:
      return "with neighbors too degenerate for the fit (on a line or at a point; for degree 2, footprints on a conic "
             "such as two lines or a circle: try degree 1)";
    case MlsUndefinedCause::narrowKernel:
      return "where the radius is so small beside the neighbors' distances that too few of them carry weight (raise it)";
    case MlsUndefinedCause::noNoiseReduction:
      return "where the fit would not reduce the noise (too few neighbors for the degree: use more, or degree 1)";
    case MlsUndefinedCause::beyondReach: return "whose move would be longer than the radius or the farthest neighbor";
    case MlsUndefinedCause::notFinite: return "with a non-finite result";
  }
  return "undefined";
}

std::string describeUndefined(const MlsProjection& projection) {
  std::string causes;
  for (int cause = 1; cause < mlsUndefinedCauseCount; ++cause)
    if (const std::size_t count = projection.undefinedBy[static_cast<std::size_t>(cause)])
      causes += (causes.empty() ? "" : "; ") + std::to_string(count) + " " +
                std::string(mlsUndefinedCauseText(static_cast<MlsUndefinedCause>(cause)));
  return causes;
}

double mlsPlaneEnergy(std::span<const Vec3> neighbors, const Vec3& query, const Vec3& normal, double offset,
                      double h) {
  double energy = 0;
  for (const Vec3& p : neighbors) {
    const Vec3 fromPlanePoint = p - query - offset * normal;
    const double distance = normal.dot(fromPlanePoint);
    energy += distance * distance * std::exp(-fromPlanePoint.squaredNorm() / (h * h));
  }
  return energy;
}

MlsReferencePlane mlsReferencePlane(std::span<const Vec3> neighbors, const Vec3& query, double h,
                                    const MlsProjectionOptions& options) {
  checkOptions(options);
  if (!(h > 0) || !std::isfinite(h))
    throw std::invalid_argument("MLS reference plane: the kernel width must be a positive finite length, got " +
                                std::to_string(h));
  std::vector<Vec3> offsets;
  offsets.reserve(neighbors.size());
  for (const Vec3& p : neighbors) offsets.push_back(p - query);
  const double reach = reachOf(offsets, h);
  if (!(reach > 0)) {
    MlsReferencePlane none;
    none.cause = offsets.size() < PlaneFit::minNeighbors ? MlsUndefinedCause::tooFewNeighbors
                                                         : MlsUndefinedCause::degenerate;
    return none;
  }
  for (Vec3& a : offsets) a /= reach;
  std::vector<double> weights(offsets.size()), trialWeights(offsets.size());
  MlsReferencePlane plane = referencePlane(offsets, kernelFactor(reach, h), options, weights, trialWeights);
  plane.offset *= reach;
  return plane;
}

MlsPointProjection mlsProjectPoint(std::span<const Vec3> neighbors, const Vec3& query,
                                   const MlsProjectionOptions& options) {
  checkOptions(options);
  std::vector<Vec3> offsets;
  offsets.reserve(neighbors.size());
  for (const Vec3& p : neighbors) offsets.push_back(p - query);
  return projectNeighborhood(offsets, query, options);
}

MlsProjection mlsProject(Positions points, const NeighborLists& neighbors, const MlsProjectionOptions& options,
                         std::span<const Vec3> orientation, const ProgressFn& progress) {
  checkOptions(options);
  checkCloud(points, neighbors, orientation);
  const std::size_t n = points.size();
  MlsProjection result;
  result.positions.resize(n);
  result.displacement.resize(n);
  result.normal.resize(n);
  result.status.resize(n);
  std::vector<MlsUndefinedCause> causes(n);
  parallelFor(
      n,
      [&](std::size_t i) {
        const std::span<const Index> nbrs = neighbors.of(i);
        const Vec3& query = points[i];
        // one buffer a thread, grown to the largest neighborhood once
        thread_local std::vector<Vec3> offsets;
        offsets.resize(nbrs.size());
        for (std::size_t j = 0; j < nbrs.size(); ++j) offsets[j] = points[nbrs[j]] - query;
        MlsPointProjection projected = projectNeighborhood(offsets, query, options);
        if (!orientation.empty() && projected.normal.dot(orientation[i]) < 0) {
          projected.normal = -projected.normal;
          projected.displacement = -projected.displacement;
        }
        result.positions[i] = projected.position;
        result.displacement[i] = projected.displacement;
        result.normal[i] = projected.normal;
        result.status[i] = projected.status;
        causes[i] = projected.cause;
      },
      progress);
  for (std::size_t i = 0; i < n; ++i) {
    result.emptyNeighborhoods += neighbors.of(i).empty();
    if (causes[i] != MlsUndefinedCause::none) ++result.undefinedBy[static_cast<std::size_t>(causes[i])];
  }
  return result;
}

}  // namespace pcflow
