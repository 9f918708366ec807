// Robust normals by an M-estimator (Mederos, Velho & de Figueiredo 2003,
// "Point cloud denoising", §3 and §4): the RobustNormal node's algorithm, and
// the per-neighborhood objective that RobustDenoise (robust_denoise.hpp)
// minimises.
//
// For a point r with neighbors q, d = q - r, the estimator (1) is
//   f(n, t) = sum g(n.d - t) w(|d|),  |n| = 1,
// with the Gaussian error norm g and the spatial weight w,
//   g(x) = sigma_g^2 (1 - exp(-x^2 / (2 sigma_g^2))),   w(x) = exp(-x^2 / (2 sigma_w^2)).
// The paper's printed g is garbled; its weight functions Psi_g = g'(x) / x =
// exp(-x^2 / (2 sigma_g^2)) and Psi_w = w (below eq. 3) fix g up to a
// constant factor, which moves no minimiser. sigma_g and sigma_w are
// lengths (the paper sets them to multiples of the mean spacing h, §5).
//
// The normal at r is the minimiser at t = 0, F(n) = f(n, 0) (eqs. 8-9).
// Its Lagrange condition (3) is M(n) n = lambda n with
//   M(n) = sum Psi_w(|d|) Psi_g(n.d) d d^T               (eq. 4; the printed
// eq. 4 swaps the two arguments, eq. 3 has them as here), solved by the
// re-weighting of eq. 5: n_{k+1} is the smallest eigenvector of M(n_k),
// from n_0 = 0, for which M(0) is the plain second-moment matrix about r.
// F(n_k) decreases (Lemma 2). Optionally, Newton's method on the sphere
// (Algorithm 3.2 in the form of 4.1) then polishes the stationary point.
//
// Several starts (a deviation from the paper's single n_0 = 0, see
// docs/design-notes.md): near a sharp edge the iteration from the plain
// moments settles on a plane between the two faces, a local minimum of F.
// With splitStarts it also starts from the normals of the two halves of the
// neighborhood on either side of r across the plain moments' middle axis
// (one half lies on r's face when r is near an edge) and keeps the
// stationary point of lowest F: the dominant plane, as robust estimation
// intends. A half's start within sigma_g / sigma_w rad of the first
// stationary point lies in its basin and is skipped.
#pragma once
#include <cstddef>
#include <vector>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct RobustNormalOptions {
  // sigma_g of g: heights of a few sigma_g count as outliers. Must be set:
  // positive and finite (the paper: the mean spacing h).
  double sigmaG = 0;
  // sigma_w of w. Must be set: positive and finite (the paper: 2 h).
  double sigmaW = 0;
  // Solves of eq. 5, counting the first one (n_0 = 0): 1 gives the plain
  // second-moment normal. At least 1.
  int iterations = 5;
  // Early stop of eq. 5's iteration, and of Newton's: a step that turns the
  // normal by less than this many radians ends it.
  double angleTolerance = 1e-10;
  // Also iterate eq. 5 from the two half-neighborhood normals and keep the
  // lowest F (see above); false: the paper's single start n_0 = 0.
  bool splitStarts = false;
  // Refine the eq. 5 normal by Newton's method on S^2 (Algorithm 4.1).
  bool newton = false;
  // Newton steps at most.
  int newtonIterations = 20;
};

// One point's neighborhood under the estimator (1): the offsets d = q - r
// and their spatial weights, kept in reused buffers so that a thread
// evaluating point after point allocates only when a neighborhood is larger
// than any before it.
//
//   RobustNeighborhood hood;
//   hood.init(points[i], options.sigmaG, options.sigmaW);
//   for (Index j : neighbors.of(i)) hood.add(points[j]);
//   Vec3 normal;
//   FitStatus status = hood.robustNormal(options, normal);
class RobustNeighborhood {
 public:
  // Fewer neighbors (the point itself counted when listed): undefined. A
  // plane through r needs two more points.
  static constexpr std::size_t minNeighbors = 3;
  // Fewer: unstable, as PlaneFit.
  static constexpr std::size_t stableNeighbors = 6;
  // lambda1 <= degenerateSpread * lambda2 of M(0): the offsets are collinear
  // (or all zero) and no plane through r is singled out: undefined. The same
  // threshold as PlaneFit's.
  static constexpr double degenerateSpread = 1e-10;

  void init(const Vec3& r, double sigmaG, double sigmaW);
  void add(const Vec3& q);

  std::size_t size() const { return offsets_.size(); }

  // f(n, t), eq. 1.
  double objective(const Vec3& n, double t) const;

  // M(n) of eq. 4; n = 0 gives the plain second moments sum w d d^T.
  Mat3 weightedMoments(const Vec3& n) const;

  // One solve of eq. 5: the smallest eigenvector of M(n), turned to the side
  // of n (of no side when n = 0). false, and `next` untouched, when M(n) is
  // degenerate (see degenerateSpread): too few heights keep a weight.
  bool eigenStep(const Vec3& n, Vec3& next) const;

  // The robust normal at t = 0: eq. 5 from n_0 = 0 (and, with
  // options.splitStarts, from the half-neighborhood normals, keeping the
  // lowest F) for options.iterations solves or until it stops turning, then
  // Newton if options.newton. undefined (normal zero) with fewer than
  // minNeighbors neighbors or a degenerate M(0); unstable with fewer than
  // stableNeighbors.
  FitStatus robustNormal(const RobustNormalOptions& options, Vec3& normal) const;

  // Newton's method on S^2 for n -> f(n, t) from n (Algorithm 4.1), damped
  // (Levenberg-Marquardt on the tangent-plane system, docs/design-notes.md)
  // so that no step raises f by more than its rounding. At most
  // maxIterations steps; ends at a step shorter than angleTolerance radians,
  // or where no damping finds a descent.
  Vec3 newtonNormal(Vec3 n, double t, int maxIterations, double angleTolerance) const;

  // One step of the fixed point iteration (7) for t with n fixed:
  //   t' = sum Psi_g(h - t) Psi_w(|d|) h / sum Psi_g(h - t) Psi_w(|d|),  h = n.d.
  // t itself when every weight underflows.
  double heightStep(const Vec3& n, double t) const;

  // Eq. 7 iterated from t until a step moves t by less than tolerance, or
  // maxSteps steps. The sequence is monotone and stays within the heights'
  // range (Lemma 1).
  double robustHeight(const Vec3& n, double t, double tolerance, int maxSteps) const;

 private:
  // Psi_g(x) = exp(-x^2 / (2 sigma_g^2)).
  double psiG(double x) const;
  // Eq. 5 from the unit normal n (the first solve already done), for
  // iterations - 1 more solves or until it stops turning.
  Vec3 eigenIteration(Vec3 n, const RobustNormalOptions& options) const;
  // The smallest eigenvector of the weighted covariance (about their own
  // weighted centroid) of each half of the offsets, split by the sign of
  // d . axis; false for a half with fewer than minNeighbors offsets or a
  // degenerate spread (a line or a point).
  void halfNormals(const Vec3& axis, Vec3 (&normals)[2], bool (&found)[2]) const;
  // The smallest eigenvector of the symmetric m, turned to the side of
  // `side` (of no side when zero), and the middle one if asked; false where
  // m is not finite or degenerate (see degenerateSpread).
  static bool smallestEigenvector(const Mat3& m, const Vec3& side, Vec3& smallest, Vec3* middle = nullptr);
  // f(n, t) with its Euclidean gradient and Hessian in n, from one
  // exponential a neighbor (f through 1 - Psi_g: exact to rounding of the
  // sum, which is all Newton's comparisons resolve).
  double derivatives(const Vec3& n, double t, Vec3& gradient, Mat3& hessian) const;

  Vec3 r_ = Vec3::Zero();
  double sigmaG_ = 1;
  double sigmaW_ = 1;
  double halfInvSqSigmaG_ = 0.5;  // 1 / (2 sigma_g^2)
  double halfInvSqSigmaW_ = 0.5;  // 1 / (2 sigma_w^2)
  std::vector<Vec3> offsets_;     // d = q - r
  std::vector<double> weights_;   // Psi_w(|d|)
};

// One entry per point. Where status is undefined the normal is zero.
struct RobustNormals {
  std::vector<Vec3> normal;  // unit, unoriented
  std::vector<FitStatus> status;

  std::size_t size() const { return status.size(); }
};

// std::invalid_argument, with `who` leading the message, unless sigmaG and
// sigmaW are positive and finite, the cloud has at least 3 points, every
// point is finite and the lists are the cloud's (size, offsets, indices in
// range). Shared with robustDenoise.
void checkRobustInputs(const char* who, Positions points, const NeighborLists& neighbors, double sigmaG,
                       double sigmaW);

// The robust normal of every point from its neighbor list (used as is: it
// holds the point itself when built with includeSelf). Parallel, and
// bit-identical at any thread count. Progress counts points. The errors of
// checkRobustInputs, and std::invalid_argument for iterations < 1 or
// newtonIterations < 0.
RobustNormals robustNormals(Positions points, const NeighborLists& neighbors, const RobustNormalOptions& options,
                            const ProgressFn& progress = {});

}  // namespace pcflow
