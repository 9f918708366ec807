// Error metrics against ground truth (survey §6.5, eq. 58): what the Compare
// node reports.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

// Every point is exactly one of: evaluated (in `value`), undefined (the
// estimator gave no usable value there; never counted as an error of 0),
// skipped (not evaluated by request, or no ground truth there).
// evaluated + undefined + skipped = the number of points.
struct ErrorSummary {
  double value = 0;  // the error over the evaluated points; NaN when none was evaluated
  std::size_t evaluated = 0;
  std::size_t undefined = 0;
  std::size_t skipped = 0;
};

// eq. 58: sqrt(sum_n (|estimate_n| - |truth_n|)^2 / evaluated), on absolute
// values so that oriented and unoriented estimators compare fairly.
// Undefined: undefinedMask[n] != 0 or a non-finite estimate. Skipped:
// skipMask[n] != 0 or a non-finite truth. Masks are empty (no point flagged)
// or one byte per point; std::invalid_argument when a size differs. Summed
// sequentially in point order (compensated), so the value never depends on
// threads.
ErrorSummary rmseAbsolute(std::span<const double> estimate, std::span<const double> truth,
                          std::span<const std::uint8_t> undefinedMask = {},
                          std::span<const std::uint8_t> skipMask = {});

// Summaries of one column of errors that are already distances (the
// distance to the true surface, a displacement's length): over the points
// with skipMask[n] == 0, a non-finite value is undefined, the others are
// evaluated. The root mean square of |value|; the largest |value| (NaN when
// none is evaluated); the number of |value| > threshold, as the value.
ErrorSummary rmsMagnitude(std::span<const double> values, std::span<const std::uint8_t> skipMask = {});
ErrorSummary maxMagnitude(std::span<const double> values, std::span<const std::uint8_t> skipMask = {});
ErrorSummary countAbove(std::span<const double> values, double threshold,
                        std::span<const std::uint8_t> skipMask = {});

// Root mean square of the unoriented angle between estimate_n and truth_n, in
// degrees in [0, 90] (§6.5), computed as atan2(|a x b|, |a . b|), which keeps
// full precision near 0 and 90 degrees where acos does not; the vectors need
// not be unit. Skipped: skipMask[n] != 0 (e.g. principal directions where
// |k1 - k2| < 1e-6, §6.5) or a zero or non-finite truth. Undefined (when not
// skipped): undefinedMask[n] != 0 or a zero or non-finite estimate.
ErrorSummary rmsAngleDegrees(std::span<const Vec3> estimate, std::span<const Vec3> truth,
                             std::span<const std::uint8_t> undefinedMask = {},
                             std::span<const std::uint8_t> skipMask = {});

// The unoriented angle used above, in degrees in [0, 90]; NaN for a zero or
// non-finite vector.
double unorientedAngleDegrees(const Vec3& a, const Vec3& b);

}  // namespace pcflow
