#include "pcflow/geometry/sampling/shape_distance.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/sampling/shape_fields.hpp"

namespace pcflow {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The signed distance of `point` whose closest point is `foot`, on the side
// of `normal` there (the unsigned distance is |point - foot|).
ShapeFoot footOnSide(const Vec3& point, const Vec3& foot, const Vec3& normal) {
  const double distance = (point - foot).norm();
  return {foot, (point - foot).dot(normal) < 0 ? -distance : distance};
}

ShapeFoot sphereFoot(const SampleOptions& options, const Vec3& point) {
  const double norm = point.norm();
  const Vec3 direction = norm > 0 ? Vec3(point / norm) : Vec3::UnitZ();
  return {options.radius * direction, norm - options.radius};
}

// The nearest point of the ring circle (radius R in z = 0), then the nearest
// point of the tube circle (radius r) around it in that meridian plane.
ShapeFoot torusFoot(const SampleOptions& options, const Vec3& point) {
  const double axisDistance = std::hypot(point.x(), point.y());
  const Vec3 radial = axisDistance > 0 ? Vec3(point.x() / axisDistance, point.y() / axisDistance, 0) : Vec3::UnitX();
  const Vec3 ring = options.majorRadius * radial;
  const Vec3 offset = point - ring;
  const double tubeDistance = offset.norm();
  const Vec3 direction = tubeDistance > 0 ? Vec3(offset / tubeDistance) : radial;
  return {ring + options.minorRadius * direction, tubeDistance - options.minorRadius};
}

// The box is the offset at distance ρ of the inner box B = [-a, a]^3 (the
// cube: ρ = 0), so outside B the distance is dist(p, B) - ρ, along the
// direction to B's nearest point, and inside B it is ρ plus the depth below
// the nearest face (ties to the lowest axis).
ShapeFoot boxFoot(const SampleOptions& options, const Vec3& point) {
  const double a = shape_fields::boxInnerHalfSide(options), rho = shape_fields::boxRoundingRadius(options);
  const Vec3 nearestInner = point.cwiseMax(Vec3::Constant(-a)).cwiseMin(Vec3::Constant(a));
  const Vec3 outside = point - nearestInner;
  const double outsideDistance = outside.norm();
  if (outsideDistance > 0) return {nearestInner + rho * outside / outsideDistance, outsideDistance - rho};
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(point[k]) > std::abs(point[axis])) axis = k;
  Vec3 foot = point;
  foot[axis] = std::copysign(a + rho, point[axis]);
  return {foot, std::abs(point[axis]) - a - rho};
}

ShapeFoot planeFoot(const SampleOptions& options, const Vec3& point) {
  const double w = options.halfWidth;
  const Vec3 foot(std::clamp(point.x(), -w, w), std::clamp(point.y(), -w, w), 0);
  return footOnSide(point, foot, Vec3::UnitZ());
}

// ---- ellipsoid: Eberly 2013, §2.9 and §3.4 (robust bisection) ----------

// Bisection to the last bit: an interval of doubles halves until its
// midpoint is an end, at most ~1100 times.
constexpr int kMaxBisections = 1200;

// The root of a function that decreases on [s0, s1], from above 0 to below:
// bisected until the interval's midpoint is one of its ends.
template <class Value>
double bisectRoot(double s0, double s1, const Value& value) {
  double s = 0;
  for (int i = 0; i < kMaxBisections; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double v = value(s);
    if (v > 0)
      s0 = s;
    else if (v < 0)
      s1 = s;
    else
      break;
  }
  return s;
}

// The root s > -1 of (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 = 1 (Eberly's
// GetRoot for the ellipse), g its value at s = 0.
double ellipseRoot(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  return bisectRoot(z1 - 1, g < 0 ? 0 : std::hypot(n0, z1) - 1, [&](double s) {
    const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1);
    return ratio0 * ratio0 + ratio1 * ratio1 - 1;
  });
}

// The same for the ellipsoid: (r0 z0/(s + r0))^2 + (r1 z1/(s + r1))^2 + (z2/(s + 1))^2 = 1.
double ellipsoidRoot(double r0, double r1, double z0, double z1, double z2, double g) {
  const double n0 = r0 * z0, n1 = r1 * z1;
  return bisectRoot(z2 - 1, g < 0 ? 0 : std::hypot(n0, n1, z2) - 1, [&](double s) {
    const double ratio0 = n0 / (s + r0), ratio1 = n1 / (s + r1), ratio2 = z2 / (s + 1);
    return ratio0 * ratio0 + ratio1 * ratio1 + ratio2 * ratio2 - 1;
  });
}

// The closest point of the ellipse (x0/e0)^2 + (x1/e1)^2 = 1 to (y0, y1),
// for e0 >= e1 > 0 and y0, y1 >= 0 (Eberly's DistancePointEllipse).
std::pair<double, double> ellipseFoot(double e0, double e1, double y0, double y1) {
  if (y1 > 0) {
    if (y0 > 0) {
      const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1;
      if (g == 0) return {y0, y1};
      const double r0 = (e0 / e1) * (e0 / e1);
      const double s = ellipseRoot(r0, z0, z1, g);
      return {r0 * y0 / (s + r0), y1 / (s + 1)};
    }
    return {0, e1};
  }
  // On the major axis: the foot leaves the axis when y0 < (e0^2 - e1^2) / e0.
  const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
  if (numer0 < denom0) {
    const double xde0 = numer0 / denom0;
    return {e0 * xde0, e1 * std::sqrt(1 - xde0 * xde0)};
  }
  return {e0, 0};
}

// The closest point for e0 >= e1 >= e2 > 0 and y >= 0 componentwise
// (Eberly's DistancePointEllipsoid).
Vec3 sortedEllipsoidFoot(const Vec3& e, const Vec3& y) {
  if (y[2] > 0) {
    if (y[1] > 0) {
      if (y[0] > 0) {
        const Vec3 z = y.cwiseQuotient(e);
        const double g = z.squaredNorm() - 1;
        if (g == 0) return y;
        const double r0 = (e[0] / e[2]) * (e[0] / e[2]), r1 = (e[1] / e[2]) * (e[1] / e[2]);
        const double s = ellipsoidRoot(r0, r1, z[0], z[1], z[2], g);
        return {r0 * y[0] / (s + r0), r1 * y[1] / (s + r1), y[2] / (s + 1)};
      }
      const auto [x1, x2] = ellipseFoot(e[1], e[2], y[1], y[2]);
      return {0, x1, x2};
    }
    if (y[0] > 0) {
      const auto [x0, x2] = ellipseFoot(e[0], e[2], y[0], y[2]);
      return {x0, 0, x2};
    }
    return {0, 0, e[2]};
  }
  // In the plane of the two largest axes: the foot leaves it when the
  // point lies inside the "evolute" ellipse below.
  const double denom0 = e[0] * e[0] - e[2] * e[2], denom1 = e[1] * e[1] - e[2] * e[2];
  const double numer0 = e[0] * y[0], numer1 = e[1] * y[1];
  if (numer0 < denom0 && numer1 < denom1) {
    const double xde0 = numer0 / denom0, xde1 = numer1 / denom1;
    const double discriminant = 1 - xde0 * xde0 - xde1 * xde1;
    if (discriminant > 0) return {e[0] * xde0, e[1] * xde1, e[2] * std::sqrt(discriminant)};
  }
  const auto [x0, x1] = ellipseFoot(e[0], e[1], y[0], y[1]);
  return {x0, x1, 0};
}

// Sorts the axes (largest first, ties by index), reflects the point into
// the positive octant, and maps the foot back.
ShapeFoot ellipsoidFoot(const SampleOptions& options, const Vec3& point) {
  std::array<int, 3> order = {0, 1, 2};
  std::stable_sort(order.begin(), order.end(),
                   [&](int i, int j) { return options.semiAxes[i] > options.semiAxes[j]; });
  Vec3 sortedAxes, sortedPoint;
  for (int k = 0; k < 3; ++k) {
    sortedAxes[k] = options.semiAxes[order[static_cast<std::size_t>(k)]];
    sortedPoint[k] = std::abs(point[order[static_cast<std::size_t>(k)]]);
  }
  const Vec3 sortedFoot = sortedEllipsoidFoot(sortedAxes, sortedPoint);
  Vec3 foot;
  for (int k = 0; k < 3; ++k) {
    const int axis = order[static_cast<std::size_t>(k)];
    foot[axis] = std::copysign(sortedFoot[k], point[axis]);
  }
  const double distance = (point - foot).norm();
  return {foot, point.cwiseQuotient(options.semiAxes).squaredNorm() < 1 ? -distance : distance};
}

// ---- minimisation on a box, for the patches ----------------------------

template <int N>
using VecN = Eigen::Matrix<double, N, 1>;
template <int N>
using MatN = Eigen::Matrix<double, N, N>;

template <int N>
struct LocalModel {
  double value = 0;
  VecN<N> gradient;
  MatN<N> hessian;
};

template <int N>
struct Minimum {
  VecN<N> at;
  double value = 0;
};

// The gradient and Hessian on the coordinates that are free at x: those at
// a bound whose descent direction leaves the box are held (their rows set
// to the identity, their gradient to 0).
template <int N>
LocalModel<N> freeModel(const LocalModel<N>& model, const VecN<N>& x, const VecN<N>& lower, const VecN<N>& upper) {
  LocalModel<N> free = model;
  for (int k = 0; k < N; ++k) {
    const bool held = (x[k] >= upper[k] && model.gradient[k] < 0) || (x[k] <= lower[k] && model.gradient[k] > 0);
    if (!held) continue;
    free.gradient[k] = 0;
    free.hessian.row(k).setZero();
    free.hessian.col(k).setZero();
    free.hessian(k, k) = 1;
  }
  return free;
}

// Projected Newton on the box [lower, upper] (Bertsekas 1982): on the free
// coordinates a Newton step, its Hessian shifted until positive definite
// where it is not, then halved until the objective decreases. Once no step
// decreases it (the value is flat to rounding, the point still ~1e-8 off),
// full Newton steps continue while they shrink the free gradient, which
// brings the point itself to rounding (the value may then rise by a
// rounding error, ~1e-18 of it).
template <int N, class Objective>
Minimum<N> minimizeOnBox(const Objective& objective, VecN<N> x, const VecN<N>& lower, const VecN<N>& upper) {
  x = x.cwiseMax(lower).cwiseMin(upper);
  LocalModel<N> current = objective(x);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const LocalModel<N> free = freeModel(current, x, lower, upper);
    const VecN<N>& gradient = free.gradient;
    const MatN<N>& hessian = free.hessian;
    if (gradient.isZero(0)) break;
    const double scale = 1 + hessian.cwiseAbs().maxCoeff();
    double shift = 0;
    Eigen::LLT<MatN<N>> factor(hessian);
    while (factor.info() != Eigen::Success) {
      shift = shift == 0 ? 1e-10 * scale : 10 * shift;
      factor.compute(hessian + shift * MatN<N>::Identity());
    }
    const VecN<N> step = -factor.solve(gradient);
    bool improved = false;
    VecN<N> trial;
    LocalModel<N> candidate;
    double length = 1;
    for (int halving = 0; halving < 60 && !improved; ++halving, length *= 0.5) {
      trial = (x + length * step).cwiseMax(lower).cwiseMin(upper);
      if (trial == x) break;
      candidate = objective(trial);
      improved = candidate.value < current.value;
    }
    if (!improved) {
      trial = (x + step).cwiseMax(lower).cwiseMin(upper);
      candidate = objective(trial);
      improved = trial != x && freeModel(candidate, trial, lower, upper).gradient.norm() < gradient.norm();
    }
    if (!improved) break;
    x = trial;
    current = candidate;
  }
  return {x, current.value};
}

// The grid points of a regular grid (`cells` + 1 nodes a side, row-major)
// whose value is at most that of every neighbour (8 in 2D, 2 in 1D), the
// lowest first (ties by index); at most `limit` of them.
std::vector<std::size_t> gridMinima(const std::vector<double>& values, std::size_t side, int dimension,
                                    std::size_t limit) {
  std::vector<std::size_t> minima;
  const auto rows = dimension == 2 ? side : 1;
  for (std::size_t row = 0; row < rows; ++row)
    for (std::size_t column = 0; column < side; ++column) {
      const double value = values[row * side + column];
      bool lowest = true;
      for (int dr = -1; dr <= 1 && lowest; ++dr)
        for (int dc = -1; dc <= 1 && lowest; ++dc) {
          const auto r = static_cast<std::ptrdiff_t>(row) + dr, c = static_cast<std::ptrdiff_t>(column) + dc;
          if (r < 0 || c < 0 || r >= static_cast<std::ptrdiff_t>(rows) || c >= static_cast<std::ptrdiff_t>(side))
            continue;
          lowest = values[static_cast<std::size_t>(r) * side + static_cast<std::size_t>(c)] >= value;
        }
      if (lowest) minima.push_back(row * side + column);
    }
  std::stable_sort(minima.begin(), minima.end(), [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
  if (minima.size() > limit) minima.resize(limit);
  return minima;
}

// Grid nodes per side of a window of `width` scanned at `step`: at least
// 3, and capped so that a far point costs at most ~10^5 evaluations.
std::size_t gridSide(double width, double step) {
  return static_cast<std::size_t>(std::clamp(std::ceil(width / step), 2.0, 300.0)) + 1;
}

constexpr std::size_t kRefinedMinima = 32;

// ---- height fields ----------------------------------------------------

// A length below the scale of the field's features, the grid step of the
// search (a quarter of 1/ω, of the trough width s, of the quadric's radius
// of curvature 1/(2|a|)).
double featureLength(const SampleOptions& options) {
  const double w = options.halfWidth;
  switch (options.shape) {
    case Shape::wave1:
    case Shape::wave2:
      return options.waveFrequency != 0 ? std::min(w, 0.25 / std::abs(options.waveFrequency)) : w;
    case Shape::sharp: return std::min(w, 0.25 * options.sharpWidth);
    case Shape::paraboloid:
    case Shape::saddle:
      return options.quadricCoefficient != 0 ? std::min(w, 0.125 / std::abs(options.quadricCoefficient)) : w;
    default: return w;
  }
}

// |(x, y, f(x, y)) - p|^2 and its derivatives in (x, y).
LocalModel<2> heightObjective(const SampleOptions& options, const Vec3& point, const VecN<2>& at) {
  const shape_fields::HeightDerivatives h = shape_fields::heightField(options, at.x(), at.y());
  const double dx = at.x() - point.x(), dy = at.y() - point.y(), dz = h.f - point.z();
  LocalModel<2> model;
  model.value = dx * dx + dy * dy + dz * dz;
  model.gradient = 2 * VecN<2>(dx + dz * h.fx, dy + dz * h.fy);
  model.hessian << 1 + h.fx * h.fx + dz * h.fxx, h.fx * h.fy + dz * h.fxy, h.fx * h.fy + dz * h.fxy,
      1 + h.fy * h.fy + dz * h.fyy;
  model.hessian *= 2;
  return model;
}

// Any surface point bounds the distance, so the foot lies within that bound
// of p: the window scanned around the vertical projection.
ShapeFoot heightFieldFoot(const SampleOptions& options, const Vec3& point) {
  const double w = options.halfWidth;
  const auto objective = [&](const VecN<2>& at) { return heightObjective(options, point, at); };
  const VecN<2> lower(-w, -w), upper(w, w);
  const VecN<2> vertical = VecN<2>(point.x(), point.y()).cwiseMax(lower).cwiseMin(upper);
  const double bound = std::sqrt(objective(vertical).value);
  const VecN<2> from = (VecN<2>(point.x(), point.y()) - VecN<2>::Constant(bound)).cwiseMax(lower);
  const VecN<2> to = (VecN<2>(point.x(), point.y()) + VecN<2>::Constant(bound)).cwiseMin(upper);
  const double step = featureLength(options);
  const std::size_t side = gridSide((to - from).maxCoeff(), step);
  std::vector<double> values(side * side);
  const auto node = [&](std::size_t index) {
    const double u = static_cast<double>(index % side) / static_cast<double>(side - 1);
    const double v = static_cast<double>(index / side) / static_cast<double>(side - 1);
    return VecN<2>(from.x() + u * (to.x() - from.x()), from.y() + v * (to.y() - from.y()));
  };
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = objective(node(i)).value;
  Minimum<2> best = minimizeOnBox<2>(objective, vertical, lower, upper);
  for (const std::size_t index : gridMinima(values, side, 2, kRefinedMinima)) {
    const Minimum<2> candidate = minimizeOnBox<2>(objective, node(index), lower, upper);
    if (candidate.value < best.value) best = candidate;
  }
  const shape_fields::HeightDerivatives h = shape_fields::heightField(options, best.at.x(), best.at.y());
  return footOnSide(point, Vec3(best.at.x(), best.at.y(), h.f), Vec3(-h.fx, -h.fy, 1));
}

// ---- hyperboloid: its meridian, by rotation symmetry ------------------

// The meridian in the half-plane of p: (R(z), z), R = sqrt(a^2 + z^2), and
// h(z) = (R - ρ)^2 + (z - z_p)^2 with ρ = |p_xy|:
// h' = 2 ((R - ρ) z/R + z - z_p), h'' = 2 ((z/R)^2 + (R - ρ) a^2/R^3 + 1).
ShapeFoot hyperboloidFoot(const SampleOptions& options, const Vec3& point) {
  const double waist2 = options.hyperboloidWaist * options.hyperboloidWaist;
  const double zMax = std::sqrt(1 - waist2);
  const double axisDistance = std::hypot(point.x(), point.y());
  const auto objective = [&](const VecN<1>& at) {
    const double z = at[0], ring = std::sqrt(waist2 + z * z), slope = z / ring;
    LocalModel<1> model;
    model.value = (ring - axisDistance) * (ring - axisDistance) + (z - point.z()) * (z - point.z());
    model.gradient[0] = 2 * ((ring - axisDistance) * slope + z - point.z());
    model.hessian(0, 0) = 2 * (slope * slope + (ring - axisDistance) * waist2 / (ring * ring * ring) + 1);
    return model;
  };
  const VecN<1> lower(-zMax), upper(zMax);
  const std::size_t side = gridSide(2 * zMax, std::min(options.hyperboloidWaist, zMax) / 8);
  std::vector<double> values(side);
  const auto node = [&](std::size_t index) {
    return VecN<1>(-zMax + 2 * zMax * static_cast<double>(index) / static_cast<double>(side - 1));
  };
  for (std::size_t i = 0; i < side; ++i) values[i] = objective(node(i)).value;
  Minimum<1> best = minimizeOnBox<1>(objective, VecN<1>(point.z()), lower, upper);
  for (const std::size_t index : gridMinima(values, side, 1, kRefinedMinima)) {
    const Minimum<1> candidate = minimizeOnBox<1>(objective, node(index), lower, upper);
    if (candidate.value < best.value) best = candidate;
  }
  const Vec3 radial = axisDistance > 0 ? Vec3(point.x() / axisDistance, point.y() / axisDistance, 0) : Vec3::UnitX();
  const double z = best.at[0], ring = std::sqrt(waist2 + z * z);
  const Vec3 foot = ring * radial + z * Vec3::UnitZ();
  return footOnSide(point, foot, Vec3(foot.x(), foot.y(), -z));
}

// ---- goursat: Newton on the Lagrange system ---------------------------

// The surface point in direction w: G is star-shaped about 0, and
// G(t w) = S4 t^4 - t^2 - 1/2 = 0 (S4 = |w|_4^4) has the one positive root
// t^2 = (1 + sqrt(1 + 2 S4)) / (2 S4) (shapes.cpp).
Vec3 goursatRadialPoint(const Vec3& direction) {
  const Vec3 w = direction.normalized();
  const double s4 = w.array().pow(4).sum();
  const double t = std::sqrt((1 + std::sqrt(1 + 2 * s4)) / (2 * s4));
  return t * w / shape_fields::kGoursatScale;
}

// Starting points: the surface points in the directions of a cube map,
// 24 x 24 cell centres on each face (spacing about 0.08).
struct GoursatTable {
  std::vector<Vec3> points;
  KdTree tree;
  GoursatTable() : points(makePoints()), tree(points) {}
  static std::vector<Vec3> makePoints() {
    constexpr int cells = 24;
    std::vector<Vec3> points;
    for (int axis = 0; axis < 3; ++axis)
      for (const double sign : {-1.0, 1.0})
        for (int i = 0; i < cells; ++i)
          for (int j = 0; j < cells; ++j) {
            Vec3 direction = Vec3::Zero();
            direction[axis] = sign;
            direction[(axis + 1) % 3] = -1 + (i + 0.5) * 2.0 / cells;
            direction[(axis + 2) % 3] = -1 + (j + 0.5) * 2.0 / cells;
            points.push_back(goursatRadialPoint(direction));
          }
    return points;
  }
};

const GoursatTable& goursatTable() {
  static const GoursatTable table;
  return table;
}

// Newton on r(x, λ) = (x - p + λ∇F(x), F(x)) = 0, the first-order
// conditions of min |x - p|^2 subject to F(x) = 0, with the Jacobian
// [[I + λ∇²F, ∇F], [∇F^T, 0]]; steps capped at 0.25 (an eighth of the
// shape). Returns the iterate, a surface point when |F|/|∇F| is rounding.
Vec3 goursatLagrangeNewton(const Vec3& point, Vec3 x) {
  Vec3 gradient = shape_fields::goursatGradient(x);
  double multiplier = (point - x).dot(gradient) / gradient.squaredNorm();
  for (int iteration = 0; iteration < 60; ++iteration) {
    gradient = shape_fields::goursatGradient(x);
    Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();
    jacobian.topLeftCorner<3, 3>() = Mat3::Identity() + multiplier * shape_fields::goursatHessian(x);
    jacobian.topRightCorner<3, 1>() = gradient;
    jacobian.bottomLeftCorner<1, 3>() = gradient.transpose();
    Eigen::Vector4d residual;
    residual.head<3>() = x - point + multiplier * gradient;
    residual[3] = shape_fields::goursatValue(x);
    Eigen::Vector4d step = -jacobian.partialPivLu().solve(residual);
    if (!step.allFinite()) break;
    const double length = step.head<3>().norm();
    if (length > 0.25) step *= 0.25 / length;
    x += step.head<3>();
    multiplier += step[3];
    if (length <= 1e-15 * (1 + x.norm())) break;
  }
  return x;
}

ShapeFoot goursatFoot(const Vec3& point) {
  const GoursatTable& table = goursatTable();
  std::vector<Index> nearest;
  std::vector<double> sqDistances;
  table.tree.knn(point, 4, nearest, sqDistances);
  std::vector<Vec3> starts;
  if (point.norm() > 0) starts.push_back(goursatRadialPoint(point));
  for (const Index index : nearest) starts.push_back(table.points[index]);
  Vec3 best = starts.front();
  double bestDistance = (best - point).norm();
  for (const Vec3& start : starts) {
    const Vec3 candidate = goursatLagrangeNewton(point, start);
    const double onSurface = std::abs(shape_fields::goursatValue(candidate)) /
                             shape_fields::goursatGradient(candidate).norm();
    const double distance = (candidate - point).norm();
    if (candidate.allFinite() && onSurface <= 1e-13 && distance < bestDistance) {
      best = candidate;
      bestDistance = distance;
    }
  }
  return {best, shape_fields::goursatValue(point) < 0 ? -bestDistance : bestDistance};
}

}  // namespace

ShapeFoot closestPointOnShape(const SampleOptions& options, const Vec3& point) {
  validateShapeOptions(options);
  if (!point.allFinite()) return {Vec3::Constant(kNaN), kNaN};
  switch (options.shape) {
    case Shape::sphere: return sphereFoot(options, point);
    case Shape::torus: return torusFoot(options, point);
    case Shape::ellipsoid: return ellipsoidFoot(options, point);
    case Shape::plane: return planeFoot(options, point);
    case Shape::wave1:
    case Shape::wave2:
    case Shape::sharp:
    case Shape::paraboloid:
    case Shape::saddle: return heightFieldFoot(options, point);
    case Shape::hyperboloid: return hyperboloidFoot(options, point);
    case Shape::goursat: return goursatFoot(point);
    case Shape::cube:
    case Shape::rounded_box: return boxFoot(options, point);
  }
  return {Vec3::Constant(kNaN), kNaN};
}

double signedDistanceToShape(const SampleOptions& options, const Vec3& point) {
  return closestPointOnShape(options, point).signedDistance;
}

double distanceToShape(const SampleOptions& options, const Vec3& point) {
  return std::abs(signedDistanceToShape(options, point));
}

namespace {

template <class Distance>
std::vector<double> eachPoint(const SampleOptions& options, Positions points, const ProgressFn& progress,
                              const Distance& distance) {
  validateShapeOptions(options);
  std::vector<double> distances(points.size());
  parallelFor(points.size(), [&](std::size_t i) { distances[i] = distance(options, points[i]); }, progress);
  return distances;
}

}  // namespace

std::vector<double> distancesToShape(const SampleOptions& options, Positions points, const ProgressFn& progress) {
  return eachPoint(options, points, progress, distanceToShape);
}

std::vector<double> signedDistancesToShape(const SampleOptions& options, Positions points,
                                           const ProgressFn& progress) {
  return eachPoint(options, points, progress, signedDistanceToShape);
}

}  // namespace pcflow
