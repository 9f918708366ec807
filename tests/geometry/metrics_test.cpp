// The error metrics of survey §6.5 on hand-computed examples.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "pcflow/geometry/metrics.hpp"

using namespace pcflow;

namespace {
const double notANumber = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("rmseAbsolute: eq. 58 on absolute values, undefined points excluded", "[metrics]") {
  // |estimate| - |truth|: 1 - 1.5 = -0.5, 2 - 2 = 0, 3 - 1 = 2, then a NaN
  // estimate, a masked point and an infinite estimate (undefined), and an
  // infinite truth (skipped). RMSE = sqrt((0.25 + 0 + 4) / 3).
  const std::vector<double> estimate = {1, -2, 3, notANumber, 5, inf, 1};
  const std::vector<double> truth = {1.5, 2, -1, 4, 5, 2, inf};
  const std::vector<std::uint8_t> undefinedMask = {0, 0, 0, 0, 1, 0, 0};
  const ErrorSummary summary = rmseAbsolute(estimate, truth, undefinedMask);
  CHECK(summary.value == Approx(std::sqrt(4.25 / 3)).epsilon(1e-15));
  CHECK(summary.evaluated == 3);
  CHECK(summary.undefined == 3);
  CHECK(summary.skipped == 1);
  // Counting the undefined points as zero errors would give sqrt(4.25 / 6).
  CHECK(summary.value != Approx(std::sqrt(4.25 / 6)));

  // No mask: the masked point is evaluated (5 - 5 = 0).
  const ErrorSummary unmasked = rmseAbsolute(estimate, truth);
  CHECK(unmasked.value == Approx(std::sqrt(4.25 / 4)).epsilon(1e-15));
  CHECK(unmasked.evaluated == 4);
  CHECK(unmasked.undefined == 2);
}

TEST_CASE("rmseAbsolute with nothing evaluated is NaN, sizes must match", "[metrics]") {
  const std::vector<double> estimate = {notANumber, notANumber};
  const std::vector<double> truth = {1, 2};
  const ErrorSummary summary = rmseAbsolute(estimate, truth);
  CHECK(std::isnan(summary.value));
  CHECK(summary.evaluated == 0);
  CHECK(summary.undefined == 2);
  CHECK(std::isnan(rmseAbsolute({}, {}).value));
  CHECK_THROWS_AS(rmseAbsolute(estimate, std::vector<double>{1}), std::invalid_argument);
  CHECK_THROWS_AS(rmseAbsolute(estimate, truth, std::vector<std::uint8_t>{0}),
                  std::invalid_argument);
}

TEST_CASE("rmseAbsolute sums in a fixed order, compensated", "[metrics]") {
  // One error of 1 and 10^6 errors of 1e-9: the sum of squares is
  // 1 + 10^6 * 1e-18 = 1 + 1e-12, which naive summation loses (each 1e-18
  // is below half an ulp of 1) and the compensated sum keeps.
  std::vector<double> estimate(1000001, 1e-9);
  std::vector<double> truth(1000001, 0.0);
  estimate[0] = 1;
  const ErrorSummary summary = rmseAbsolute(estimate, truth);
  CHECK(summary.evaluated == 1000001);
  CHECK(summary.value == Approx(std::sqrt((1 + 1e-12) / 1000001)).epsilon(1e-15));
  CHECK(summary.value * summary.value * 1000001 - 1 == Approx(1e-12).epsilon(5e-3));
}

TEST_CASE("unorientedAngleDegrees is sign-free and exact near 0 and 90 degrees", "[metrics]") {
  CHECK(unorientedAngleDegrees(Vec3(0, 0, 1), Vec3(0, 0, 1)) == 0.0);
  CHECK(unorientedAngleDegrees(Vec3(0, 0, -3), Vec3(0, 0, 1)) == 0.0);
  CHECK(unorientedAngleDegrees(Vec3(1, 0, 0), Vec3(0, 0, 1)) == 90.0);
  CHECK(unorientedAngleDegrees(Vec3(1, 0, 1), Vec3(0, 0, 2)) == Approx(45.0).epsilon(1e-15));
  CHECK(unorientedAngleDegrees(Vec3(-1, 0, 1), Vec3(0, 0, 2)) == Approx(45.0).epsilon(1e-15));
  CHECK(unorientedAngleDegrees(Vec3(1, 0, 0), Vec3(-1, -std::sqrt(3.0), 0)) ==
        Approx(60.0).epsilon(1e-14));
  // 1e-9 rad = 5.7295779513e-8 degrees: acos(cos) would return 0 here, since
  // cos(1e-9) = 1 - 5e-19 rounds to 1.
  const double tiny = 1e-9 * 180 / 3.14159265358979323846;
  CHECK(unorientedAngleDegrees(Vec3(1, 0, 0), Vec3(1, 1e-9, 0)) == Approx(tiny).epsilon(1e-12));
  CHECK(unorientedAngleDegrees(Vec3(1e-9, 1, 0), Vec3(1, 0, 0)) ==
        Approx(90 - tiny).epsilon(1e-15));
  CHECK(std::isnan(unorientedAngleDegrees(Vec3::Zero(), Vec3(1, 0, 0))));
  CHECK(std::isnan(unorientedAngleDegrees(Vec3(notANumber, 0, 0), Vec3(1, 0, 0))));
}

TEST_CASE("rmsAngleDegrees counts evaluated, undefined and skipped points", "[metrics]") {
  // Evaluated angles: 0 (same), 0 (opposite), 90, 45 -> RMS sqrt((8100 +
  // 2025) / 4) = sqrt(2531.25) = 50.3115. Undefined: a zero estimate, a NaN
  // estimate, a masked one. Skipped: a skip-masked one (whose estimate is
  // zero, so skipping wins over undefined) and a zero truth.
  const std::vector<Vec3> estimate = {Vec3(0, 0, 1), Vec3(0, 0, -2), Vec3(1, 0, 0),
                                      Vec3(1, 0, 1), Vec3::Zero(),   Vec3(notANumber, 0, 1),
                                      Vec3(0, 1, 0), Vec3::Zero(),   Vec3(0, 0, 1)};
  const std::vector<Vec3> truth = {Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 1),
                                   Vec3(0, 0, 5), Vec3(0, 0, 1), Vec3(0, 0, 1),
                                   Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3::Zero()};
  const std::vector<std::uint8_t> undefinedMask = {0, 0, 0, 0, 0, 0, 1, 0, 0};
  const std::vector<std::uint8_t> skipMask = {0, 0, 0, 0, 0, 0, 0, 1, 0};
  const ErrorSummary summary = rmsAngleDegrees(estimate, truth, undefinedMask, skipMask);
  CHECK(summary.value == Approx(std::sqrt(2531.25)).epsilon(1e-14));
  CHECK(summary.evaluated == 4);
  CHECK(summary.undefined == 3);
  CHECK(summary.skipped == 2);

  // Without masks: the masked estimate (0, 1, 0) is evaluated at 90 degrees
  // and the skip-masked zero estimate becomes undefined.
  const ErrorSummary plain = rmsAngleDegrees(estimate, truth);
  CHECK(plain.value == Approx(std::sqrt((8100.0 + 2025 + 8100) / 5)).epsilon(1e-14));
  CHECK(plain.evaluated == 5);
  CHECK(plain.undefined == 3);
  CHECK(plain.skipped == 1);

  CHECK_THROWS_AS(rmsAngleDegrees(estimate, std::vector<Vec3>(3)), std::invalid_argument);
  CHECK_THROWS_AS(rmsAngleDegrees(estimate, truth, {}, std::vector<std::uint8_t>(2)),
                  std::invalid_argument);
}

TEST_CASE("distance summaries: RMS, max and count of magnitudes, skipped and undefined apart", "[metrics]") {
  const double nan = std::nan("");
  const std::vector<double> values = {3, -4, nan, 1, 10};
  const std::vector<std::uint8_t> skip = {0, 0, 0, 0, 1};
  const pcflow::ErrorSummary rms = pcflow::rmsMagnitude(values, skip);
  CHECK(rms.value == Approx(std::sqrt(26.0 / 3)));
  CHECK(rms.evaluated == 3);
  CHECK(rms.undefined == 1);
  CHECK(rms.skipped == 1);
  CHECK(pcflow::maxMagnitude(values, skip).value == 4);
  CHECK(pcflow::maxMagnitude(values).value == 10);
  CHECK(std::isnan(pcflow::maxMagnitude(std::vector<double>{nan}).value));
  CHECK(pcflow::countAbove(values, 2, skip).value == 2);
  CHECK(pcflow::countAbove(values, 3).value == 2);  // strictly above: 4 and 10
  CHECK_THROWS_AS(pcflow::rmsMagnitude(values, std::vector<std::uint8_t>{0}), std::invalid_argument);
  // rmseAbsolute's skip mask leaves points out like a non-finite truth
  const pcflow::ErrorSummary rmse =
      pcflow::rmseAbsolute(std::vector<double>{1, 5}, std::vector<double>{1, 1}, {}, std::vector<std::uint8_t>{0, 1});
  CHECK(rmse.value == 0);
  CHECK(rmse.skipped == 1);
}
