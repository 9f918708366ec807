// MeanFit (survey eq. 13-16) alone: H of a sphere cap from its barycentre's
// offset, signed by the normals; a plane gives 0; degenerate inputs are
// undefined.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "pcflow/geometry/fits/mean_fit.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/random.hpp"

using namespace pcflow;

TEST_CASE("mean fit: H = 1/R on a sphere cap, -1/R with inward normals, 0 on a plane", "[fits][mean]") {
  // A cap of angular radius a on the unit sphere: the points' heights below
  // the tangent plane are 1 - cos(theta) = theta^2/2 - theta^4/24, against
  // the rho^2/2 = sin^2(theta)/2 eq. 14 assumes: a relative bias of about
  // a^2/4 = 0.25% at a = 0.1, well inside 1%.
  MeanFit outward, inward;
  outward.init(Vec3::UnitZ());
  inward.init(Vec3::UnitZ());
  const auto [t1, t2] = tangentBasis(Vec3::UnitZ());
  for (int i = 0; i < 400; ++i) {
    Random rng(1, static_cast<std::uint64_t>(i));
    const double cosTheta = rng.uniform(std::cos(0.1), 1), phi = rng.uniform(0, 6.283185307179586);
    const double sinTheta = std::sqrt(1 - cosTheta * cosTheta);
    const Vec3 d = cosTheta * Vec3::UnitZ() + sinTheta * (std::cos(phi) * t1 + std::sin(phi) * t2);
    outward.add(d, d, 1.0);
    inward.add(d, -d, 1.0);
  }
  REQUIRE(outward.finalize() == FitStatus::stable);
  REQUIRE(inward.finalize() == FitStatus::stable);
  CHECK(outward.meanCurvature() == Approx(1).epsilon(0.01));
  CHECK(inward.meanCurvature() == Approx(-1).epsilon(0.01));
  CHECK(outward.normal().z() == Approx(1).margin(1e-4));

  MeanFit plane;
  plane.init(Vec3::Zero());
  for (int i = 0; i < 20; ++i) plane.add(Vec3(0.01 * i, 0.013 * (i % 7), 0), Vec3::UnitZ(), 1.0);
  REQUIRE(plane.finalize() == FitStatus::stable);
  CHECK(plane.meanCurvature() == 0);
}

TEST_CASE("mean fit: cancelling normals or neighbors on the normal line are undefined", "[fits][mean]") {
  MeanFit fit;
  fit.init(Vec3::Zero());
  for (int i = 0; i < 6; ++i) fit.add(Vec3(0.1 * i, 0, 0), i % 2 ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ()), 1.0);
  CHECK(fit.finalize() == FitStatus::undefined);
  CHECK(fit.normal() == Vec3::Zero());

  fit.init(Vec3::Zero());
  for (int i = 0; i < 6; ++i) fit.add(Vec3(0, 0, 0.1 * i), Vec3::UnitZ(), 1.0);
  CHECK(fit.finalize() == FitStatus::undefined);

  fit.init(Vec3::Zero());
  for (int i = 0; i < 2; ++i) fit.add(Vec3(0.1 * i, 0.1, 0), Vec3::UnitZ(), 1.0);
  CHECK(fit.finalize() == FitStatus::undefined);
}
