#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pcflow/geometry/sampling/shapes.hpp"

using pcflow::SampledShape;
using pcflow::SampleOptions;
using pcflow::Shape;
using pcflow::Vec3;
using pcflow::GridMesh;
using pcflow::Index;
using pcflow::torusGridMesh;

namespace {

constexpr double kPi = 3.141592653589793;

const auto kAllShapes = {Shape::sphere, Shape::torus,       Shape::ellipsoid, Shape::plane, Shape::wave1,
                         Shape::wave2,  Shape::sharp,       Shape::paraboloid, Shape::saddle, Shape::hyperboloid,
                         Shape::goursat, Shape::cube,       Shape::rounded_box};

// The Goursat-like quartic written out again: G(x) = x^4 + y^4 + z^4 - |x|^2 - 1/2
// at s x, s = 1.2720196 (the samples are the scaled surface x = y / s).
constexpr double kGoursatScale = 1.2720196495140694;
double goursatValue(const Vec3& p) {
  const Vec3 q = kGoursatScale * p;
  return q.array().pow(4).sum() - q.squaredNorm() - 0.5;
}
Vec3 goursatGradient(const Vec3& p) {
  const Vec3 q = kGoursatScale * p;
  return 4 * q.array().cube() - 2 * q.array();
}

// The height fields with the default options, written out again here (not
// taken from shapes.cpp): f and its derivatives.
struct Height {
  double f = 0, fx = 0, fy = 0, fxx = 0, fxy = 0, fyy = 0;
};

Height heightOf(Shape shape, double x, double y) {
  Height h;
  if (shape == Shape::wave1) {  // z = 0.2 cos 5x
    h = {0.2 * std::cos(5 * x), -std::sin(5 * x), 0, -5 * std::cos(5 * x), 0, 0};
  } else if (shape == Shape::wave2) {  // z = 0.2 cos 5x cos 5y
    const double cx = std::cos(5 * x), sx = std::sin(5 * x), cy = std::cos(5 * y),
                 sy = std::sin(5 * y);
    h = {0.2 * cx * cy, -sx * cy, -cx * sy, -5 * cx * cy, 5 * sx * sy, -5 * cx * cy};
  } else if (shape == Shape::paraboloid) {  // z = (x^2 + y^2) / 2
    h = {0.5 * (x * x + y * y), x, y, 1, 0, 1};
  } else if (shape == Shape::saddle) {  // z = (x^2 - y^2) / 2
    h = {0.5 * (x * x - y * y), x, -y, 1, 0, -1};
  } else if (shape == Shape::sharp) {
    // z = -e1 - e2, e = exp(-100 t^2) with t = x ∓ 0.1:
    // dz/dx = Σ 200 t e, d2z/dx2 = Σ (200 - 40000 t^2) e.
    for (const double t : {x - 0.1, x + 0.1}) {
      const double e = std::exp(-100 * t * t);
      h.f -= e;
      h.fx += 200 * t * e;
      h.fxx += (200 - 40000 * t * t) * e;
    }
  }
  return h;
}

bool isHeightField(Shape shape) {
  return shape == Shape::plane || shape == Shape::wave1 || shape == Shape::wave2 ||
         shape == Shape::sharp || shape == Shape::paraboloid || shape == Shape::saddle;
}

// The options every test here uses: defaults, except a non-unit sphere
// radius so that the radius parameter is exercised.
SampleOptions optionsFor(Shape shape, std::size_t count, std::uint64_t seed = 1) {
  SampleOptions options{.shape = shape, .count = count, .seed = seed};
  options.radius = 0.8;
  return options;
}

// The rounded box is the set at distance ρ from the inner box [-a, a]^3.
double innerHalfSide(const SampleOptions& o) { return 0.5 * o.boxSide - o.roundingRadius; }
Vec3 clampToInnerBox(const SampleOptions& o, const Vec3& p) {
  const double a = innerHalfSide(o);
  return p.cwiseMax(Vec3::Constant(-a)).cwiseMin(Vec3::Constant(a));
}

// The cube's face normal: the axis of the largest |p_k|.
Vec3 cubeFaceNormal(const Vec3& p) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(p[k]) > std::abs(p[axis])) axis = k;
  return std::copysign(1.0, p[axis]) * Vec3::Unit(axis);
}

// The implicit function of each shape (its zero set is the surface), and an
// outward (closed) or upward (height field) vector along its gradient.
double implicitValue(const SampleOptions& o, const Vec3& p) {
  switch (o.shape) {
    case Shape::sphere: return p.squaredNorm() - o.radius * o.radius;
    case Shape::torus: {
      const double ring = std::hypot(p.x(), p.y()) - o.majorRadius;
      return ring * ring + p.z() * p.z() - o.minorRadius * o.minorRadius;
    }
    case Shape::ellipsoid: return p.cwiseQuotient(o.semiAxes).squaredNorm() - 1;
    case Shape::hyperboloid:
      return p.x() * p.x() + p.y() * p.y() - p.z() * p.z() - o.hyperboloidWaist * o.hyperboloidWaist;
    case Shape::goursat: return goursatValue(p);
    case Shape::cube: return p.cwiseAbs().maxCoeff() - 1;
    case Shape::rounded_box: return (p - clampToInnerBox(o, p)).norm() - o.roundingRadius;
    default: return p.z() - heightOf(o.shape, p.x(), p.y()).f;
  }
}

Vec3 ringPoint(const SampleOptions& o, const Vec3& p) {
  return o.majorRadius * Vec3(p.x(), p.y(), 0).normalized();
}

Vec3 outwardDirection(const SampleOptions& o, const Vec3& p) {
  switch (o.shape) {
    case Shape::sphere: return p;
    case Shape::torus: return p - ringPoint(o, p);
    case Shape::ellipsoid: return p.cwiseQuotient(o.semiAxes.cwiseProduct(o.semiAxes));
    case Shape::hyperboloid: return {p.x(), p.y(), -p.z()};
    case Shape::goursat: return goursatGradient(p);
    case Shape::cube: return cubeFaceNormal(p);
    case Shape::rounded_box: return p - clampToInnerBox(o, p);
    default: {
      const Height h = heightOf(o.shape, p.x(), p.y());
      return {-h.fx, -h.fy, 1};
    }
  }
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool sameBits(const SampledShape& a, const SampledShape& b) {
  return sameBits(a.positions, b.positions) && sameBits(a.normal, b.normal) &&
         sameBits(a.dmin, b.dmin) && sameBits(a.dmax, b.dmax) && sameBits(a.kmin, b.kmin) &&
         sameBits(a.kmax, b.kmax) && sameBits(a.meanCurvature, b.meanCurvature) &&
         sameBits(a.gaussCurvature, b.gaussCurvature) && sameBits(a.edgeDistance, b.edgeDistance);
}

// Fraction of samples with predicate(p) true, and the check that it matches
// the exact area fraction within 5 binomial standard errors sqrt(p(1-p)/N)
// (a false alarm has probability ~6e-7).
void checkAreaFraction(const SampledShape& sample, double exactFraction,
                       const std::function<bool(const Vec3&)>& predicate) {
  const double n = static_cast<double>(sample.positions.size());
  const auto hits = std::count_if(sample.positions.begin(), sample.positions.end(), predicate);
  const double fraction = static_cast<double>(hits) / n;
  const double standardError = std::sqrt(exactFraction * (1 - exactFraction) / n);
  INFO("fraction " << fraction << ", exact area fraction " << exactFraction
                   << ", standard error " << standardError);
  CHECK(std::abs(fraction - exactFraction) <= 5 * standardError);
}

// Composite Simpson rule with `intervals` (even) subintervals; error
// O(h^4 max|f''''|), far below 1e-8 for the smooth integrands used here.
double simpson(const std::function<double(double)>& f, double a, double b, int intervals) {
  const double h = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int k = 1; k < intervals; ++k) sum += (k % 2 ? 4 : 2) * f(a + k * h);
  return sum * h / 3;
}

constexpr std::size_t kStatisticalCount = 100000;

}  // namespace

TEST_CASE("every sample lies on its surface with an exact, consistent frame", "[shapes]") {
  const Shape shape = GENERATE(values(kAllShapes));
  INFO("shape " << pcflow::shapeName(shape));
  const SampleOptions options = optionsFor(shape, 20000);
  const SampledShape s = pcflow::sampleShape(options);
  REQUIRE(s.positions.size() == options.count);
  REQUIRE(s.normal.size() == options.count);
  REQUIRE(s.dmin.size() == options.count);
  REQUIRE(s.dmax.size() == options.count);
  REQUIRE(s.kmin.size() == options.count);
  REQUIRE(s.kmax.size() == options.count);
  REQUIRE(s.meanCurvature.size() == options.count);
  REQUIRE(s.gaussCurvature.size() == options.count);

  // Worst case over the samples of each invariant. The positions come from
  // closed forms (a few roundings each), so |F| and the frame errors are
  // ~1e-16; the bounds below leave 100x slack. Curvatures reach ~200 (sharp),
  // so the H and K consistency is relative.
  double worstImplicit = 0, worstNormalLength = 0, worstNormalDirection = 0, worstDirection = 0,
         worstConsistency = 0;
  bool ordered = true, outward = true, inDomain = true;
  for (std::size_t i = 0; i < options.count; ++i) {
    const Vec3& p = s.positions[i];
    const Vec3& n = s.normal[i];
    worstImplicit = std::max(worstImplicit, std::abs(implicitValue(options, p)));
    worstNormalLength = std::max(worstNormalLength, std::abs(n.norm() - 1));
    worstNormalDirection =
        std::max(worstNormalDirection, (n - outwardDirection(options, p).normalized()).norm());
    outward = outward && n.dot(outwardDirection(options, p)) > 0;
    if (shape == Shape::sphere || shape == Shape::ellipsoid) outward = outward && n.dot(p) > 0;
    if (shape == Shape::torus) outward = outward && n.dot(p - ringPoint(options, p)) > 0;
    if (isHeightField(shape)) {
      outward = outward && n.z() > 0;
      inDomain = inDomain && std::abs(p.x()) <= 1 && std::abs(p.y()) <= 1;
    }
    if (shape == Shape::hyperboloid || shape == Shape::goursat || shape == Shape::cube || shape == Shape::rounded_box)
      inDomain = inDomain && p.cwiseAbs().maxCoeff() <= 1;
    for (const double error :
         {std::abs(s.dmin[i].norm() - 1), std::abs(s.dmax[i].norm() - 1),
          std::abs(s.dmin[i].dot(s.dmax[i])), std::abs(s.dmin[i].dot(n)),
          std::abs(s.dmax[i].dot(n)), (n.cross(s.dmin[i]) - s.dmax[i]).norm()})
      worstDirection = std::max(worstDirection, error);
    ordered = ordered && s.kmin[i] <= s.kmax[i];
    const double scale = 1 + std::abs(s.kmin[i]) + std::abs(s.kmax[i]);
    worstConsistency = std::max(
        {worstConsistency, std::abs(s.meanCurvature[i] - 0.5 * (s.kmin[i] + s.kmax[i])) / scale,
         std::abs(s.gaussCurvature[i] - s.kmin[i] * s.kmax[i]) / (scale * scale)});
  }
  CHECK(worstImplicit < 1e-12);
  CHECK(worstNormalLength < 1e-14);
  CHECK(worstNormalDirection < 1e-13);
  CHECK(worstDirection < 1e-13);
  CHECK(worstConsistency < 1e-15);
  CHECK(ordered);
  CHECK(outward);
  CHECK(inDomain);
}

TEST_CASE("ground truth matches each shape's closed forms", "[shapes]") {
  constexpr std::size_t count = 20000;
  // Relative tolerance for curvatures from independent closed forms: a few
  // dozen roundings on either side, so 1e-12 is ample.
  const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-12 * (1 + std::abs(b)); };

  SECTION("sphere R = 0.8: kmin = kmax = H = 1/R, K = 1/R^2") {
    const SampledShape s = pcflow::sampleShape(optionsFor(Shape::sphere, count));
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i)
      ok = ok && close(s.kmin[i], 1.25) && close(s.kmax[i], 1.25) &&
           close(s.meanCurvature[i], 1.25) && close(s.gaussCurvature[i], 1.5625);
    CHECK(ok);
  }

  SECTION("torus: 1/r along the tube, cos v / (R + r cos v) along the ring") {
    // p = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), outward normal:
    // the meridian circle has curvature 1/r, the parallel's normal curvature
    // is cos v / (R + r cos v) <= 1/r, so kmin is along the ring direction
    // (-sin u, cos u, 0) and kmax along the tube (-sin v cos u, -sin v sin u, cos v).
    const SampleOptions options = optionsFor(Shape::torus, count);
    const double R = options.majorRadius, r = options.minorRadius;
    const SampledShape s = pcflow::sampleShape(options);
    bool curvatures = true;
    double worstDirection = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const Vec3& p = s.positions[i];
      const double u = std::atan2(p.y(), p.x());
      const double v = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
      const double ring = std::cos(v) / (R + r * std::cos(v));
      curvatures = curvatures && close(s.kmin[i], ring) && close(s.kmax[i], 1 / r) &&
                   close(s.meanCurvature[i], 0.5 * (ring + 1 / r)) &&
                   close(s.gaussCurvature[i], ring / r);
      const Vec3 alongRing(-std::sin(u), std::cos(u), 0);
      const Vec3 alongTube(-std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v));
      // kmax - kmin >= 1/r - 1/(R + r) ≈ 2.1: the directions are well
      // conditioned, so the sine of the angle error is ~1e-16.
      worstDirection = std::max({worstDirection, s.dmin[i].cross(alongRing).norm(),
                                 s.dmax[i].cross(alongTube).norm()});
    }
    CHECK(curvatures);
    CHECK(worstDirection < 1e-12);
  }

  SECTION("ellipsoid: K = 1/(abc h^2)^2, H = (a^2 + b^2 + c^2 - |p|^2) / (2 (abc)^2 h^3)") {
    // Classical closed forms with h = sqrt(x^2/a^4 + y^2/b^4 + z^2/c^4);
    // H is written with pcflow's sign (outward normal, +1/R on a sphere).
    // At the pole (0, 0, c) they give K = c^2/(a^2 b^2), H = (c/a^2 + c/b^2)/2.
    const SampleOptions options = optionsFor(Shape::ellipsoid, count);
    const double a = options.semiAxes.x(), b = options.semiAxes.y(), c = options.semiAxes.z();
    const SampledShape s = pcflow::sampleShape(options);
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i) {
      const Vec3& p = s.positions[i];
      const double h = p.cwiseQuotient(options.semiAxes.cwiseProduct(options.semiAxes)).norm();
      const double abc2 = a * a * b * b * c * c;
      const double gauss = 1 / (abc2 * std::pow(h, 4));
      const double mean = (a * a + b * b + c * c - p.squaredNorm()) / (2 * abc2 * std::pow(h, 3));
      ok = ok && close(s.gaussCurvature[i], gauss) && close(s.meanCurvature[i], mean);
    }
    CHECK(ok);
  }

  SECTION("hyperboloid x^2 + y^2 - z^2 = a^2: K = -a^2 / |p|^4") {
    // The one-sheet hyperboloid x^2/a^2 + y^2/b^2 - z^2/c^2 = 1 has
    // K = -1 / (a^2 b^2 c^2 (x^2/a^4 + y^2/b^4 + z^2/c^4)^2); with a = b = c this is -a^2 / |p|^4.
    const SampleOptions options = optionsFor(Shape::hyperboloid, count);
    const double a2 = options.hyperboloidWaist * options.hyperboloidWaist;
    const SampledShape s = pcflow::sampleShape(options);
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i)
      ok = ok && close(s.gaussCurvature[i], -a2 / std::pow(s.positions[i].squaredNorm(), 2)) && s.kmin[i] < 0 &&
           s.kmax[i] > 0;
    CHECK(ok);
  }

  SECTION("plane: zero curvature, n = +z, (dmin, dmax) = (x, y)") {
    const SampledShape s = pcflow::sampleShape(optionsFor(Shape::plane, count));
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i)
      ok = ok && s.positions[i].z() == 0 && s.normal[i] == Vec3::UnitZ() &&
           s.dmin[i] == Vec3::UnitX() && s.dmax[i] == Vec3::UnitY() && s.kmin[i] == 0 &&
           s.kmax[i] == 0 && s.meanCurvature[i] == 0 && s.gaussCurvature[i] == 0;
    CHECK(ok);
  }

  SECTION("wave1 and sharp: the graph z = f(x) has k = -f'' / (1 + f'^2)^(3/2) and 0") {
    // A cylinder over the curve z = f(x): curvature 0 along y, and along
    // the curve's tangent (1, 0, f') the curve's curvature, with pcflow's
    // sign (the crest of wave1, bending away from n = +z, is positive).
    for (const Shape shape : {Shape::wave1, Shape::sharp}) {
      INFO("shape " << pcflow::shapeName(shape));
      const SampledShape s = pcflow::sampleShape(optionsFor(shape, count));
      bool ok = true;
      double worstDirection = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const Height h = heightOf(shape, s.positions[i].x(), s.positions[i].y());
        const double curve = -h.fxx / std::pow(1 + h.fx * h.fx, 1.5);
        ok = ok && close(s.kmin[i], std::min(curve, 0.0)) && close(s.kmax[i], std::max(curve, 0.0));
        // Direction error ~ rounding × |k| / gap: checked where the gap
        // exceeds 1e-3 (sine of the error <= ~1e-16 · 200 / 1e-3 = 2e-11).
        if (std::abs(curve) > 1e-3) {
          const Vec3 alongCurve = Vec3(1, 0, h.fx).normalized();
          const Vec3& curved = curve < 0 ? s.dmin[i] : s.dmax[i];
          const Vec3& flat = curve < 0 ? s.dmax[i] : s.dmin[i];
          worstDirection = std::max({worstDirection, curved.cross(alongCurve).norm(),
                                     flat.cross(Vec3::UnitY()).norm()});
        }
      }
      CHECK(ok);
      CHECK(worstDirection < 1e-9);
    }
  }

  SECTION("wave2: Monge-patch K and H (survey eq. 8, and eq. 9 corrected)") {
    // K = (f_xx f_yy - f_xy^2) / (1 + |∇f|^2)^2 (eq. 8). The mean curvature of
    // a graph is ((1 + f_y^2) f_xx - 2 f_x f_y f_xy + (1 + f_x^2) f_yy) / (2 (1 + |∇f|^2)^(3/2));
    // the survey's eq. (9) pairs (1 + h_u^2) with h_uu, which is wrong for
    // z = f(x) alone. pcflow's sign is the negative of eq. (9)'s.
    const SampledShape s = pcflow::sampleShape(optionsFor(Shape::wave2, count));
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i) {
      const Height h = heightOf(Shape::wave2, s.positions[i].x(), s.positions[i].y());
      const double w = 1 + h.fx * h.fx + h.fy * h.fy;
      const double gauss = (h.fxx * h.fyy - h.fxy * h.fxy) / (w * w);
      const double mean = -((1 + h.fy * h.fy) * h.fxx - 2 * h.fx * h.fy * h.fxy +
                            (1 + h.fx * h.fx) * h.fyy) /
                          (2 * std::pow(w, 1.5));
      ok = ok && close(s.gaussCurvature[i], gauss) && close(s.meanCurvature[i], mean);
    }
    CHECK(ok);
  }
}

namespace {

// Distance from p to the segment from a to b.
double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

// The 12 segments of the box [-h, h]^3's edges, shifted out by `offset`
// along the first (or second) side normal: with offset 0 the cube's edges;
// with offset ρ about the inner box of half side h the 24 lines where the
// rounded box's fillets meet its faces.
std::vector<std::pair<Vec3, Vec3>> edgeSegments(double h, double firstOffset, double secondOffset) {
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (int axis = 0; axis < 3; ++axis)
    for (const double s1 : {-1.0, 1.0})
      for (const double s2 : {-1.0, 1.0}) {
        Vec3 a = Vec3::Zero();
        a[(axis + 1) % 3] = s1 * (h + firstOffset);
        a[(axis + 2) % 3] = s2 * (h + secondOffset);
        Vec3 b = a;
        a[axis] = -h;
        b[axis] = h;
        segments.emplace_back(a, b);
      }
  return segments;
}

double nearestSegment(const Vec3& p, const std::vector<std::pair<Vec3, Vec3>>& segments) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : segments) nearest = std::min(nearest, segmentDistance(p, a, b));
  return nearest;
}

}  // namespace

TEST_CASE("cube and rounded box: exact normals, curvature and edge distance", "[shapes]") {
  constexpr std::size_t count = 20000;
  SECTION("cube: flat faces, edge distance = the nearest of the 12 edges") {
    const SampledShape s = pcflow::sampleShape(optionsFor(Shape::cube, count));
    REQUIRE(s.edgeDistance.size() == count);
    const auto edges = edgeSegments(1, 0, 0);
    double worstEdge = 0;
    bool flat = true;
    for (std::size_t i = 0; i < count; ++i) {
      flat = flat && s.kmin[i] == 0 && s.kmax[i] == 0 && s.normal[i] == cubeFaceNormal(s.positions[i]);
      worstEdge = std::max(worstEdge, std::abs(s.edgeDistance[i] - nearestSegment(s.positions[i], edges)));
    }
    CHECK(flat);
    CHECK(worstEdge < 1e-15);
  }

  SECTION("rounded box: faces 0, fillets 1/rho around the edge, corners umbilic 1/rho") {
    // Which part a sample is on: the number of coordinates beyond the inner
    // box's half side a (1 face, 2 fillet, 3 corner).
    const SampleOptions options = optionsFor(Shape::rounded_box, count);
    const double a = innerHalfSide(options), rho = options.roundingRadius;
    const SampledShape s = pcflow::sampleShape(options);
    REQUIRE(s.edgeDistance.size() == count);
    // Where a fillet meets a face: the inner box's edges pushed out by ρ
    // along one of the two side normals.
    auto borders = edgeSegments(a, rho, 0);
    const auto others = edgeSegments(a, 0, rho);
    borders.insert(borders.end(), others.begin(), others.end());
    const auto close = [](double x, double y) { return std::abs(x - y) <= 1e-12 * (1 + std::abs(y)); };
    std::array<std::size_t, 4> parts{};
    bool ok = true;
    double worstEdge = 0, worstDirection = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const Vec3& p = s.positions[i];
      int beyond = 0, alongAxis = 0;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(p[k]) > a)
          ++beyond;
        else
          alongAxis = k;
      }
      ++parts[beyond];
      if (beyond == 1) {
        ok = ok && s.kmin[i] == 0 && s.kmax[i] == 0;
        worstEdge = std::max(worstEdge, std::abs(s.edgeDistance[i] - nearestSegment(p, borders)));
      } else if (beyond == 2) {
        ok = ok && close(s.kmin[i], 0) && close(s.kmax[i], 1 / rho) && s.edgeDistance[i] == 0;
        worstDirection = std::max(worstDirection, s.dmin[i].cross(Vec3::Unit(alongAxis)).norm());
      } else {
        ok = ok && close(s.kmin[i], 1 / rho) && close(s.kmax[i], 1 / rho) && s.edgeDistance[i] == 0;
      }
    }
    CHECK(parts[0] == 0);
    CHECK(ok);
    CHECK(worstEdge < 1e-15);
    CHECK(worstDirection < 1e-12);
  }

  SECTION("the shapes without edges leave edgeDistance empty") {
    CHECK(pcflow::sampleShape(optionsFor(Shape::sphere, 10)).edgeDistance.empty());
    CHECK_FALSE(pcflow::hasEdges(Shape::goursat));
  }
}

TEST_CASE("samples are uniform by area", "[shapes]") {
  // Each check: the fraction of N = 10^5 samples in a region against the
  // region's exact share of the area, within 5 binomial standard errors
  // (SE <= 0.0016). Each region is chosen so that the obvious wrong sampler
  // (no area weighting) is off by more than 10 SE.

  SECTION("sphere: z > R/2 holds 1/4 of the area (Archimedes)") {
    // A cap of height R/2 has area 2πR · R/2, a quarter of 4πR^2 (a sampler
    // uniform in the polar angle would give 1/3).
    const SampleOptions options = optionsFor(Shape::sphere, kStatisticalCount);
    checkAreaFraction(pcflow::sampleShape(options), 0.25,
                      [&](const Vec3& p) { return p.z() > 0.5 * options.radius; });
  }

  SECTION("hyperboloid: the middle band |z| < z_max / 2 holds its share of sqrt(a^2 + 2 z^2)") {
    // Rings of radius sqrt(a^2 + z^2) have the area element
    // sqrt(a^2 + 2 z^2) dθ dz; with a = 0.5 the band holds 0.39 of the area
    // (a sampler uniform in z would give 1/2).
    const SampleOptions options = optionsFor(Shape::hyperboloid, kStatisticalCount);
    const double a2 = options.hyperboloidWaist * options.hyperboloidWaist, zMax = std::sqrt(1 - a2);
    const auto density = [&](double z) { return std::sqrt(a2 + 2 * z * z); };
    const double exact = simpson(density, 0, zMax / 2, 200) / simpson(density, 0, zMax, 400);
    checkAreaFraction(pcflow::sampleShape(options), exact,
                      [&](const Vec3& p) { return std::abs(p.z()) < zMax / 2; });
  }

  SECTION("goursat: the caps |z| > 1/2 hold their share of t^2 / (n . w) over the directions") {
    // Independent of the sampler's rejection: the area of each region is the
    // integral over unit directions w of t(w)^2 / (n . w), by a midpoint rule
    // on (z, azimuth) cells of equal solid angle, 1000 x 2000 of them (the
    // region's edge cuts O(2000) cells, an error ~1e-4 of the fraction,
    // far below the 5 SE = 0.008 allowed). Uniform directions would give a
    // fraction 0.07 lower.
    double capArea = 0, totalArea = 0, capDirections = 0;
    constexpr int zCells = 1000, azimuthCells = 2000;
    for (int i = 0; i < zCells; ++i)
      for (int j = 0; j < azimuthCells; ++j) {
        const double z = -1 + (i + 0.5) * 2.0 / zCells, azimuth = (j + 0.5) * 2 * kPi / azimuthCells;
        const double ring = std::sqrt(1 - z * z);
        const Vec3 w(ring * std::cos(azimuth), ring * std::sin(azimuth), z);
        const double s4 = w.array().pow(4).sum();
        const double t = std::sqrt((1 + std::sqrt(1 + 2 * s4)) / (2 * s4));  // G(t w) = 0
        const Vec3 p = t * w / kGoursatScale;
        const double area = t * t / goursatGradient(p).normalized().dot(w);
        totalArea += area;
        if (std::abs(p.z()) > 0.5) {
          capArea += area;
          capDirections += 1;
        }
      }
    INFO("uniform directions would give " << capDirections / (zCells * azimuthCells));
    checkAreaFraction(pcflow::sampleShape(optionsFor(Shape::goursat, kStatisticalCount)), capArea / totalArea,
                      [](const Vec3& p) { return std::abs(p.z()) > 0.5; });
  }

  SECTION("torus: the outer half cos v > 0 holds 1/2 + r/(πR)") {
    // Area element r (R + r cos v) du dv: the outer half has
    // 2πr ∫_{-π/2}^{π/2} (R + r cos v) dv = 2πr (πR + 2r) of 4π^2 R r, i.e.
    // (πR + 2r) / (2πR) = 0.6114 for R = 1, r = 0.35 (uniform v would give 1/2).
    const SampleOptions options = optionsFor(Shape::torus, kStatisticalCount);
    const double R = options.majorRadius, r = options.minorRadius;
    checkAreaFraction(pcflow::sampleShape(options), 0.5 + r / (kPi * R),
                      [&](const Vec3& p) { return std::hypot(p.x(), p.y()) > R; });
  }

  SECTION("ellipsoid: the polar caps |z| > 0.8c and |x| > 0.8a") {
    // Exact area fractions by numerical integration of |p_θ × p_φ| over the
    // parametrisation p = (a sinθ cosφ, b sinθ sinφ, c cosθ) (independent of
    // the sampler's Nanson stretch): trapezoid rule in φ (periodic, analytic:
    // spectrally accurate) and Simpson in θ. The caps hold 0.2 of the unit
    // sphere, so an unweighted sampler would be off by tens of SE.
    const SampleOptions options = optionsFor(Shape::ellipsoid, kStatisticalCount);
    const SampledShape s = pcflow::sampleShape(options);
    const Vec3 axes = options.semiAxes;
    const auto capFraction = [](const Vec3& semi) {
      // Area with cos θ > 0.8 about the axis semi.z(), both caps, as a fraction.
      const auto ring = [&](double theta) {
        const int steps = 256;
        double sum = 0;
        for (int k = 0; k < steps; ++k) {
          const double phi = 2 * kPi * k / steps;
          const Vec3 dTheta(semi.x() * std::cos(theta) * std::cos(phi),
                            semi.y() * std::cos(theta) * std::sin(phi), -semi.z() * std::sin(theta));
          const Vec3 dPhi(-semi.x() * std::sin(theta) * std::sin(phi),
                          semi.y() * std::sin(theta) * std::cos(phi), 0);
          sum += dTheta.cross(dPhi).norm();
        }
        return sum * 2 * kPi / steps;
      };
      return 2 * simpson(ring, 0, std::acos(0.8), 2000) / simpson(ring, 0, kPi, 4000);
    };
    const double zCap = capFraction(axes);
    INFO("|z| > 0.8c: exact fraction " << zCap);
    checkAreaFraction(s, zCap, [&](const Vec3& p) { return std::abs(p.z()) > 0.8 * axes.z(); });
    // The same integral with the roles of x and z exchanged.
    const double xCap = capFraction(Vec3(axes.z(), axes.y(), axes.x()));
    INFO("|x| > 0.8a: exact fraction " << xCap);
    checkAreaFraction(s, xCap, [&](const Vec3& p) { return std::abs(p.x()) > 0.8 * axes.x(); });
  }

  SECTION("cube: points within d of an edge hold 1 - (1 - d/h)^2 of each face") {
    // The face [-h, h]^2 minus the square [-(h - d), h - d]^2: 0.4375 for
    // d = h/4 (the share of the face's area; a sampler biased to the centre
    // of the faces would be far off).
    checkAreaFraction(pcflow::sampleShape(optionsFor(Shape::cube, kStatisticalCount)), 0.4375,
                      [](const Vec3& p) {
                        int axis = 0;
                        for (int k = 1; k < 3; ++k)
                          if (std::abs(p[k]) > std::abs(p[axis])) axis = k;
                        return std::min(1 - std::abs(p[(axis + 1) % 3]), 1 - std::abs(p[(axis + 2) % 3])) < 0.25;
                      });
  }

  SECTION("rounded box: faces, fillets and corners hold 24a^2, 12 pi a rho and 4 pi rho^2") {
    const SampleOptions options = optionsFor(Shape::rounded_box, kStatisticalCount);
    const double a = innerHalfSide(options), rho = options.roundingRadius;
    const double faces = 24 * a * a, fillets = 12 * kPi * a * rho, corners = 4 * kPi * rho * rho;
    const double total = faces + fillets + corners;
    const SampledShape s = pcflow::sampleShape(options);
    const auto beyond = [a](const Vec3& p) { return (p.cwiseAbs().array() > a).count(); };
    checkAreaFraction(s, faces / total, [&](const Vec3& p) { return beyond(p) == 1; });
    checkAreaFraction(s, corners / total, [&](const Vec3& p) { return beyond(p) == 3; });
    // Uniform on the fillets by arc length: the angle around the edge,
    // measured from the first side axis, is below 30° on a third of them
    // (a sampler uniform along the chord would give 0.37).
    checkAreaFraction(s, fillets / (3 * total), [&](const Vec3& p) {
      if (beyond(p) != 2) return false;
      int first = -1, second = -1;
      for (int k = 0; k < 3; ++k)
        if (std::abs(p[k]) > a) (first < 0 ? first : second) = k;
      return std::atan2(std::abs(p[second]) - a, std::abs(p[first]) - a) < kPi / 6;
    });
  }

  SECTION("plane: x < 1/2 holds 3/4") {
    checkAreaFraction(pcflow::sampleShape(optionsFor(Shape::plane, kStatisticalCount)), 0.75,
                      [](const Vec3& p) { return p.x() < 0.5; });
  }

  SECTION("wave1 and sharp: arc-length fractions of a strip") {
    // Area over the strip x in [x0, x1] (times the y-width 2) is
    // 2 ∫ sqrt(1 + f'(x)^2) dx: Simpson with 20000 intervals. wave1's strip
    // |x| < 0.1 sits on the flat crest (fraction 0.085 vs 0.1 unweighted);
    // sharp's |x| < 0.2 holds its steep troughs (0.475 vs 0.2).
    for (const auto& [shape, halfStrip] : {std::pair{Shape::wave1, 0.1}, std::pair{Shape::sharp, 0.2}}) {
      INFO("shape " << pcflow::shapeName(shape));
      const auto stretch = [shape = shape](double x) {
        const double slope = heightOf(shape, x, 0).fx;
        return std::sqrt(1 + slope * slope);
      };
      const double exact =
          simpson(stretch, -halfStrip, halfStrip, 20000) / simpson(stretch, -1, 1, 20000);
      INFO("exact fraction " << exact);
      checkAreaFraction(pcflow::sampleShape(optionsFor(shape, kStatisticalCount)), exact,
                        [halfStrip = halfStrip](const Vec3& p) { return std::abs(p.x()) < halfStrip; });
    }
  }

  SECTION("wave2: the steep half of the checkerboard") {
    // |∇f|^2 = sin²5x cos²5y + cos²5x sin²5y is large where one of x, y has
    // |sin 5t| > |cos 5t| and the other not: a union of rectangles cut at
    // 5t = π/4 + kπ/2, about half of the square but more than half of the
    // area (0.498 unweighted vs 0.534). Its area, ∫∫ sqrt(1 + |∇f|^2), by a
    // 2D Simpson rule on each rectangle (smooth there: error ~1e-10).
    const auto sinDominant = [](double t) { return std::abs(std::sin(5 * t)) > std::abs(std::cos(5 * t)); };
    std::vector<double> cuts = {-1};
    for (int k = -4; k <= 3; ++k) {
      const double cut = (kPi / 4 + k * kPi / 2) / 5;
      if (cut > -1 && cut < 1) cuts.push_back(cut);
    }
    cuts.push_back(1);
    const auto stretch = [](double x, double y) {
      const Height h = heightOf(Shape::wave2, x, y);
      return std::sqrt(1 + h.fx * h.fx + h.fy * h.fy);
    };
    double steepArea = 0, totalArea = 0, steepSquare = 0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
      for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
        const double cell = simpson(
            [&](double x) { return simpson([&](double y) { return stretch(x, y); }, cuts[j], cuts[j + 1], 40); },
            cuts[i], cuts[i + 1], 40);
        totalArea += cell;
        if (sinDominant(0.5 * (cuts[i] + cuts[i + 1])) != sinDominant(0.5 * (cuts[j] + cuts[j + 1])))
        {
          steepArea += cell;
          steepSquare += (cuts[i + 1] - cuts[i]) * (cuts[j + 1] - cuts[j]);
        }
      }
    const double exact = steepArea / totalArea;
    INFO("exact fraction " << exact << ", unweighted " << steepSquare / 4);
    checkAreaFraction(pcflow::sampleShape(optionsFor(Shape::wave2, kStatisticalCount)), exact,
                      [&](const Vec3& p) { return sinDominant(p.x()) != sinDominant(p.y()); });
  }
}

TEST_CASE("sampling is deterministic: thread counts, seeds, counts", "[shapes]") {
  const Shape shape = GENERATE(values(kAllShapes));
  INFO("shape " << pcflow::shapeName(shape));
  // 5000 samples are ~10 chunks of parallelFor's grain of 512, so two
  // threads really split the work.
  const SampleOptions options = optionsFor(shape, 5000, 7);
  SampledShape oneThread, twoThreads;
  tbb::task_arena(1).execute([&] { oneThread = pcflow::sampleShape(options); });
  tbb::task_arena(2).execute([&] { twoThreads = pcflow::sampleShape(options); });
  CHECK(sameBits(oneThread, twoThreads));
  CHECK(sameBits(oneThread, pcflow::sampleShape(options)));

  // Sample i depends on (seed, i) only: a shorter run is a prefix.
  SampleOptions fewer = options;
  fewer.count = 100;
  const SampledShape prefix = pcflow::sampleShape(fewer);
  CHECK(std::equal(prefix.positions.begin(), prefix.positions.end(), oneThread.positions.begin()));

  // Another seed: no sample in common (coinciding doubles would need a
  // coincidence of 53-bit uniforms).
  SampleOptions reseeded = options;
  reseeded.seed = 8;
  const SampledShape other = pcflow::sampleShape(reseeded);
  std::size_t equalPositions = 0;
  for (std::size_t i = 0; i < options.count; ++i)
    if (other.positions[i] == oneThread.positions[i]) ++equalPositions;
  CHECK(equalPositions == 0);
}

TEST_CASE("sampleShape reports progress for every sample", "[shapes]") {
  std::atomic<std::size_t> done{0};
  pcflow::sampleShape(optionsFor(Shape::torus, 3000), [&](std::size_t items) { done += items; });
  CHECK(done == 3000);
  CHECK(pcflow::sampleShape(optionsFor(Shape::torus, 0)).positions.empty());
}

TEST_CASE("shape names round-trip and unknown names list the valid ones", "[shapes]") {
  REQUIRE(pcflow::shapeNames().size() == 13);
  for (const std::string_view name : pcflow::shapeNames())
    CHECK(pcflow::shapeName(pcflow::parseShape(name)) == name);
  CHECK(pcflow::parseShape("wave2") == Shape::wave2);
  CHECK(pcflow::shapeName(Shape::sharp) == "sharp");
  CHECK(pcflow::parseShape("rounded_box") == Shape::rounded_box);
  CHECK_THROWS_WITH(pcflow::parseShape("box"),
                    "unknown shape \"box\"; valid shapes: sphere, torus, ellipsoid, plane, wave1, "
                    "wave2, sharp, paraboloid, saddle, hyperboloid, goursat, cube, rounded_box");
  CHECK_THROWS_AS(pcflow::parseShape("Sphere"), std::invalid_argument);
}

TEST_CASE("out-of-range shape parameters are rejected", "[shapes]") {
  const auto rejects = [](SampleOptions options) {
    CHECK_THROWS_AS(pcflow::sampleShape(options), std::invalid_argument);
  };
  rejects({.shape = Shape::sphere, .radius = 0});
  rejects({.shape = Shape::sphere, .radius = -1});
  rejects({.shape = Shape::torus, .majorRadius = 0.3, .minorRadius = 0.35});
  rejects({.shape = Shape::torus, .majorRadius = 1, .minorRadius = 0});
  rejects({.shape = Shape::ellipsoid, .semiAxes = Vec3(1, -0.6, 0.4)});
  rejects({.shape = Shape::wave1, .halfWidth = 0});
  rejects({.shape = Shape::sharp, .sharpWidth = 0});
  rejects({.shape = Shape::wave2, .waveAmplitude = std::nan("")});
  rejects({.shape = Shape::hyperboloid, .hyperboloidWaist = 1});
  rejects({.shape = Shape::hyperboloid, .hyperboloidWaist = 0});
  rejects({.shape = Shape::cube, .boxSide = 0});
  rejects({.shape = Shape::rounded_box, .roundingRadius = 0});
  rejects({.shape = Shape::rounded_box, .boxSide = 2, .roundingRadius = 1});
  // Parameters of other shapes are not looked at.
  CHECK_NOTHROW(pcflow::sampleShape({.shape = Shape::sphere, .count = 10, .minorRadius = 5}));
  CHECK_THROWS_WITH(pcflow::sampleShape({.shape = Shape::torus, .majorRadius = 0.3}),
                    Catch::Contains("minorRadius < majorRadius"));
}

TEST_CASE("torusGridMesh is a closed, outward torus on the analytic surface", "[shapes]") {
  const double R = 1, r = 0.35;
  const GridMesh mesh = torusGridMesh(30, 12, R, r);
  REQUIRE(mesh.positions.size() == 360);
  REQUIRE(mesh.faces.size() == 720);
  // every vertex on (sqrt(x^2 + y^2) - R)^2 + z^2 = r^2
  for (const Vec3& p : mesh.positions) CHECK(std::hypot(std::hypot(p.x(), p.y()) - R, p.z()) == Approx(r));
  // closed: every undirected edge has two faces, once in each direction
  std::map<std::pair<Index, Index>, int> directed;
  for (const auto& f : mesh.faces)
    for (int e = 0; e < 3; ++e) ++directed[{f[e], f[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    CHECK(count == 1);
    CHECK(directed.count({edge.second, edge.first}) == 1);
  }
  CHECK(mesh.positions.size() - directed.size() / 2 + mesh.faces.size() == 0);  // Euler characteristic of a torus
  // outward: each face's normal points away from the tube's centre line
  for (const auto& f : mesh.faces) {
    const Vec3 a = mesh.positions[f[0]], b = mesh.positions[f[1]], c = mesh.positions[f[2]];
    const Vec3 centroid = (a + b + c) / 3;
    const Vec3 axisPoint = R * Vec3(centroid.x(), centroid.y(), 0).normalized();
    CHECK((b - a).cross(c - a).dot(centroid - axisPoint) > 0);
  }
  CHECK_THROWS_AS(torusGridMesh(2, 12), std::invalid_argument);
}
