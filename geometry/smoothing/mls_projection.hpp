// The two-step MLS projection of Alexa et al. 2003 ("Computing and rendering
// point set surfaces"), as the MLS smoothing notes (Floater-notes, "MLS
// Projection - For Smoothing") describe it, with the Gaussian weight
//   theta(d) = exp(-d^2 / h^2).
// For a point r with neighbors p_i:
//  1. the reference plane H = {x : n.x = n.r + t}, through q = r + t n, is the
//     local minimum near t = 0 of
//       E(n, t) = sum_i (n.(p_i - r - t n))^2 theta(|p_i - r - t n|),
//     started at t = 0 with n the weighted PCA normal about r (the exact
//     minimiser over n at t = 0: smallest eigenvector of sum theta_i a_i a_i^T,
//     a_i = p_i - r), and refined by Newton's method on (n in S^2, t).
//     theta depends on q, which makes the problem non-linear in t.
//  2. a polynomial height g(x, y) of degree 1 or 2 over H, in the frame
//     centred at q with n as its z axis, by least squares weighted by
//     theta(|p_i - q|); the projection is q + g(0, 0) n, its normal the
//     normal of the graph of g at (0, 0).
//
//   MlsProjection moved = mlsProject(points, knnAll(points, {.k = 16}), {.degree = 2});
//
// Every point is projected from the input positions only, so the result
// depends neither on the order nor on the thread count.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct MlsProjectionOptions {
  // h of theta(d) = exp(-d^2 / h^2). 0: each neighborhood's own farthest
  // neighbor distance (that neighbor then weighs e^-1, as with PCL's
  // MovingLeastSquares and its default sqr_gauss_param = radius^2). Must be
  // >= 0 and finite. Any h works: the computation runs in units of the
  // neighborhood's reach min(h, farthest neighbor distance), so a kernel far
  // wider than the neighborhood gives the unweighted least-squares fit (all
  // theta 1), and one far narrower is reported as such (narrowKernel).
  double radius = 0;
  // The height polynomial's degree: 1 (a plane: biased by the curvature,
  // Digne et al. 2011, Theorem 2) or 2 (a quadric: no bias to second order).
  int degree = 2;
  // Step 1 stops when a Newton step moves t by less than tolerance times the
  // neighborhood's reach (see radius) and turns n by less than tolerance
  // radians. > 0.
  double tolerance = 1e-9;
  // Newton steps at most; 0 keeps the start (t = 0, the PCA normal), which is
  // the notes' hole-filling variant. A neighborhood that has not converged
  // within them is unstable.
  int maxIterations = 20;
  // Keep fits whose height does not reduce the noise (noNoiseReduction):
  // the query then lies off its neighbors' footprint, where the polynomial
  // extrapolates, which is what filling a hole from its rim asks for.
  bool extrapolate = false;
};

// Why a projection is undefined; the point then stays where it is. The
// reach is min(h, the farthest neighbor's distance): the neighbors all lie
// within it.
enum class MlsUndefinedCause {
  none,  // defined
  // fewer distinct neighbor positions other than the point's own than the
  // fit needs: 3 for the plane, the polynomial's coefficients (3, 6)
  tooFewNeighbors,
  // enough of them, but on a line or at a point, or (degree 2) with their
  // footprints on H on a conic (two lines, a circle), which no quadric fits
  // uniquely
  degenerate,
  // h so narrow beside the neighbors' distances that too few of them carry
  // weight: Kish's effective count (sum theta)^2 / sum theta^2 of the
  // neighbors other than the point is below what the fit needs and below
  // half their number (theta underflows to 0 beyond 27 h)
  narrowKernel,
  // the height's noise gain (HeightFieldFit::heightNoiseGain) is >= 1: the
  // fit would not reduce the noise of the point, whose own position has gain
  // 1 (a near-interpolating polynomial: too few neighbors for the degree).
  // With KNN k = 6..8 without the point itself, a quadric through them can
  // throw the point hundreds of spacings away; staying is better.
  noNoiseReduction,
  // the move would be longer than the reach: the projection would leave the
  // ball the neighbors lie in, where the fit says nothing about the surface
  beyondReach,
  notFinite,  // a non-finite result (never expected: a guard)
};
inline constexpr int mlsUndefinedCauseCount = 7;
// "with fewer neighbors than the fit needs (...)", ...: what a warning says
// after the count of the points undefined by `cause`, with the remedy.
std::string_view mlsUndefinedCauseText(MlsUndefinedCause cause);

// Step 1's plane: normal n (unit) and offset t, so that q = r + t n.
struct MlsReferencePlane {
  Vec3 normal = Vec3::Zero();
  double offset = 0;
  int iterations = 0;     // Newton steps taken
  bool converged = false;
  FitStatus status = FitStatus::undefined;  // undefined: no start (see mlsReferencePlane)
  MlsUndefinedCause cause = MlsUndefinedCause::tooFewNeighbors;  // none unless undefined
};

// One point's projection.
struct MlsPointProjection {
  Vec3 position = Vec3::Zero();  // q + g(0, 0) n; the query itself where undefined
  // the signed length of the move, position - query = (t + g(0, 0)) n:
  // +|position - query| when it goes to the side `normal` points to
  // (n . normal > 0 always), 0 where undefined
  double displacement = 0;
  // the unit normal of the graph of g at (0, 0): (n - g_x e_x - g_y e_y)
  // normalised, on n's side; zero where undefined
  Vec3 normal = Vec3::Zero();
  FitStatus status = FitStatus::undefined;
  MlsUndefinedCause cause = MlsUndefinedCause::tooFewNeighbors;  // none unless undefined
  MlsReferencePlane plane;
  // the theta-weighted RMS distance of the neighbors from the graph of g,
  // along n (eq. 31's residuals as lengths); 0 where undefined
  double residual = 0;
};

// E(n, t) of step 1 for `query` and its `neighbors` (their positions),
// kernel width h > 0. For tests and for callers checking a plane.
double mlsPlaneEnergy(std::span<const Vec3> neighbors, const Vec3& query, const Vec3& normal, double offset,
                      double h);

// Step 1 alone: Newton steps from the PCA start, damped where they would
// not lower E, and kept within |t| < h (beyond it E decreases to 0 as the
// plane leaves every kernel: the local minimum wanted is the one near r).
// undefined: fewer than 3 neighbors, neighbors (about the query) on a line
// or a point, too few carrying weight (narrowKernel), or non-finite input;
// unstable: fewer than 6 neighbors, or not converged within maxIterations.
// std::invalid_argument for h not positive and finite or options out of
// range.
MlsReferencePlane mlsReferencePlane(std::span<const Vec3> neighbors, const Vec3& query, double h,
                                    const MlsProjectionOptions& options = {});

// Steps 1 and 2 for one point, with h = options.radius, or the farthest
// neighbor's distance when it is 0. undefined (the point stays, `cause`
// says why) where step 1 is, with fewer neighbors than the polynomial's
// coefficients (3 for degree 1, 6 for 2), where its least squares are
// singular (the neighbors' footprints on H on a line), where the fitted
// height amplifies noise (gain >= 1), or where the move would exceed the
// reach min(h, farthest neighbor): so no point ever moves farther than its
// farthest neighbor or h. unstable where step 1 is, or with fewer than
// twice the coefficients; stable otherwise. std::invalid_argument for
// options out of range.
MlsPointProjection mlsProjectPoint(std::span<const Vec3> neighbors, const Vec3& query,
                                   const MlsProjectionOptions& options = {});

struct MlsProjection {
  std::vector<Vec3> positions;      // unmoved where undefined
  std::vector<double> displacement; // 0 where undefined
  std::vector<Vec3> normal;         // zero where undefined
  std::vector<FitStatus> status;
  std::size_t emptyNeighborhoods = 0;  // points with no neighbors (undefined too)
  // the undefined points by cause, indexed by MlsUndefinedCause (none: 0)
  std::array<std::size_t, mlsUndefinedCauseCount> undefinedBy{};

  std::size_t size() const { return status.size(); }
};

// The undefined points' causes as one phrase for a warning, e.g. "12 with
// fewer neighbors ...; 3 where the fit would not reduce the noise (...)";
// "" when none is undefined.
std::string describeUndefined(const MlsProjection& projection);

// Every point of the cloud from its neighbor list (used as is: it holds the
// point itself when built with includeSelf). `orientation`, when not empty
// (one per point): each normal, and so its displacement's sign, is turned to
// agree with the point's orientation vector where that is nonzero; otherwise
// the PCA start's sign is kept (arbitrary, deterministic). Parallel and
// bit-identical at any thread count. Progress counts points.
// std::invalid_argument for fewer than 3 points, a non-finite position,
// lists or orientations that do not fit the cloud, or options out of range
// (radius < 0 or not finite, degree not 1 or 2, tolerance <= 0,
// maxIterations < 0).
MlsProjection mlsProject(Positions points, const NeighborLists& neighbors, const MlsProjectionOptions& options = {},
                         std::span<const Vec3> orientation = {}, const ProgressFn& progress = {});

}  // namespace pcflow
