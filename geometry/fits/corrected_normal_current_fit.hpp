// geometry/fits/corrected_normal_current_fit.hpp — corrected curvature
// measures of triangles built from the neighborhood (survey §4.3.2,
// eq. 51-54, Fig. 4; Lachaud, Romon, Thibert & Coeurjolly 2020 for the
// measures, Lachaud et al. 2023 for point clouds), with the AvgHexagram
// triangles.
//
// A triangle (p_i, p_j, p_k) carrying the normals (n_i, n_j, n_k) has, with
// n_bar = (n_i + n_j + n_k) / 3, the measures
//   mu0  = 1/2 n_bar . ((p_j - p_i) x (p_k - p_i))                  area
//   mu1  = 1/2 n_bar . ((n_k - n_j) x p_i + (n_i - n_k) x p_j + (n_j - n_i) x p_k)
//   mu2  = 1/2 n_i . (n_j x n_k)                                     Gauss
//   muXY = 1/2 n_bar . ((Y . (n_k - n_i)) X x (p_j - p_i) - (Y . (n_j - n_i)) X x (p_k - p_i))
// With exact normals n = (p - c) / R of a sphere the cyclic sum in mu1 is
// (2/R) (p_j - p_i) x (p_k - p_i), so mu1 = 2 mu0 / R and mu2 = mu0 / R^2
// exactly for any triangle with its vertices on the sphere: mu1 as printed
// in the survey measures 2H (the reference implementations scale it by 1/4,
// not 1/2, to measure H), and eq. 51 reads H = sum mu1 / (2 sum mu0) here.
// Whatever the triangle, trace(muXY) = -mu1; on a sphere, when n_bar is
// normal to the triangle, muXY is -mu0 / R times the projector on its plane:
// the tensor of eq. 53-54 is minus the shape operator dn (times the area),
// and the readout negates it.
//
// AvgHexagram, as Lachaud et al.'s code and Ponca's port of it (which the
// survey's benchmark runs) build it:
//   1. the hexagram's plane is orthogonal to the mean of the query's normal
//      and the normalised sum of the neighbors' normals (weights 1/2, 1/2);
//   2. its 6 probes lie in that plane at angles k pi / 3 around the query,
//      at the neighbors' mean distance to the query (here from the first
//      vector of tangentBasis; the reference starts from another axis, which
//      only turns the hexagram);
//   3. each neighbor joins its nearest probe; a probe's vertex is the mean
//      position of its neighbors, its normal their normalised mean normal;
//      a probe no neighbor joined takes the query and the query's normal;
//   4. the two triangles are probes (0, 2, 4) and (1, 3, 5), each turned so
//      that mu0 > 0 (a turned triangle negates all four measures); one whose
//      |mu0| is rounding noise is left out.
// Then H = sum mu1 / (2 sum mu0) (eq. 51), K = sum mu2 / sum mu0 (eq. 52),
// and the shape operator is -sym(sum muXY) / sum mu0 (eq. 53-54) read in the
// tangent plane of the query's normal, which replaces eq. 54's C n n^T term
// (that term only keeps the normal direction out of the principal ones).
// The weighting is intrinsic (constant, survey Table 2): every neighbor
// passed to add() counts. A neighbor at the query itself is skipped: it is
// equidistant from the six probes (the reference bins it into probe 0).
// The method estimates no normal: the query's is returned.
#pragma once
#include <cstddef>
#include <limits>
#include <vector>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct CorrectedTriangleMeasures {
  double mu0 = 0;            // area along the interpolated normal
  double mu1 = 0;            // twice the mean curvature measure
  double mu2 = 0;            // Gaussian curvature measure
  Mat3 muXY = Mat3::Zero();  // muXY(a, b) for (X, Y) = (e_a, e_b)
};

// The four measures of one triangle (formulas above). Translation-invariant:
// mu1 is computed about p_i (its normal differences sum to 0).
CorrectedTriangleMeasures correctedTriangleMeasures(const Vec3& pi, const Vec3& pj, const Vec3& pk, const Vec3& ni,
                                                    const Vec3& nj, const Vec3& nk);

class CorrectedNormalCurrentFit {
 public:
  static constexpr std::size_t probeCount = 6;
  // Fewer neighbors than probes: undefined. Below stableNeighbors a probe
  // averages one or two neighbors (the plain Hexagram): unstable.
  static constexpr std::size_t minNeighbors = probeCount;
  static constexpr std::size_t stableNeighbors = 2 * probeCount;
  // Weight of the neighbors' mean normal against the query's in the
  // hexagram's plane (the reference's default).
  static constexpr double meanNormalWeight = 0.5;

  // `normal`: the query's oriented unit normal. Keeps the neighbor storage of
  // the previous fit (no allocation per point once warm).
  // `hexagrams` > 1 averages the measures of that many hexagrams, turned by
  // 60° / hexagrams from one another (pcflow's extension, used by `auto`).
  void init(const Vec3& query, const Vec3& normal, int hexagrams = 1);
  // A neighbor and its oriented unit normal. Non-finite inputs and a
  // neighbor at the query are ignored and not counted.
  void add(const Vec3& p, const Vec3& normal);
  // undefined: fewer than 6 neighbors, a query normal that is not a unit
  // vector, normals that cancel (no hexagram plane, or a probe without a
  // normal), or two flat triangles; unstable: fewer than 12 neighbors, or a
  // probe that no neighbor joined (a one-sided neighborhood, as at a border).
  FitStatus finalize();
  FitStatus status() const { return status_; }
  // Principal curvatures and directions from the tensor (eq. 53-54); its H
  // and K are their mean and product, as for every fit.
  SurfaceDifferential differential() const { return differential_; }
  // The method's own H and K (eq. 51, 52), from mu1 and mu2: they need not
  // be the tensor's mean and product. NaN unless finalize() succeeded.
  double meanCurvature() const { return meanCurvature_; }
  double gaussCurvature() const { return gaussCurvature_; }

 private:
  Vec3 query_ = Vec3::Zero();
  Vec3 normal_ = Vec3::UnitZ();
  int hexagrams_ = 1;
  std::vector<Vec3> offsets_;  // p - query
  std::vector<Vec3> normals_;
  Vec3 normalSum_ = Vec3::Zero();
  double distanceSum_ = 0;
  SurfaceDifferential differential_;
  double meanCurvature_ = std::numeric_limits<double>::quiet_NaN();
  double gaussCurvature_ = std::numeric_limits<double>::quiet_NaN();
  FitStatus status_ = FitStatus::undefined;
};

}  // namespace pcflow
