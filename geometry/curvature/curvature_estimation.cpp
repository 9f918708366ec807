#include "pcflow/geometry/curvature/curvature_estimation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/fits/algebraic_shape_operator_fit.hpp"
#include "pcflow/geometry/fits/corrected_normal_current_fit.hpp"
#include "pcflow/geometry/fits/height_field_fit.hpp"
#include "pcflow/geometry/fits/mean_fit.hpp"
#include "pcflow/geometry/fits/normal_covariance_fit.hpp"
#include "pcflow/geometry/fits/parabolic_cylinder_fit.hpp"
#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/fits/position_covariance_fit.hpp"
#include "pcflow/geometry/fits/shape_operator_fit.hpp"
#include "pcflow/geometry/fits/quadric_fit.hpp"
#include "pcflow/geometry/fits/sphere_fit.hpp"
#include "pcflow/geometry/fits/varifold_fit.hpp"
#include "pcflow/geometry/fits/wave_jet.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/neighborhood_weights.hpp"
#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/progress_batch.hpp"

namespace pcflow {

namespace {

constexpr std::array<std::string_view, 18> kMethodNames = {
    "Mean", "Cov2D", "NormCov2D", "NormCov3D", "ShapeOperator", "PCA", "Monge2", "PCMLS", "Jet", "WaveJets", "Sphere",
    "APSS", "UnorientedSphere", "ASO", "Quadric3D", "Varifolds", "AvgHexagram", "auto"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

FitStatus worse(FitStatus a, FitStatus b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

// One point's estimate: NaN everywhere until a fit fills it.
struct Estimate {
  SurfaceDifferential differential{.normal = Vec3::Constant(kNaN),
                                   .kmin = kNaN,
                                   .kmax = kNaN,
                                   .meanCurvature = kNaN,
                                   .gaussCurvature = kNaN,
                                   .dmin = Vec3::Constant(kNaN),
                                   .dmax = Vec3::Constant(kNaN)};
  FitStatus status = FitStatus::undefined;
  // The query projected on the fitted surface, for mls_iterations; NaN for
  // methods without a surface of their own (the PCA plane is used then).
  Vec3 projection = Vec3::Constant(kNaN);
};

// The same surface seen from the other side: n -> -n, k -> -k (kmin and kmax
// trade places, and so do their directions, which keeps dmax = n x dmin).
void flip(SurfaceDifferential& d) {
  d.normal = -d.normal;
  const double kmin = -d.kmax, kmax = -d.kmin;
  d.kmin = kmin;
  d.kmax = kmax;
  d.meanCurvature = -d.meanCurvature;
  std::swap(d.dmin, d.dmax);
}

struct Neighborhood {
  Positions points;
  std::span<const Vec3> normals;
  std::span<const Index> indices;
  std::span<const double> weights;
  const Vec3& query;
  std::size_t queryIndex;
  double scale;  // the kernel radius
  Kernel kernel;
};

// Feeds a fit every neighbor with its weight (and, for fits of oriented
// points, its normal), then finalizes it.
template <class Fit>
FitStatus fitPositions(Fit& fit, const Neighborhood& nb) {
  for (std::size_t j = 0; j < nb.indices.size(); ++j) fit.add(nb.points[nb.indices[j]], nb.weights[j]);
  return fit.finalize();
}
template <class Fit>
FitStatus fitWithNormals(Fit& fit, const Neighborhood& nb) {
  for (std::size_t j = 0; j < nb.indices.size(); ++j)
    fit.add(nb.points[nb.indices[j]], nb.normals[nb.indices[j]], nb.weights[j]);
  return fit.finalize();
}

// A fit's differential as the estimate, unless the fit is undefined.
template <class Fit>
Estimate estimateFrom(const Fit& fit, FitStatus status) {
  Estimate e;
  e.status = status;
  if (status != FitStatus::undefined) e.differential = fit.differential();
  return e;
}

// A sphere fit's estimate and its projection.
template <class Fit>
Estimate sphereEstimate(const Fit& fit, FitStatus status) {
  Estimate e = estimateFrom(fit, status);
  if (status != FitStatus::undefined) e.projection = fit.projection();
  return e;
}

// The query's orthogonal projection on a fitted plane.
Vec3 planeProjection(const PlaneFit& plane, const Vec3& query) {
  return query + (plane.centroid() - query).dot(plane.normal()) * plane.normal();
}

// Monge2, PCMLS and Jet: a height field over the PCA frame (survey §6.1);
// for Jet a second one over the frame of the first one's normal, for PCMLS
// a parabolic cylinder along the quadric's dominant direction.
enum class HeightFieldModel { quadric, parabolicCylinder, refinedJet, waveJet };

Estimate heightField(const Neighborhood& nb, int degree, HeightFieldModel model) {
  Estimate e;
  PlaneFit plane;
  plane.init(nb.query);
  if (fitPositions(plane, nb) == FitStatus::undefined) return e;
  HeightFieldFit fit;
  auto fitIn = [&](const TangentFrame& frame) {
    fit.init(nb.query, frame, {.degree = degree, .scale = nb.scale});
    return fitPositions(fit, nb);
  };
  const TangentFrame pcaFrame{plane.tangent(), plane.bitangent(), plane.normal()};
  FitStatus status = fitIn(pcaFrame);
  if (status != FitStatus::undefined && model == HeightFieldModel::parabolicCylinder) {
    ParabolicCylinderFit cylinder;
    cylinder.init(nb.query, pcaFrame, dominantDirection(fit.hessian()), nb.scale);
    const FitStatus cylinderStatus = fitPositions(cylinder, nb);
    if (cylinderStatus == FitStatus::undefined) return e;
    e.differential = cylinder.differential();
    e.projection = nb.query + fit.height() * pcaFrame.normal;  // on the quadric the cylinder simplifies
    e.status = worse(plane.status(), worse(status, cylinderStatus));
    return e;
  }
  if (status != FitStatus::undefined && model == HeightFieldModel::waveJet) {
    // the same least-squares surface in the wavejet basis, read by eq. 40-43 in the PCA frame
    e.differential = waveJetDifferential(pcaFrame, waveJetCoefficients(fit.height(), fit.gradient(), fit.hessian()));
    e.projection = nb.query + fit.height() * pcaFrame.normal;
    e.status = worse(plane.status(), status);
    return e;
  }
  if (status != FitStatus::undefined && model == HeightFieldModel::refinedJet) {
    const Vec3 normal = fit.surfaceNormal();
    const auto [t1, t2] = tangentBasis(normal);
    status = fitIn({t1, t2, normal});
  }
  if (status == FitStatus::undefined) return e;
  e.differential = fit.differential();
  e.projection = nb.query + fit.height() * fit.frame().normal;
  if (degree < 2) {  // a plane: a normal, no curvature
    const Vec3 normal = e.differential.normal;
    e.differential = Estimate{}.differential;
    e.differential.normal = normal;
  }
  e.status = worse(plane.status(), status);
  return e;
}

// AvgHexagram (one hexagram) and auto's variant (several, turned): constant
// weights, the probes average the neighbors nearest to them (Fig. 4); H and
// K as the method defines them, eq. 51-52.
Estimate correctedNormalCurrent(const Neighborhood& nb, int hexagrams) {
  CorrectedNormalCurrentFit fit;
  fit.init(nb.query, nb.normals[nb.queryIndex], hexagrams);
  for (Index j : nb.indices) fit.add(nb.points[j], nb.normals[j]);
  Estimate e = estimateFrom(fit, fit.finalize());
  if (e.status != FitStatus::undefined) {
    e.differential.meanCurvature = fit.meanCurvature();
    e.differential.gaussCurvature = fit.gaussCurvature();
  }
  return e;
}

// auto: a jet whose RMS residual is under this fraction of the radius is
// taken as noise-free. Measured with biweight weights, 50,000 points and
// r = 0.1: on the noise-free sphere, torus, goursat, wave2 and ellipsoid the
// corrected residual is at most 7.5e-5 r; with the survey's smallest noise,
// sigma = 0.0025, its median is 0.027 r and no point falls under 1e-3 r.
constexpr double autoCleanResidual = 1e-3;

// The RMS height of the neighbors above their degree-d jet over the PCA
// frame, corrected for the jet's own coefficients (the weighted residual
// times n_eff / (n_eff - p), n_eff = (sum w)^2 / sum w^2, p coefficients),
// so that a jet which nearly interpolates a few noisy points does not look
// clean. Infinite with fewer than 2p effective neighbors: too few to tell.
double jetResidual(const Neighborhood& nb, int degree) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  PlaneFit plane;
  plane.init(nb.query);
  if (fitPositions(plane, nb) == FitStatus::undefined) return kInfinity;
  HeightFieldFit fit;
  fit.init(nb.query, {plane.tangent(), plane.bitangent(), plane.normal()}, {.degree = degree, .scale = nb.scale});
  if (fitPositions(fit, nb) == FitStatus::undefined) return kInfinity;
  double sum = 0, weightSum = 0, squaredWeightSum = 0;
  for (std::size_t j = 0; j < nb.indices.size(); ++j) {
    const double w = nb.weights[j];
    if (!(w > 0) || !std::isfinite(w)) continue;
    const double r = fit.residual(nb.points[nb.indices[j]]);
    sum += w * r * r;
    weightSum += w;
    squaredWeightSum += w * w;
  }
  const double effectiveCount = weightSum * weightSum / squaredWeightSum;
  const double coefficients = HeightFieldFit::coefficientCount(degree);
  if (!(effectiveCount >= 2 * coefficients)) return kInfinity;
  return std::sqrt(sum / weightSum * effectiveCount / (effectiveCount - coefficients));
}

Estimate estimateOne(const Neighborhood& nb, const CurvatureOptions& options) {
  Estimate e;
  switch (options.method) {
    case CurvatureMethod::mean: {
      MeanFit fit;
      fit.init(nb.query);
      e.status = fitWithNormals(fit, nb);
      if (e.status != FitStatus::undefined) {
        e.differential.normal = fit.normal();
        e.differential.meanCurvature = fit.meanCurvature();
      }
      return e;
    }
    case CurvatureMethod::cov2D: {
      PlaneFit plane;
      plane.init(nb.query);
      if (fitPositions(plane, nb) == FitStatus::undefined) return e;
      PositionCovarianceFit fit;
      fit.init(nb.query, plane.normal());
      const FitStatus status = fitPositions(fit, nb);
      e = estimateFrom(fit, status == FitStatus::undefined ? status : worse(plane.status(), status));
      e.projection = planeProjection(plane, nb.query);
      return e;
    }
    case CurvatureMethod::normCov2D:
    case CurvatureMethod::normCov3D: {
      // the PCA frame (survey §6.1), its normal turned to the query's input normal
      PlaneFit plane;
      plane.init(nb.query);
      if (fitPositions(plane, nb) == FitStatus::undefined) return e;
      const Vec3 frameNormal = plane.normal().dot(nb.normals[nb.queryIndex]) < 0 ? -plane.normal() : plane.normal();
      NormalCovarianceFit fit;
      fit.init(nb.query, frameNormal);
      const FitStatus status = fitWithNormals(fit, nb);
      return estimateFrom(fit, status == FitStatus::undefined ? status : worse(plane.status(), status));
    }
    case CurvatureMethod::shapeOperator: {
      ShapeOperatorFit fit;
      fit.init(nb.query, nb.normals[nb.queryIndex]);
      return estimateFrom(fit, fitWithNormals(fit, nb));
    }
    case CurvatureMethod::pca: {
      PlaneFit fit;
      fit.init(nb.query);
      e.status = fitPositions(fit, nb);
      if (e.status != FitStatus::undefined) {
        e.differential.normal = fit.normal();
        e.projection = planeProjection(fit, nb.query);
      }
      return e;
    }
    case CurvatureMethod::monge2: return heightField(nb, 2, HeightFieldModel::quadric);
    case CurvatureMethod::pcmls: return heightField(nb, 2, HeightFieldModel::parabolicCylinder);
    case CurvatureMethod::jet: return heightField(nb, options.degree, HeightFieldModel::refinedJet);
    case CurvatureMethod::waveJets: return heightField(nb, options.degree, HeightFieldModel::waveJet);
    case CurvatureMethod::sphere: {
      SphereFit fit;
      fit.init(nb.query, nb.scale);
      return sphereEstimate(fit, fitPositions(fit, nb));
    }
    case CurvatureMethod::apss: {
      OrientedSphereFit fit;
      fit.init(nb.query, nb.scale);
      return sphereEstimate(fit, fitWithNormals(fit, nb));
    }
    case CurvatureMethod::unorientedSphere: {
      UnorientedSphereFit fit;
      fit.init(nb.query, nb.scale);
      return sphereEstimate(fit, fitWithNormals(fit, nb));
    }
    case CurvatureMethod::aso: {
      // the fit weighs each neighbor itself: the kernel's derivatives are part of the method
      AlgebraicShapeOperatorFit fit;
      fit.init(nb.query, nb.scale, nb.kernel);
      for (Index j : nb.indices) fit.add(nb.points[j], nb.normals[j]);
      e = estimateFrom(fit, fit.finalize());
      if (e.status != FitStatus::undefined)  // one Newton step to the zero set, |grad f| ~ 1
        e.projection = nb.query - fit.potential() * fit.gradient() / fit.gradient().squaredNorm();
      return e;
    }
    case CurvatureMethod::quadric3D: {
      // sums in a frame along the surface's normal keep flat patches accurate (quadric_fit.hpp)
      Vec3 hint = Vec3::UnitZ();
      if (!nb.normals.empty()) {
        hint = nb.normals[nb.queryIndex];
      } else {
        PlaneFit plane;
        plane.init(nb.query);
        if (fitPositions(plane, nb) != FitStatus::undefined) hint = plane.normal();
      }
      QuadricFit fit;
      fit.init(nb.query, nb.scale, hint);
      e = estimateFrom(fit, fitPositions(fit, nb));
      if (e.status != FitStatus::undefined) e.projection = fit.surfacePoint();
      return e;
    }
    case CurvatureMethod::varifolds: {
      // weighted by the kernel's derivative (eq. 56), which the fit computes itself
      VarifoldFit fit;
      fit.init(nb.query, nb.normals[nb.queryIndex], nb.scale, nb.kernel);
      for (Index j : nb.indices) fit.add(nb.points[j], nb.normals[j]);
      return estimateFrom(fit, fit.finalize());
    }
    case CurvatureMethod::avgHexagram: return correctedNormalCurrent(nb, 1);
    case CurvatureMethod::automatic: {
      // the degree-4 jet where it explains the neighborhood to within
      // autoCleanResidual of its radius (no measurable noise), else four turned hexagrams
      if (jetResidual(nb, 4) < autoCleanResidual * nb.scale) return heightField(nb, 4, HeightFieldModel::refinedJet);
      return correctedNormalCurrent(nb, 4);
    }
  }
  return e;
}

}  // namespace

std::span<const std::string_view> curvatureMethodNames() { return kMethodNames; }

std::string_view curvatureMethodName(CurvatureMethod method) { return kMethodNames[static_cast<std::size_t>(method)]; }

CurvatureMethod parseCurvatureMethod(std::string_view name) {
  for (std::size_t i = 0; i < kMethodNames.size(); ++i)
    if (kMethodNames[i] == name) return static_cast<CurvatureMethod>(i);
  std::string message = "unknown curvature method \"" + std::string(name) + "\"; valid methods are";
  for (std::size_t i = 0; i < kMethodNames.size(); ++i) message += (i ? ", " : " ") + std::string(kMethodNames[i]);
  throw std::invalid_argument(message);
}

bool needsNormals(CurvatureMethod method) {
  return method == CurvatureMethod::mean || method == CurvatureMethod::normCov2D ||
         method == CurvatureMethod::normCov3D || method == CurvatureMethod::shapeOperator ||
         method == CurvatureMethod::apss || method == CurvatureMethod::unorientedSphere ||
         method == CurvatureMethod::aso || method == CurvatureMethod::varifolds ||
         method == CurvatureMethod::avgHexagram || method == CurvatureMethod::automatic;
}

bool estimatesNormal(CurvatureMethod method) {
  return method != CurvatureMethod::shapeOperator && method != CurvatureMethod::varifolds &&
         method != CurvatureMethod::avgHexagram && method != CurvatureMethod::automatic;
}

Kernel defaultKernel(CurvatureMethod method) {
  switch (method) {
    case CurvatureMethod::jet:
    case CurvatureMethod::avgHexagram: return Kernel::constant;
    case CurvatureMethod::varifolds: return Kernel::bump;
    default: return Kernel::biweight;
  }
}

CurvatureEstimates estimateCurvature(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                                     const CurvatureOptions& options, const ProgressFn& progress) {
  const std::size_t n = points.size();
  checkNeighborLists("curvature", neighbors, n);
  if (!normals.empty() && normals.size() != n)
    throw std::invalid_argument("curvature: " + std::to_string(normals.size()) + " normals for " +
                                std::to_string(n) + " points");
  if (normals.empty() && needsNormals(options.method))
    throw std::invalid_argument("curvature: method " + std::string(curvatureMethodName(options.method)) +
                                " needs input normals" +
                                (options.method == CurvatureMethod::unorientedSphere ? "" : ", oriented"));
  if (!(options.radius >= 0) || !std::isfinite(options.radius))
    throw std::invalid_argument("curvature: the radius must be 0 or a positive finite number");
  if (options.method == CurvatureMethod::varifolds && options.kernel != Kernel::bump &&
      options.kernel != Kernel::biweight && options.kernel != Kernel::wendland)
    throw std::invalid_argument("curvature: Varifolds weighs by the kernel's derivative and needs a smooth compact "
                                "kernel: bump (the survey's), biweight or wendland");
  if (options.mlsIterations < 0)
    throw std::invalid_argument("curvature: mls_iterations must be 0 or more, got " +
                                std::to_string(options.mlsIterations));
  if ((options.method == CurvatureMethod::jet || options.method == CurvatureMethod::waveJets) &&
      (options.degree < 1 || options.degree > HeightFieldFit::maxDegree))
    throw std::invalid_argument("curvature: the jet degree must be 1 to 4, got " + std::to_string(options.degree));
  if (options.method == CurvatureMethod::waveJets && options.degree < 2)
    throw std::invalid_argument("curvature: WaveJets reads order-2 coefficients: its degree must be 2 to 4");

  CurvatureEstimates out;
  out.normal.resize(n);
  for (std::vector<double>* values : {&out.kmin, &out.kmax, &out.meanCurvature, &out.gaussCurvature})
    resizeChecked(*values, n, progress);
  out.dmin.resize(n);
  out.dmax.resize(n);
  out.status.resize(n);
  std::optional<KdTree> tree;
  if (options.mlsIterations > 0) tree.emplace(points, KdTree::defaultLeafSize, progress);
  parallelFor(
      n,
      [&](std::size_t i) {
        thread_local std::vector<double> weights, sqDistances;
        thread_local std::vector<Index> moved;
        std::span<const Index> nbrs = neighbors.of(i);
        const std::size_t listSize = nbrs.size();
        Vec3 query = points[i];
        Estimate e;
        for (int iteration = 0;; ++iteration) {
          const double r = neighborhoodWeights(points, nbrs, query, options.kernel, options.radius, weights);
          const Neighborhood nb{points, normals, nbrs, weights, query, i, r > 0 ? r : 1.0, options.kernel};
          e = estimateOne(nb, options);
          if (iteration == options.mlsIterations || e.status == FitStatus::undefined) break;
          // §5.3: project on the fitted surface (the PCA plane for methods without one), then
          // re-collect the neighborhood at the moved point: the same ball, or as many nearest
          // neighbors as the point's own list had.
          if (!e.projection.allFinite()) {
            PlaneFit plane;
            plane.init(query);
            if (fitPositions(plane, nb) == FitStatus::undefined) break;
            e.projection = planeProjection(plane, query);
          }
          query = e.projection;
          if (options.radius > 0)
            tree->radius(query, options.radius, moved, sqDistances);
          else
            tree->knn(query, listSize, moved, sqDistances);
          nbrs = moved;
        }
        if (!normals.empty() && e.status != FitStatus::undefined && e.differential.normal.dot(normals[i]) < 0)
          flip(e.differential);
        const SurfaceDifferential& d = e.differential;
        out.normal[i] = d.normal;
        out.kmin[i] = d.kmin;
        out.kmax[i] = d.kmax;
        out.meanCurvature[i] = d.meanCurvature;
        out.gaussCurvature[i] = d.gaussCurvature;
        out.dmin[i] = d.dmin;
        out.dmax[i] = d.dmax;
        out.status[i] = e.status;
      },
      progress);
  return out;
}

}  // namespace pcflow
