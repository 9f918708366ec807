// Per-point differential estimates from neighbor lists: the survey's
// estimators (Table 1) as compositions of a kernel, a neighbor list and one
// fit of geometry/fits/, the CurvatureEstimator node's algorithm.
//
//   CurvatureEstimates e = estimateCurvature(points, normals, knn, {.method = CurvatureMethod::jet, .degree = 4});
//
// Methods, and what they read:
//   mean     MeanFit (eq. 13-16); oriented normals; H and the normal only
//   cov2D    PositionCovarianceFit (eq. 18-20) in the PCA frame: directions from
//            the covariance of the height-weighted offsets, values from the
//            height-weighted second moments (see position_covariance_fit.hpp)
//   normCov2D, normCov3D  NormalCovarianceFit (eq. 21, eq. 17) in the PCA
//            frame; oriented normals; unsigned: |k|, H >= 0 (the two are one
//            computation, see normal_covariance_fit.hpp)
//   shapeOperator  ShapeOperatorFit (eq. 22-24); oriented normals; no normal
//            of its own (the query's is returned)
//   pca      PlaneFit (eq. 26-28); the normal only (no curvature)
//   monge2   PlaneFit frame, then a degree-2 HeightFieldFit (eq. 30-34)
//   pcmls    Monge2's quadric, then ParabolicCylinderFit along its dominant
//            direction (eq. 35-37): K = 0
//   jet      PlaneFit frame, a degree-d HeightFieldFit, then the frame of
//            that jet's own normal and a second fit of degree d in it
//            (Cazals & Pouget 2005: the frame refined once)
//   waveJets the degree-d height field over the PCA frame in the wavejet basis
//            (eq. 39): H, K by eq. 40-41 (exact in a tilted frame), kmin, kmax
//            and directions by eq. 42-43, the frame's (so where the frame is
//            tilted, H is not (kmin + kmax)/2: the survey's Fig. 3 ambiguity)
//   sphere   SphereFit (Pratt, eq. 44-46)
//   apss     OrientedSphereFit (Guennebaud & Gross 2007); oriented normals
//   unorientedSphere  UnorientedSphereFit (Chen et al. 2013); normals of any sign
//   aso      AlgebraicShapeOperatorFit (eq. 47-50): APSS's field differentiated
//            through its kernel weights; oriented normals
//   quadric3D  QuadricFit (survey §4.2.4, Douros & Buxton 2002): a general
//            implicit quadric, Taubin-normalised, read at the query's
//            projection on it with Goldman's formulas
//   varifolds  VarifoldFit (eq. 55-56): the approximate weak second fundamental
//            form, weighted by the bump kernel's derivative; oriented normals;
//            no normal of its own
//   avgHexagram  CorrectedNormalCurrentFit (eq. 51-54, Fig. 4): two triangles
//            of six averaged probes; H and K by eq. 51-52, kmin, kmax and the
//            directions from the tensor of eq. 53-54; oriented normals; no
//            normal of its own
//   automatic ("auto", pcflow's): the degree-4 jet where it fits the
//            neighborhood to 1e-3 of the radius (data without measurable
//            noise; at least 30 effective neighbors, twice its coefficients),
//            else the corrected normal current of four hexagrams turned by
//            15° (AvgHexagram averaged); oriented normals
// Quantities a method does not estimate are NaN, never 0.
//
// Signs: curvature is positive where the surface bends away from the output
// normal (implicit_curvature.hpp). When input normals are given, every
// estimate is turned to agree with the query's input normal, so outward
// normals give an outward sphere H = +1/R; without them, the unsigned
// methods keep the side of their own fit (PCA's arbitrary sign for monge2
// and jet, u_q >= 0 for sphere), and the sign of H means only "relative to
// this normal".
#pragma once
#include <span>
#include <string_view>
#include <vector>

#include "pcflow/geometry/fits/fit_status.hpp"
#include "pcflow/geometry/kernels.hpp"
#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

enum class CurvatureMethod {
  mean, cov2D, normCov2D, normCov3D, shapeOperator, pca, monge2, pcmls, jet, waveJets, sphere, apss, unorientedSphere, aso,
  quadric3D, varifolds, avgHexagram, automatic
};

// YAML names, in enum order: "Mean", "NormCov2D", "NormCov3D", "ShapeOperator",
// "PCA", "Monge2", "PCMLS", "Jet", "Sphere", "APSS", "UnorientedSphere", "ASO"
// (and the others of the enumeration, in its order: see curvatureMethodNames()).
std::span<const std::string_view> curvatureMethodNames();
std::string_view curvatureMethodName(CurvatureMethod method);
// std::invalid_argument naming the valid methods for another name.
CurvatureMethod parseCurvatureMethod(std::string_view name);
// Methods that cannot run without input normals: oriented ones for mean,
// normCov2D/3D, shapeOperator and apss, of any sign for unorientedSphere.
bool needsNormals(CurvatureMethod method);
// False for the methods whose output normal is the query's input normal,
// passed through (ShapeOperator, AvgHexagram, Varifolds): they estimate none.
bool estimatesNormal(CurvatureMethod method);

struct CurvatureOptions {
  CurvatureMethod method = CurvatureMethod::jet;
  Kernel kernel = Kernel::biweight;  // survey §6.1: quartic for all but Jet (constant)
  double radius = 0;                 // kernel radius; 0: each neighborhood's farthest neighbor
  int degree = 2;                    // jet: 1..4
  // Survey §5.3. 0: one fit at each point. n > 0: n times, the evaluation
  // point moves to its projection on the fitted surface (the sphere, height
  // field or quadric of the method; the PCA plane of the neighborhood for
  // methods without a surface of their own) and the fit is redone with the
  // neighborhood re-collected there: the ball of `radius` when it is set,
  // else as many nearest neighbors as the point's list holds. The estimate
  // is the last fit's, at the moved point.
  int mlsIterations = 0;
};

// The survey's experimental kernel for a method (Table 2, "Exp."): constant
// for jet and avgHexagram, bump for varifolds, biweight (quartic) otherwise.
Kernel defaultKernel(CurvatureMethod method);

struct CurvatureEstimates {
  std::vector<Vec3> normal;  // unit; NaN where the method gives none or the fit is undefined
  std::vector<double> kmin, kmax, meanCurvature, gaussCurvature;
  std::vector<Vec3> dmin, dmax;
  std::vector<FitStatus> status;
};

// One estimate per point from its neighbor list (used as is). `normals` is
// empty or one oriented unit normal per point. Parallel, bit-identical at any
// thread count. Progress counts points, n in all (the index check and, with
// mls_iterations, the tree's build only check for cancellation).
// std::invalid_argument when the lists or normals do not match
// the cloud, the method needs normals that are missing, or an option is out
// of range.
CurvatureEstimates estimateCurvature(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                                     const CurvatureOptions& options, const ProgressFn& progress = {});

}  // namespace pcflow
