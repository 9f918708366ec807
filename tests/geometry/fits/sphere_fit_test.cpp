// SphereFit (Pratt) and OrientedSphereFit (APSS) alone: a sphere is fitted
// exactly (H = 1/R to 1e-9, survey eq. 46), far from the origin too; a plane
// gives H = 0; signs follow the normals; degenerate inputs are undefined.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "pcflow/geometry/fits/sphere_fit.hpp"
#include "pcflow/geometry/random.hpp"

using namespace pcflow;

namespace {

constexpr double kPi = 3.141592653589793;

struct Patch {
  std::vector<Vec3> points, normals;  // outward normals
  Vec3 query, queryNormal;
};

// n points of the sphere (centre, R) within the cap of angular radius
// `angle` around the direction `axis`, the query at the cap's centre.
Patch spherePatch(const Vec3& centre, double radius, const Vec3& axis, double angle, int n, std::uint64_t seed) {
  Patch patch;
  const Vec3 a = axis.normalized();
  const auto [t1, t2] = tangentBasis(a);
  patch.query = centre + radius * a;
  patch.queryNormal = a;
  for (int i = 0; i < n; ++i) {
    Random rng(seed, static_cast<std::uint64_t>(i));
    const double cosTheta = rng.uniform(std::cos(angle), 1), phi = rng.uniform(0, 2 * kPi);
    const double sinTheta = std::sqrt(1 - cosTheta * cosTheta);
    const Vec3 d = cosTheta * a + sinTheta * (std::cos(phi) * t1 + std::sin(phi) * t2);
    patch.points.push_back(centre + radius * d);
    patch.normals.push_back(d);
  }
  return patch;
}

}  // namespace

TEST_CASE("sphere fits find H = 1/R and the outward normal of a sphere, near and far from the origin", "[fits][sphere]") {
  const double radius = 0.5;
  for (const Vec3& centre : {Vec3(0, 0, 0), Vec3(1e6, -2e6, 5e5)}) {
    INFO("centre " << centre.transpose());
    const Patch patch = spherePatch(centre, radius, Vec3(1, 2, -0.5), 0.4, 50, 1);
    SphereFit pratt;
    pratt.init(patch.query, 0.2);
    for (const Vec3& p : patch.points) pratt.add(p, 1.0);
    REQUIRE(pratt.finalize() == FitStatus::stable);
    OrientedSphereFit apss;
    apss.init(patch.query, 0.2);
    for (std::size_t i = 0; i < patch.points.size(); ++i) apss.add(patch.points[i], patch.normals[i], 1.0);
    REQUIRE(apss.finalize() == FitStatus::stable);
    // 10^6 offsets cost the inputs' last 1e-10 relative digits: 1e-4 absolute
    // in 1e6 coordinates is (1e-16 * 1e6) / 0.2 scaled, so the far case gets
    // 1e-6 (the bound), the near one 1e-9.
    const double tolerance = centre.norm() > 0 ? 1e-6 : 1e-9;
    for (const SurfaceDifferential& d : {pratt.differential(), apss.differential()}) {
      CHECK(d.meanCurvature == Approx(1 / radius).margin(tolerance / radius));
      CHECK(d.kmin == Approx(d.kmax));
      CHECK(d.gaussCurvature == Approx(1 / (radius * radius)).margin(tolerance));
      CHECK(d.normal.dot(patch.queryNormal) == Approx(1).margin(tolerance));
    }
  }
}

TEST_CASE("sphere fits: the oriented fit follows its normals, the Pratt fit orientToward", "[fits][sphere]") {
  const Patch patch = spherePatch(Vec3(0.1, 0.2, 0.3), 1.0, Vec3(0, 0, 1), 0.3, 40, 2);
  OrientedSphereFit inward;
  inward.init(patch.query, 0.3);
  for (std::size_t i = 0; i < patch.points.size(); ++i) inward.add(patch.points[i], -patch.normals[i], 1.0);
  REQUIRE(inward.finalize() == FitStatus::stable);
  CHECK(inward.differential().meanCurvature == Approx(-1).margin(1e-9));
  CHECK(inward.differential().normal.z() == Approx(-1).margin(1e-9));

  SphereFit pratt;
  pratt.init(patch.query, 0.3);
  for (const Vec3& p : patch.points) pratt.add(p, 1.0);
  REQUIRE(pratt.finalize() == FitStatus::stable);
  CHECK(pratt.differential().meanCurvature == Approx(1).margin(1e-9));  // u_q >= 0 by default
  pratt.orientToward(Vec3(0, 0, -1));
  CHECK(pratt.differential().meanCurvature == Approx(-1).margin(1e-9));
}

TEST_CASE("sphere fits of a plane give H = 0, too few or collinear points are undefined", "[fits][sphere]") {
  std::vector<Vec3> plane;
  for (int i = 0; i < 30; ++i) {
    Random rng(3, static_cast<std::uint64_t>(i));
    const double x = rng.uniform(-0.1, 0.1), y = rng.uniform(-0.1, 0.1);
    plane.emplace_back(x, y, 0.3 * x + 0.1 * y);
  }
  const Vec3 normal = Vec3(-0.3, -0.1, 1).normalized();
  SphereFit pratt;
  pratt.init(Vec3::Zero(), 0.1);
  for (const Vec3& p : plane) pratt.add(p, 1.0);
  REQUIRE(pratt.finalize() == FitStatus::stable);
  CHECK(std::abs(pratt.differential().meanCurvature) < 1e-9);
  CHECK(std::abs(pratt.differential().normal.dot(normal)) == Approx(1).margin(1e-12));
  OrientedSphereFit apss;
  apss.init(Vec3::Zero(), 0.1);
  for (const Vec3& p : plane) apss.add(p, normal, 1.0);
  REQUIRE(apss.finalize() == FitStatus::stable);
  CHECK(std::abs(apss.differential().meanCurvature) < 1e-9);
  CHECK(apss.differential().normal.dot(normal) == Approx(1).margin(1e-12));

  pratt.init(Vec3::Zero(), 0.1);
  for (int i = 0; i < 3; ++i) pratt.add(plane[i], 1.0);
  CHECK(pratt.finalize() == FitStatus::undefined);
  // a line: no sphere through it is determined by the points alone (with
  // normals it is: the plane they define, so APSS is not tested on it)
  pratt.init(Vec3::Zero(), 0.1);
  for (int i = 0; i < 20; ++i) pratt.add(Vec3(0.01 * i, 0.02 * i, 0), 1.0);
  CHECK(pratt.finalize() == FitStatus::undefined);
  apss.init(Vec3::Zero(), 0.1);
  for (int i = 0; i < 6; ++i) apss.add(Vec3(0.1, 0.1, 0.1), Vec3::UnitZ(), 1.0);
  CHECK(apss.finalize() == FitStatus::undefined);  // all at one place
}

TEST_CASE("unoriented sphere fit: normals of any sign give H = 1/R, orientToward picks the side", "[fits][sphere]") {
  const Patch patch = spherePatch(Vec3(-0.3, 0.1, 0.2), 0.8, Vec3(0.2, -1, 0.4), 0.35, 40, 4);
  UnorientedSphereFit fit;
  fit.init(patch.query, 0.25);
  for (std::size_t i = 0; i < patch.points.size(); ++i)
    fit.add(patch.points[i], i % 2 ? patch.normals[i] : Vec3(-patch.normals[i]), 1.0);
  REQUIRE(fit.finalize() == FitStatus::stable);
  // exact data: the normal lines are those of the sphere, whatever their signs
  CHECK(fit.differential().meanCurvature == Approx(1 / 0.8).margin(1e-9));
  CHECK(fit.differential().normal.dot(patch.queryNormal) == Approx(1).margin(1e-9));
  fit.orientToward(-patch.queryNormal);
  CHECK(fit.differential().meanCurvature == Approx(-1 / 0.8).margin(1e-9));

  fit.init(Vec3::Zero(), 0.1);
  for (int i = 0; i < 6; ++i) fit.add(Vec3(0.1, 0.1, 0.1), Vec3::UnitZ(), 1.0);
  CHECK(fit.finalize() == FitStatus::undefined);  // all at one place
}
