#include "pcflow/geometry/metrics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pcflow {
namespace {

// Neumaier's compensated sum, in the order values arrive.
class Sum {
 public:
  void add(double value) {
    const double t = sum_ + value;
    compensation_ += std::abs(sum_) >= std::abs(value) ? (sum_ - t) + value : (value - t) + sum_;
    sum_ = t;
  }
  // An overflow to infinity stays infinite (the compensation would be NaN).
  double value() const { return std::isfinite(sum_) ? sum_ + compensation_ : sum_; }

 private:
  double sum_ = 0;
  double compensation_ = 0;
};

void checkSize(const char* metric, const char* what, std::size_t size, std::size_t expected,
               bool mayBeEmpty) {
  if (size == expected || (mayBeEmpty && size == 0)) return;
  throw std::invalid_argument(std::string(metric) + ": " + what + " has " + std::to_string(size) +
                              " entries, the estimate has " + std::to_string(expected));
}

bool flagged(std::span<const std::uint8_t> mask, std::size_t i) {
  return !mask.empty() && mask[i] != 0;
}

bool usableDirection(const Vec3& v) { return v.allFinite() && v != Vec3::Zero(); }

ErrorSummary finish(const Sum& sumOfSquares, ErrorSummary summary) {
  summary.value = summary.evaluated == 0
                      ? std::numeric_limits<double>::quiet_NaN()
                      : std::sqrt(sumOfSquares.value() / static_cast<double>(summary.evaluated));
  return summary;
}

}  // namespace

double unorientedAngleDegrees(const Vec3& a, const Vec3& b) {
  if (!usableDirection(a) || !usableDirection(b)) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * (180.0 / std::numbers::pi);
}

ErrorSummary rmseAbsolute(std::span<const double> estimate, std::span<const double> truth,
                          std::span<const std::uint8_t> undefinedMask, std::span<const std::uint8_t> skipMask) {
  const std::size_t n = estimate.size();
  checkSize("rmseAbsolute", "the truth", truth.size(), n, false);
  checkSize("rmseAbsolute", "the undefined mask", undefinedMask.size(), n, true);
  checkSize("rmseAbsolute", "the skip mask", skipMask.size(), n, true);
  ErrorSummary summary;
  Sum sumOfSquares;
  for (std::size_t i = 0; i < n; ++i) {
    if (flagged(skipMask, i) || !std::isfinite(truth[i])) {
      ++summary.skipped;
    } else if (flagged(undefinedMask, i) || !std::isfinite(estimate[i])) {
      ++summary.undefined;
    } else {
      const double error = std::abs(estimate[i]) - std::abs(truth[i]);  // eq. 58
      sumOfSquares.add(error * error);
      ++summary.evaluated;
    }
  }
  return finish(sumOfSquares, summary);
}

ErrorSummary rmsAngleDegrees(std::span<const Vec3> estimate, std::span<const Vec3> truth,
                             std::span<const std::uint8_t> undefinedMask,
                             std::span<const std::uint8_t> skipMask) {
  const std::size_t n = estimate.size();
  checkSize("rmsAngleDegrees", "the truth", truth.size(), n, false);
  checkSize("rmsAngleDegrees", "the undefined mask", undefinedMask.size(), n, true);
  checkSize("rmsAngleDegrees", "the skip mask", skipMask.size(), n, true);
  ErrorSummary summary;
  Sum sumOfSquares;
  for (std::size_t i = 0; i < n; ++i) {
    if (flagged(skipMask, i) || !usableDirection(truth[i])) {
      ++summary.skipped;
    } else if (flagged(undefinedMask, i) || !usableDirection(estimate[i])) {
      ++summary.undefined;
    } else {
      const double angle = unorientedAngleDegrees(estimate[i], truth[i]);
      sumOfSquares.add(angle * angle);
      ++summary.evaluated;
    }
  }
  return finish(sumOfSquares, summary);
}

namespace {

// Calls use(|value|) for each evaluated point of a distance column.
template <class Use>
ErrorSummary overMagnitudes(const char* metric, std::span<const double> values, std::span<const std::uint8_t> skipMask,
                            const Use& use) {
  checkSize(metric, "the skip mask", skipMask.size(), values.size(), true);
  ErrorSummary summary;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (flagged(skipMask, i)) {
      ++summary.skipped;
    } else if (!std::isfinite(values[i])) {
      ++summary.undefined;
    } else {
      use(std::abs(values[i]));
      ++summary.evaluated;
    }
  }
  return summary;
}

}  // namespace

ErrorSummary rmsMagnitude(std::span<const double> values, std::span<const std::uint8_t> skipMask) {
  Sum sumOfSquares;
  const ErrorSummary summary =
      overMagnitudes("rmsMagnitude", values, skipMask, [&](double value) { sumOfSquares.add(value * value); });
  return finish(sumOfSquares, summary);
}

ErrorSummary maxMagnitude(std::span<const double> values, std::span<const std::uint8_t> skipMask) {
  double largest = 0;
  ErrorSummary summary =
      overMagnitudes("maxMagnitude", values, skipMask, [&](double value) { largest = std::max(largest, value); });
  summary.value = summary.evaluated ? largest : std::numeric_limits<double>::quiet_NaN();
  return summary;
}

ErrorSummary countAbove(std::span<const double> values, double threshold, std::span<const std::uint8_t> skipMask) {
  std::size_t count = 0;
  ErrorSummary summary =
      overMagnitudes("countAbove", values, skipMask, [&](double value) { count += value > threshold; });
  summary.value = static_cast<double>(count);
  return summary;
}

}  // namespace pcflow
