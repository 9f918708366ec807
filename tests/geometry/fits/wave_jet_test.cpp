// WaveJets (survey eq. 39-43) alone: the wavejet least-squares fit is the
// height field fit (checked against an independent complex fit in long
// double), the readout is exact in an aligned frame, H and K stay exact in a
// tilted one while kmin and kmax take the derived Ostrowski bias.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>
#include <utility>
#include <vector>

#include "pcflow/geometry/fits/height_field_fit.hpp"
#include "pcflow/geometry/fits/wave_jet.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/random.hpp"

using namespace pcflow;

namespace {

constexpr double pi = 3.141592653589793;

using Complex = std::complex<long double>;

// Random points of the disk of radius r around (x0, y0), lifted to z = f(x, y).
template <class F>
std::vector<Vec3> diskSamples(F f, double x0, double y0, double r, int n, std::uint64_t seed) {
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    Random rng(seed, static_cast<std::uint64_t>(i));
    const double rho = r * std::sqrt(rng.uniform()), phi = rng.uniform(0, 2 * pi);
    const double x = x0 + rho * std::cos(phi), y = y0 + rho * std::sin(phi);
    points.emplace_back(x, y, f(x, y));
  }
  return points;
}

TangentFrame frameOf(const Vec3& normal) {
  const auto [t1, t2] = tangentBasis(normal);
  return {t1, t2, normal};
}

// The quartic kernel (1 - t^2)^2 on t = |p - query| / radius.
double quartic(const Vec3& p, const Vec3& query, double radius) {
  const double t2 = (p - query).squaredNorm() / (radius * radius);
  return t2 < 1 ? (1 - t2) * (1 - t2) : 0;
}

FitStatus fitAll(HeightFieldFit& fit, const Vec3& query, const TangentFrame& frame, const std::vector<Vec3>& points,
                 int degree, double radius) {
  fit.init(query, frame, {.degree = degree, .scale = radius});
  for (const Vec3& p : points) fit.add(p, quartic(p, query, radius));
  return fit.finalize();
}

// The weighted least-squares fit of sum phi_{k,n} rho^k e^{i n theta}
// (k <= order, |n| <= k, n = k mod 2) to the heights over `frame`, solved
// as an overdetermined complex system by Householder QR in long double,
// with coordinates divided by `radius`. Returns phi_{k,n} in the frame's
// units, indexed [k][n + k] for k <= 2.
std::array<std::array<Complex, 5>, 3> directWaveJetFit(const Vec3& query, const TangentFrame& frame,
                                                       const std::vector<Vec3>& points, int order, double radius) {
  const int columns = (order + 1) * (order + 2) / 2;
  Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic> basis(static_cast<Eigen::Index>(points.size()), columns);
  Eigen::Matrix<Complex, Eigen::Dynamic, 1> heights(static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Matrix<long double, 3, 1> q = ((points[i] - query) / radius).cast<long double>();
    const long double u = q.dot(frame.tangent.cast<long double>()), v = q.dot(frame.bitangent.cast<long double>());
    const long double rho = std::hypot(u, v), theta = std::atan2(v, u);
    const long double root = std::sqrt(static_cast<long double>(quartic(points[i], query, radius)));
    const auto row = static_cast<Eigen::Index>(i);
    Eigen::Index column = 0;
    for (int k = 0; k <= order; ++k)
      for (int n = -k; n <= k; n += 2)
        basis(row, column++) = root * std::pow(rho, static_cast<long double>(k)) * std::polar(1.0L, n * theta);
    heights(row) = root * q.dot(frame.normal.cast<long double>());
  }
  const Eigen::Matrix<Complex, Eigen::Dynamic, 1> phi = basis.colPivHouseholderQr().solve(heights);
  std::array<std::array<Complex, 5>, 3> result{};
  Eigen::Index column = 0;
  for (int k = 0; k <= 2; ++k)
    for (int n = -k; n <= k; n += 2)
      result[static_cast<std::size_t>(k)][static_cast<std::size_t>(n + k)] =
          phi(column++) * std::pow(static_cast<long double>(radius), static_cast<long double>(1 - k));
  return result;
}

// An aligned quadric patch h = (k1 u'^2 + k2 v'^2) / 2, its principal axis e1
// at `angle` from tangentBasis(normal).first, through `origin`.
struct Patch {
  Vec3 origin = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double angle = 0;
  double k1 = 0, k2 = 0;

  Vec3 e1() const {
    const auto [t1, t2] = tangentBasis(normal);
    return std::cos(angle) * t1 + std::sin(angle) * t2;
  }
  Vec3 at(double u, double v) const {
    return origin + u * e1() + v * normal.cross(e1()) + 0.5 * (k1 * u * u + k2 * v * v) * normal;
  }
};

double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))); }

}  // namespace

TEST_CASE("wave jets: the order-d wavejet least-squares fit is the degree-d height field fit", "[fits][wave_jet]") {
  // Noisy samples (sigma = 2e-3) of a non-polynomial surface, in a frame
  // tilted 0.18 rad off z, quartic weights: no fit is exact, so both fits
  // must find the same least-squares function. The direct fit solves the
  // complex system in long double (rounding 1e-19, its conjugate symmetry
  // holds to 1e-18); HeightFieldFit solves the real normal equations in
  // double, whose conditioning in coordinates over the radius (the squared
  // one of the basis, up to 1e4 at degree 4) times 1e-16 bounds the
  // difference: measured 8e-15 of each order's size at degree 2, 5e-12 at
  // degree 4; tolerance 1e-10.
  auto f = [](double x, double y) { return 0.4 * std::sin(3 * x) * std::cos(2 * y) + 0.3 * x * y * y; };
  std::vector<Vec3> points = diskSamples(f, 0.1, -0.05, 0.15, 300, 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    Random rng(2, i);
    points[i] += 2e-3 * Vec3(rng.normal(), rng.normal(), rng.normal());
  }
  const Vec3 query = points[0];
  const TangentFrame frame = frameOf(Vec3(0.15, -0.1, 1).normalized());
  const double radius = 0.35;
  for (int order : {2, 3, 4}) {
    INFO("order " << order);
    HeightFieldFit fit;
    REQUIRE(fitAll(fit, query, frame, points, order, radius) == FitStatus::stable);
    const WaveJetCoefficients phi = waveJetCoefficients(fit.height(), fit.gradient(), fit.hessian());
    const auto direct = directWaveJetFit(query, frame, points, order, radius);
    // the direct fit finds phi_{k,-n} = conj(phi_{k,n}) by itself: h is real
    for (std::size_t k = 0; k <= 2; ++k)
      for (std::size_t j = 0; j <= k; ++j)
        CHECK(std::abs(direct[k][j] - std::conj(direct[k][2 * k - j])) < 1e-15L * (1 + std::abs(direct[k][k])));
    const std::array<std::pair<std::complex<double>, Complex>, 6> pairs = {{{phi.phi00, direct[0][0]},
                                                                            {phi.phi1m1, direct[1][0]},
                                                                            {phi.phi11, direct[1][2]},
                                                                            {phi.phi2m2, direct[2][0]},
                                                                            {phi.phi20, direct[2][2]},
                                                                            {phi.phi22, direct[2][4]}}};
    const std::array<double, 3> orderSize = {radius, 1, 1 / radius};  // the size of phi_k, length^(1 - k)
    for (std::size_t j = 0; j < pairs.size(); ++j) {
      const double size = orderSize[j == 0 ? 0 : j < 3 ? 1 : 2];
      const auto difference = std::abs(Complex(pairs[j].first) - pairs[j].second);
      CHECK(static_cast<double>(difference) < 1e-10 * size);
    }
  }
}

TEST_CASE("wave jets: exact H, K, kmin, kmax and directions on a quadric patch in its tangent frame",
          "[fits][wave_jet]") {
  // h = (k1 u'^2 + k2 v'^2) / 2 with (u', v') turned by 0.6 rad from the
  // frame's axes: phi22 = (k1 - k2) e^{-1.2 i} / 8 is complex, so eq. 42-43
  // as printed (h_uu, h_vv) would not be principal, while 2 phi20 ± 4 |phi22|
  // = k1, k2 are. Every fit of degree >= 2 is exact on the patch (to the
  // normal equations' rounding, 1e-12 at degree 4): 1e-9.
  const Vec3 normal = Vec3(0.3, -0.5, 0.8).normalized();
  for (const auto& [k1, k2] : {std::pair{2.0, 0.5}, std::pair{3.0, -1.0}}) {
    const Patch patch{.origin = Vec3(0.2, -0.1, 0.4), .normal = normal, .angle = 0.6, .k1 = k1, .k2 = k2};
    std::vector<Vec3> points;
    for (const Vec3& q : diskSamples([](double, double) { return 0.0; }, 0, 0, 0.1, 80, 3))
      points.push_back(patch.at(q.x(), q.y()));
    for (int degree : {2, 3, 4}) {
      INFO("k1 = " << k1 << ", k2 = " << k2 << ", degree " << degree);
      HeightFieldFit fit;
      REQUIRE(fitAll(fit, patch.origin, frameOf(normal), points, degree, 0.15) == FitStatus::stable);
      const WaveJetCoefficients phi = waveJetCoefficients(fit.height(), fit.gradient(), fit.hessian());
      CHECK(phi.phi20.real() == Approx((k1 + k2) / 4).margin(1e-9));
      CHECK(std::abs(phi.phi22) == Approx(std::abs(k1 - k2) / 8).margin(1e-9));
      CHECK(std::abs(phi.phi11) < 1e-9);
      const SurfaceDifferential d = waveJetDifferential(fit.frame(), phi);
      // pcflow signs: the patch bends towards the normal, -k1 along e1
      CHECK(d.kmin == Approx(std::min(-k1, -k2)).margin(1e-9));
      CHECK(d.kmax == Approx(std::max(-k1, -k2)).margin(1e-9));
      CHECK(d.meanCurvature == Approx(-(k1 + k2) / 2).margin(1e-9));
      CHECK(d.gaussCurvature == Approx(k1 * k2).margin(1e-9));
      CHECK(angleBetween(-k1 < -k2 ? d.dmin : d.dmax, patch.e1()) < 1e-9);
      CHECK((d.dmax - normal.cross(d.dmin)).norm() < 1e-15);
      CHECK(d.normal == normal);
    }
  }
}

TEST_CASE("wave jets: in a tilted frame H and K stay exact, kmin and kmax take the Ostrowski bias",
          "[fits][wave_jet]") {
  // z = (x^2 + 3 y^2) / 2 + x y / 4 at (0.3, -0.2), in the world frame: the
  // slope there is g = (0.25, -0.525), |g|^2 = 0.338, and the degree-2 fit
  // is exact. Eq. 40-41 include the slope: H and K are the implicit ground
  // truth's (1e-9). Eq. 42-43 give the eigenvalues of -Hess h = -[[1, 1/4],
  // [1/4, 3]] (1e-9); the surface's own are those times factors in
  // [(1 + |g|^2)^-3/2, (1 + |g|^2)^-1/2] = [0.646, 0.865] (Ostrowski: the
  // shape operator is congruent to -Hess h through (I + g g^T)^-1/2, whose
  // squared singular values lie in [1 / (1 + |g|^2), 1], and carries
  // 1 / sqrt(1 + |g|^2)); measured 0.716 and 0.780. H = -1.46 is then not
  // (kmin + kmax) / 2 = -2, and the directions, in the frame's plane, are
  // 25 and 19 degrees off the surface's.
  auto f = [](double x, double y) { return 0.5 * (x * x + 3 * y * y) + 0.25 * x * y; };
  const double x0 = 0.3, y0 = -0.2;
  const Vec3 query(x0, y0, f(x0, y0));
  const Eigen::Vector2d slope(x0 + 0.25 * y0, 3 * y0 + 0.25 * x0);
  Mat3 hessian = Mat3::Zero();
  hessian << -1, -0.25, 0, -0.25, -3, 0, 0, 0, 0;
  const SurfaceDifferential truth = implicitSurfaceDifferential(Vec3(-slope.x(), -slope.y(), 1), hessian);

  HeightFieldFit fit;
  REQUIRE(fitAll(fit, query, TangentFrame{}, diskSamples(f, x0, y0, 0.1, 60, 4), 2, 0.15) == FitStatus::stable);
  const WaveJetCoefficients phi = waveJetCoefficients(fit.height(), fit.gradient(), fit.hessian());
  const SurfaceDifferential d = waveJetDifferential(fit.frame(), phi);
  CHECK(d.meanCurvature == Approx(truth.meanCurvature).margin(1e-9));
  CHECK(d.gaussCurvature == Approx(truth.gaussCurvature).margin(1e-9));

  const Eigen::Vector2d frameCurvatures =
      -Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>((Eigen::Matrix2d() << 1, 0.25, 0.25, 3).finished())
           .eigenvalues()
           .reverse();
  CHECK(d.kmin == Approx(frameCurvatures[0]).margin(1e-9));
  CHECK(d.kmax == Approx(frameCurvatures[1]).margin(1e-9));
  const double metric = 1 + slope.squaredNorm();
  for (const auto& [estimate, exact] : {std::pair{d.kmin, truth.kmin}, std::pair{d.kmax, truth.kmax}}) {
    const double ratio = exact / estimate;
    CHECK(ratio >= std::pow(metric, -1.5));
    CHECK(ratio <= std::pow(metric, -0.5));
  }
  CHECK(d.meanCurvature != Approx((d.kmin + d.kmax) / 2).margin(0.1));

  // The survey's printed eq. 41 misses exactly (3a gu^2 - a gv^2 + 4 b gu gv
  // - c gu^2 + 3 c gv^2) / (2 (1 + |g|^2)^3/2), h = a u^2 + b u v + c v^2 + ...,
  // from expanding both in the phi's; here that is 0.31 of H = -1.46.
  const std::complex<double> printed = 2.0 * phi.phi20 * (1.0 + 4.0 * phi.phi1m1 * phi.phi11) +
                                       4.0 * phi.phi2m2 * phi.phi11 * phi.phi11 +
                                       4.0 * phi.phi22 * phi.phi1m1 * phi.phi1m1;
  const double a = 0.5, b = 0.25, c = 1.5, gu = slope.x(), gv = slope.y();
  const double missing =
      (3 * a * gu * gu - a * gv * gv + 4 * b * gu * gv - c * gu * gu + 3 * c * gv * gv) / (2 * std::pow(metric, 1.5));
  CHECK(-printed.real() / std::pow(metric, 1.5) == Approx(truth.meanCurvature - missing).margin(1e-9));
}

TEST_CASE("wave jets: a plane has zero curvature, a sphere cap converges to 1 / R", "[fits][wave_jet]") {
  // The plane: every phi of order 2 is rounding, so are the curvatures
  // (1e-12), and the umbilic readout gives the frame's axes as directions.
  // The cap z = sqrt(R^2 - rho^2) over r = 0.1 in its tangent frame: the
  // first term a degree-4 fit misses is sextic, O(r^4 / R^5) = 1e-4.
  auto plane = [](double x, double y) { return 0.2 * x - 0.1 * y; };
  HeightFieldFit fit;
  REQUIRE(fitAll(fit, Vec3::Zero(), TangentFrame{}, diskSamples(plane, 0, 0, 0.1, 40, 5), 2, 0.15) ==
          FitStatus::stable);
  SurfaceDifferential d =
      waveJetDifferential(fit.frame(), waveJetCoefficients(fit.height(), fit.gradient(), fit.hessian()));
  CHECK(std::abs(d.kmin) < 1e-12);
  CHECK(std::abs(d.kmax) < 1e-12);
  CHECK(std::abs(d.meanCurvature) < 1e-12);
  CHECK(std::abs(d.gaussCurvature) < 1e-12);

  auto cap = [](double x, double y) { return std::sqrt(1 - x * x - y * y); };
  REQUIRE(fitAll(fit, Vec3(0, 0, 1), TangentFrame{}, diskSamples(cap, 0, 0, 0.1, 200, 6), 4, 0.15) ==
          FitStatus::stable);
  d = waveJetDifferential(fit.frame(), waveJetCoefficients(fit.height(), fit.gradient(), fit.hessian()));
  CHECK(d.meanCurvature == Approx(1).margin(1e-4));
  CHECK(d.gaussCurvature == Approx(1).margin(2e-4));
  CHECK(d.kmin == Approx(1).margin(1e-4));
  CHECK(d.kmax == Approx(1).margin(1e-4));
}
