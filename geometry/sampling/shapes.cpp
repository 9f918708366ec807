#include "pcflow/geometry/sampling/shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/sampling/shape_fields.hpp"

namespace pcflow {

using shape_fields::HeightDerivatives;
using shape_fields::heightField;

namespace {

constexpr double kTwoPi = 6.283185307179586;

constexpr std::array<std::string_view, 13> kShapeNames = {"sphere", "torus",      "ellipsoid", "plane",
                                                          "wave1",  "wave2",      "sharp",     "paraboloid",
                                                          "saddle", "hyperboloid", "goursat",  "cube",
                                                          "rounded_box"};

// A sample and the first two derivatives of its implicit function there;
// edgeDistance for the shapes with edges.
struct SurfacePoint {
  Vec3 position;
  Vec3 gradient;
  Mat3 hessian;
  double edgeDistance = 0;
};

// Uniform on the unit sphere by Archimedes' hat-box theorem: z uniform in
// [-1, 1] and the azimuth uniform give equal area to equal z-bands, so the
// density is exactly uniform (no normalised Gaussian triple, no rejection).
Vec3 unitSpherePoint(Random& rng) {
  const double z = rng.uniform(-1, 1);
  const double azimuth = rng.uniform(0, kTwoPi);
  const double ringRadius = std::sqrt(std::max(0.0, 1 - z * z));
  return {ringRadius * std::cos(azimuth), ringRadius * std::sin(azimuth), z};
}

// F = |x|^2 - R^2: ∇F = 2x (outward), ∇²F = 2I.
SurfacePoint sampleSphere(const SampleOptions& options, Random& rng) {
  const Vec3 position = options.radius * unitSpherePoint(rng);
  return {position, 2 * position, 2 * Mat3::Identity()};
}

// F = x^2/a^2 + y^2/b^2 + z^2/c^2 - 1, the image of the unit sphere under
// x = D u, D = diag(a, b, c). Nanson's formula gives the area element
// dA_E = det D |D^-1 u| dA_S = abc sqrt(u_x^2/a^2 + u_y^2/b^2 + u_z^2/c^2) dA_S,
// so u uniform on the sphere is accepted with probability
// min(a, b, c) |D^-1 u| <= 1 (|D^-1 u| <= |u| / min(a, b, c) since |u| = 1):
// proportional to the stretch, and at least min/max per try.
SurfacePoint sampleEllipsoid(const SampleOptions& options, Random& rng) {
  const Vec3& axes = options.semiAxes;
  const Vec3 inverseSquared = axes.cwiseProduct(axes).cwiseInverse();
  const double smallestAxis = axes.minCoeff();
  Vec3 u;
  do {
    u = unitSpherePoint(rng);
  } while (!(rng.uniform() < smallestAxis * std::sqrt(u.cwiseProduct(u).dot(inverseSquared))));
  const Vec3 position = axes.cwiseProduct(u);
  return {position, 2 * position.cwiseProduct(inverseSquared),
          Mat3((2 * inverseSquared).asDiagonal())};
}

// Parametrisation p(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v)
// with area element |p_u × p_v| du dv = r (R + r cos v) du dv: u uniform, and
// v uniform accepted with probability (R + r cos v) / (R + r).
// F = (ρ - R)^2 + z^2 - r^2 with ρ = |p_xy| and ρ̂ = p_xy / ρ:
// ∇F = 2(ρ - R) ρ̂ + 2z e_z (outward: away from the ring point R ρ̂),
// ∇²F = 2 ρ̂ρ̂^T + 2 (ρ - R)/ρ (I_xy - ρ̂ρ̂^T) + 2 e_z e_z^T.
SurfacePoint sampleTorus(const SampleOptions& options, Random& rng) {
  const double ringRadius = options.majorRadius, tubeRadius = options.minorRadius;
  const double u = rng.uniform(0, kTwoPi);
  double v = 0;
  do {
    v = rng.uniform(0, kTwoPi);
  } while (!(rng.uniform() * (ringRadius + tubeRadius) < ringRadius + tubeRadius * std::cos(v)));
  const double distanceToAxis = ringRadius + tubeRadius * std::cos(v);
  const Vec3 position(distanceToAxis * std::cos(u), distanceToAxis * std::sin(u),
                      tubeRadius * std::sin(v));

  const double rho = std::hypot(position.x(), position.y());
  const Vec3 radial(position.x() / rho, position.y() / rho, 0);
  const Vec3 axis = Vec3::UnitZ();
  const Mat3 radialProjector = radial * radial.transpose();
  const Mat3 planeProjector = Vec3(1, 1, 0).asDiagonal();
  const Vec3 gradient = 2 * (rho - ringRadius) * radial + 2 * position.z() * axis;
  const Mat3 hessian = 2 * radialProjector +
                       2 * (rho - ringRadius) / rho * (planeProjector - radialProjector) +
                       2 * axis * axis.transpose();
  return {position, gradient, hessian};
}

// F = x^2 + y^2 - z^2 - a^2 for |z| <= sqrt(1 - a^2) (so that the widest
// rings, of radius 1, keep it in [-1, 1]^3). The rings have radius
// rho(z) = sqrt(a^2 + z^2) and the area element rho sqrt(1 + rho'^2) dθ dz =
// sqrt(a^2 + 2 z^2) dθ dz: θ uniform, z uniform accepted with probability
// sqrt(a^2 + 2 z^2) / sqrt(a^2 + 2 z_max^2).
// ∇F = 2 (x, y, -z) (outward: away from the axis), ∇²F = diag(2, 2, -2).
SurfacePoint sampleHyperboloid(const SampleOptions& options, Random& rng) {
  const double waist2 = options.hyperboloidWaist * options.hyperboloidWaist;
  const double zMax = std::sqrt(1 - waist2);
  const double densityBound = std::sqrt(waist2 + 2 * zMax * zMax);
  const double azimuth = rng.uniform(0, kTwoPi);
  double z = 0;
  do {
    z = rng.uniform(-zMax, zMax);
  } while (!(rng.uniform() * densityBound < std::sqrt(waist2 + 2 * z * z)));
  const double ringRadius = std::sqrt(waist2 + z * z);
  const Vec3 position(ringRadius * std::cos(azimuth), ringRadius * std::sin(azimuth), z);
  return {position, 2 * Vec3(position.x(), position.y(), -z), Vec3(2, 2, -2).asDiagonal()};
}

// A Goursat-like quartic, the rounded cube G(x) = |x|_4^4 - |x|^2 - 1/2 = 0,
// scaled by 1/s so that it spans [-1, 1]^3: F(x) = G(s x). Half its area has
// K < 0 (the saddles between the bulging corners and the flattened faces).
// G is star-shaped about 0: along a unit direction w, with S4 = |w|_4^4, the
// radius t solves S4 t^4 - t^2 - 1/2 = 0, whose one positive root is
// t^2 = (1 + sqrt(1 + 2 S4)) / (2 S4). A direction w uniform on the sphere,
// mapped to p = t(w) w, has the area element t^2 / (n . w) dω; it is
// accepted with probability (t^2 / (n . w)) / bound.
// ∇G = 4 x^3 - 2 x (componentwise), ∇²G = diag(12 x^2 - 2); ∇F = s ∇G(s x), ∇²F = s^2 ∇²G(s x).
// The constants are the maxima over the sphere of directions of x (the
// half-extent) and of t^2 / (n . w), found by refining a 801 x 801 grid of
// (polar, azimuth) angles eight times around its maximum.
constexpr double kGoursatExtent = 1.2720196495140694;
constexpr double kGoursatDensityBound = 3.59;  // the maximum is 3.5887143

SurfacePoint sampleGoursat(Random& rng) {
  Vec3 position, gradient;
  while (true) {
    const Vec3 direction = unitSpherePoint(rng);
    const double s4 = direction.array().pow(4).sum();
    const double t = std::sqrt((1 + std::sqrt(1 + 2 * s4)) / (2 * s4));
    position = t * direction;
    gradient = 4 * position.array().cube() - 2 * position.array();
    if (rng.uniform() * kGoursatDensityBound * gradient.dot(direction) < t * t * gradient.norm()) break;
  }
  const Vec3 hessianDiagonal = 12 * position.array().square() - 2;
  return {position / kGoursatExtent, kGoursatExtent * gradient,
          Mat3((kGoursatExtent * kGoursatExtent * hessianDiagonal).asDiagonal())};
}

// The rounded box (the cube is its radius 0): the points at distance ρ from
// the inner box [-a, a]^3. Its area is 6 (2a)^2 on the faces, 12 (π/2) ρ 2a
// on the quarter-cylinder fillets and 4πρ^2 on the eight sphere octants; a
// part is drawn with probability proportional to its area, then a point
// uniform on it: (u, v) uniform on a face; on a fillet the arc length ρθ and
// the position along the edge, both uniform (a cylinder's area element is
// ρ dθ dt); at the corners a uniform direction w, whose octant picks the
// corner c = a sign(w) and gives the point c + ρ w.
// Implicit functions of the parts: a face F = ±x_k - h (∇F = ±e_k, ∇²F = 0);
// a fillet along e_k through c, F = |P(x - c)|^2 - ρ^2 with P = I - e_k e_k^T
// (∇F = 2ρ n, ∇²F = 2P: curvature 1/ρ around the edge, 0 along it); a
// corner F = |x - c|^2 - ρ^2 (∇F = 2ρ n, ∇²F = 2I: umbilic 1/ρ).
SurfacePoint sampleBox(const SampleOptions& options, Random& rng) {
  const double a = shape_fields::boxInnerHalfSide(options), rho = shape_fields::boxRoundingRadius(options);
  const double faceArea = 24 * a * a, filletArea = 12 * std::numbers::pi * a * rho,
               cornerArea = 4 * std::numbers::pi * rho * rho;
  const double part = rng.uniform() * (faceArea + filletArea + cornerArea);
  SurfacePoint point;
  if (part < faceArea) {
    const int face = std::min(5, static_cast<int>(6 * rng.uniform()));
    const int axis = face / 2;
    const double sign = face % 2 ? -1.0 : 1.0;
    const double u = rng.uniform(-a, a), v = rng.uniform(-a, a);
    point.position[axis] = sign * (a + rho);
    point.position[(axis + 1) % 3] = u;
    point.position[(axis + 2) % 3] = v;
    point.gradient = sign * Vec3::Unit(axis);
    point.hessian = Mat3::Zero();
    point.edgeDistance = std::min(a - std::abs(u), a - std::abs(v));
  } else if (part < faceArea + filletArea) {
    const int edge = std::min(11, static_cast<int>(12 * rng.uniform()));
    const int axis = edge / 4, first = (axis + 1) % 3, second = (axis + 2) % 3;
    const double firstSign = edge & 1 ? -1.0 : 1.0, secondSign = edge & 2 ? -1.0 : 1.0;
    const double alongEdge = rng.uniform(-a, a), angle = rng.uniform(0, 0.5 * std::numbers::pi);
    const Vec3 normal =
        firstSign * std::cos(angle) * Vec3::Unit(first) + secondSign * std::sin(angle) * Vec3::Unit(second);
    Vec3 centre = Vec3::Zero();
    centre[axis] = alongEdge;
    centre[first] = firstSign * a;
    centre[second] = secondSign * a;
    point.position = centre + rho * normal;
    point.gradient = 2 * rho * normal;
    point.hessian = 2 * (Mat3::Identity() - Vec3::Unit(axis) * Vec3::Unit(axis).transpose());
  } else {
    const Vec3 direction = unitSpherePoint(rng);
    const Vec3 corner(std::copysign(a, direction.x()), std::copysign(a, direction.y()),
                      std::copysign(a, direction.z()));
    point.position = corner + rho * direction;
    point.gradient = 2 * rho * direction;
    point.hessian = 2 * Mat3::Identity();
  }
  return point;
}

// A proven upper bound of the area stretch sqrt(1 + |∇f|^2) on the domain,
// for rejection sampling (a bound below the true maximum would bias the
// density, one above it only costs tries).
//   plane: |∇f| = 0, bound 1.
//   wave1: |f_x| = Aω |sin ωx| <= Aω.
//   wave2: |∇f|^2 = (Aω)^2 (sin²ωx cos²ωy + cos²ωx sin²ωy) and, with
//     p = sin²ωx, q = sin²ωy in [0, 1], p(1-q) + (1-p)q = 1 - pq - (1-p)(1-q)
//     <= 1, so |∇f| <= Aω.
//   sharp: |g'(t)| = (2|t|/s^2) exp(-t^2/s^2) is maximal where
//     d/dt [t exp(-t^2/s^2)] = (1 - 2t^2/s^2) exp(..) = 0, i.e. t^2 = s^2/2,
//     so |g'| <= sqrt(2) e^{-1/2} / s and, by the triangle inequality over
//     the two troughs, |f_x| <= 2 sqrt(2) e^{-1/2} / s (≈ 17.2 for s = 0.1;
//     the default's acceptance rate is about 1/7).
//   paraboloid, saddle: |∇f| = 2|a| |(x, y)| <= 2 |a| sqrt(2) w on the square.
double stretchBound(const SampleOptions& options) {
  switch (options.shape) {
    case Shape::wave1:
    case Shape::wave2: {
      const double slope = std::abs(options.waveAmplitude * options.waveFrequency);
      return std::sqrt(1 + slope * slope);
    }
    case Shape::sharp: {
      const double slope = 2 * std::sqrt(2.0) * std::exp(-0.5) / options.sharpWidth;
      return std::sqrt(1 + slope * slope);
    }
    case Shape::paraboloid:
    case Shape::saddle: {
      const double slope = 2 * std::abs(options.quadricCoefficient) * std::sqrt(2.0) * options.halfWidth;
      return std::sqrt(1 + slope * slope);
    }
    default:
      return 1;
  }
}

// F = z - f(x, y): ∇F = (-f_x, -f_y, 1) (so n_z > 0), ∇²F = -[f_xx f_xy 0; f_xy f_yy 0; 0 0 0].
// (x, y) uniform on the square accepted with probability
// sqrt(1 + |∇f|^2) / bound, the area element of the graph over dx dy.
SurfacePoint sampleHeightField(const SampleOptions& options, double bound, Random& rng) {
  const double w = options.halfWidth;
  double x = 0, y = 0;
  HeightDerivatives h;
  do {
    x = rng.uniform(-w, w);
    y = rng.uniform(-w, w);
    h = heightField(options, x, y);
  } while (!(rng.uniform() * bound < std::sqrt(1 + h.fx * h.fx + h.fy * h.fy)));
  Mat3 hessian;
  hessian << -h.fxx, -h.fxy, 0, -h.fxy, -h.fyy, 0, 0, 0, 0;
  return {Vec3(x, y, h.f), Vec3(-h.fx, -h.fy, 1), hessian};
}

void requirePositive(double value, const char* name) {
  if (!(value > 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("sampleShape: ") + name +
                                " must be positive and finite, got " + std::to_string(value));
}

void requireFinite(double value, const char* name) {
  if (!std::isfinite(value))
    throw std::invalid_argument(std::string("sampleShape: ") + name + " must be finite, got " +
                                std::to_string(value));
}

}  // namespace

void validateShapeOptions(const SampleOptions& options) {
  switch (options.shape) {
    case Shape::sphere:
      requirePositive(options.radius, "radius");
      break;
    case Shape::torus:
      requirePositive(options.minorRadius, "minorRadius");
      requirePositive(options.majorRadius, "majorRadius");
      if (!(options.minorRadius < options.majorRadius))
        throw std::invalid_argument(
            "sampleShape: the torus needs minorRadius < majorRadius (a ring torus), got r = " +
            std::to_string(options.minorRadius) + ", R = " + std::to_string(options.majorRadius));
      break;
    case Shape::hyperboloid:
      if (!(options.hyperboloidWaist > 0 && options.hyperboloidWaist < 1))
        throw std::invalid_argument("sampleShape: hyperboloidWaist must be in (0, 1), got " +
                                    std::to_string(options.hyperboloidWaist));
      break;
    case Shape::goursat: break;
    case Shape::cube:
    case Shape::rounded_box:
      requirePositive(options.boxSide, "boxSide");
      if (options.shape == Shape::rounded_box) {
        requirePositive(options.roundingRadius, "roundingRadius");
        if (!(options.roundingRadius < 0.5 * options.boxSide))
          throw std::invalid_argument(
              "sampleShape: the rounded box needs roundingRadius < boxSide / 2 (flat faces left), got radius " +
              std::to_string(options.roundingRadius) + ", side " + std::to_string(options.boxSide));
      }
      break;
    case Shape::ellipsoid:
      requirePositive(options.semiAxes.x(), "semiAxes.x");
      requirePositive(options.semiAxes.y(), "semiAxes.y");
      requirePositive(options.semiAxes.z(), "semiAxes.z");
      break;
    case Shape::plane:
    case Shape::wave1:
    case Shape::wave2:
    case Shape::sharp:
    case Shape::paraboloid:
    case Shape::saddle:
      requirePositive(options.halfWidth, "halfWidth");
      if (options.shape == Shape::wave1 || options.shape == Shape::wave2) {
        requireFinite(options.waveAmplitude, "waveAmplitude");
        requireFinite(options.waveFrequency, "waveFrequency");
      }
      if (options.shape == Shape::sharp) {
        requireFinite(options.sharpCenter, "sharpCenter");
        requirePositive(options.sharpWidth, "sharpWidth");
      }
      if (options.shape == Shape::paraboloid || options.shape == Shape::saddle)
        requireFinite(options.quadricCoefficient, "quadricCoefficient");
      break;
  }
}

SampledShape sampleShape(const SampleOptions& options, const ProgressFn& progress) {
  validateShapeOptions(options);
  const std::size_t count = options.count;
  SampledShape result;
  result.positions.resize(count);
  result.normal.resize(count);
  result.dmin.resize(count);
  result.dmax.resize(count);
  result.kmin.resize(count);
  result.kmax.resize(count);
  result.meanCurvature.resize(count);
  result.gaussCurvature.resize(count);
  if (hasEdges(options.shape)) result.edgeDistance.resize(count);

  const double bound = stretchBound(options);
  parallelFor(
      count,
      [&](std::size_t i) {
        Random rng(options.seed, i);
        SurfacePoint point;
        switch (options.shape) {
          case Shape::sphere: point = sampleSphere(options, rng); break;
          case Shape::torus: point = sampleTorus(options, rng); break;
          case Shape::ellipsoid: point = sampleEllipsoid(options, rng); break;
          case Shape::hyperboloid: point = sampleHyperboloid(options, rng); break;
          case Shape::goursat: point = sampleGoursat(rng); break;
          case Shape::cube:
          case Shape::rounded_box: point = sampleBox(options, rng); break;
          case Shape::plane:
          case Shape::wave1:
          case Shape::wave2:
          case Shape::sharp:
          case Shape::paraboloid:
          case Shape::saddle: point = sampleHeightField(options, bound, rng); break;
        }
        const SurfaceDifferential truth = implicitSurfaceDifferential(point.gradient, point.hessian);
        result.positions[i] = point.position;
        result.normal[i] = truth.normal;
        result.dmin[i] = truth.dmin;
        result.dmax[i] = truth.dmax;
        result.kmin[i] = truth.kmin;
        result.kmax[i] = truth.kmax;
        result.meanCurvature[i] = truth.meanCurvature;
        result.gaussCurvature[i] = truth.gaussCurvature;
        if (!result.edgeDistance.empty()) result.edgeDistance[i] = point.edgeDistance;
      },
      progress);
  return result;
}

bool hasEdges(Shape shape) { return shape == Shape::cube || shape == Shape::rounded_box; }

namespace shape_fields {

HeightDerivatives heightField(const SampleOptions& options, double x, double y) {
  HeightDerivatives h;
  switch (options.shape) {
    case Shape::wave1: {
      const double amplitude = options.waveAmplitude, frequency = options.waveFrequency;
      const double c = std::cos(frequency * x), s = std::sin(frequency * x);
      h.f = amplitude * c;
      h.fx = -amplitude * frequency * s;
      h.fxx = -amplitude * frequency * frequency * c;
      break;
    }
    case Shape::wave2: {
      const double amplitude = options.waveAmplitude, frequency = options.waveFrequency;
      const double cx = std::cos(frequency * x), sx = std::sin(frequency * x);
      const double cy = std::cos(frequency * y), sy = std::sin(frequency * y);
      const double curvatureScale = amplitude * frequency * frequency;
      h.f = amplitude * cx * cy;
      h.fx = -amplitude * frequency * sx * cy;
      h.fy = -amplitude * frequency * cx * sy;
      h.fxx = -curvatureScale * cx * cy;
      h.fyy = -curvatureScale * cx * cy;
      h.fxy = curvatureScale * sx * sy;
      break;
    }
    case Shape::sharp: {
      // f = -g(x - c) - g(x + c), g(t) = exp(-t^2/s^2),
      // g'(t) = -2t/s^2 g(t), g''(t) = (4t^2/s^4 - 2/s^2) g(t).
      const double sq = options.sharpWidth * options.sharpWidth;
      for (const double t : {x - options.sharpCenter, x + options.sharpCenter}) {
        const double g = std::exp(-t * t / sq);
        h.f -= g;
        h.fx += 2 * t / sq * g;
        h.fxx -= (4 * t * t / (sq * sq) - 2 / sq) * g;
      }
      break;
    }
    case Shape::paraboloid:
    case Shape::saddle: {
      const double a = options.quadricCoefficient, sign = options.shape == Shape::saddle ? -1.0 : 1.0;
      h.f = a * (x * x + sign * y * y);
      h.fx = 2 * a * x;
      h.fy = 2 * sign * a * y;
      h.fxx = 2 * a;
      h.fyy = 2 * sign * a;
      break;
    }
    default:  // plane: f = 0
      break;
  }
  return h;
}

bool isHeightField(Shape shape) {
  switch (shape) {
    case Shape::plane:
    case Shape::wave1:
    case Shape::wave2:
    case Shape::sharp:
    case Shape::paraboloid:
    case Shape::saddle: return true;
    default: return false;
  }
}

const double kGoursatScale = kGoursatExtent;

double goursatValue(const Vec3& x) {
  const Vec3 y = kGoursatScale * x;
  return y.array().pow(4).sum() - y.squaredNorm() - 0.5;
}

Vec3 goursatGradient(const Vec3& x) {
  const Vec3 y = kGoursatScale * x;
  return kGoursatScale * (4 * y.array().cube() - 2 * y.array());
}

Mat3 goursatHessian(const Vec3& x) {
  const Vec3 y = kGoursatScale * x;
  return Mat3((kGoursatScale * kGoursatScale * (12 * y.array().square() - 2)).matrix().asDiagonal());
}

double boxRoundingRadius(const SampleOptions& options) {
  return options.shape == Shape::rounded_box ? options.roundingRadius : 0.0;
}

double boxInnerHalfSide(const SampleOptions& options) { return 0.5 * options.boxSide - boxRoundingRadius(options); }

}  // namespace shape_fields

std::string_view shapeName(Shape shape) {
  const auto index = static_cast<std::size_t>(shape);
  if (index >= kShapeNames.size()) throw std::invalid_argument("shapeName: not a Shape value");
  return kShapeNames[index];
}

Shape parseShape(std::string_view name) {
  for (std::size_t i = 0; i < kShapeNames.size(); ++i)
    if (kShapeNames[i] == name) return static_cast<Shape>(i);
  std::string valid;
  for (const std::string_view known : kShapeNames) {
    if (!valid.empty()) valid += ", ";
    valid += known;
  }
  throw std::invalid_argument("unknown shape \"" + std::string(name) + "\"; valid shapes: " + valid);
}

std::span<const std::string_view> shapeNames() { return kShapeNames; }

GridMesh torusGridMesh(int nu, int nv, double majorRadius, double minorRadius) {
  if (nu < 3 || nv < 3) throw std::invalid_argument("torusGridMesh: nu and nv must be at least 3");
  GridMesh mesh;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      const double ring = majorRadius + minorRadius * std::cos(v);
      mesh.positions.emplace_back(ring * std::cos(u), ring * std::sin(u), minorRadius * std::sin(v));
    }
  auto vertex = [&](int i, int j) { return static_cast<Index>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      mesh.faces.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      mesh.faces.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  return mesh;
}

}  // namespace pcflow
