#include "pcflow/graph/compare_util.hpp"

#include "pcflow/geometry/bounding_box.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace pcflow {

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

nlohmann::json summarizeColumn(const Column& column) {
  nlohmann::json summary;
  summary["width"] = column.width();
  if (column.type() != ColumnType::f64) summary["type"] = columnTypeName(column.type());
  const std::size_t rows = column.rows();
  nlohmann::json minimum = nlohmann::json::array(), maximum = nlohmann::json::array(),
                 mean = nlohmann::json::array();
  std::size_t nonFinite = 0;
  for (int c = 0; c < column.width(); ++c) {
    double low = std::numeric_limits<double>::infinity(), high = -low, sum = 0;
    std::size_t finite = 0;
    for (std::size_t row = 0; row < rows; ++row) {
      const double value = column.at(row, c);
      if (!std::isfinite(value)) {
        ++nonFinite;
        continue;
      }
      low = std::min(low, value);
      high = std::max(high, value);
      sum += value;
      ++finite;
    }
    minimum.push_back(finite ? low : 0.0);
    maximum.push_back(finite ? high : 0.0);
    mean.push_back(finite ? sum / static_cast<double>(finite) : 0.0);
  }
  summary["min"] = std::move(minimum);
  summary["max"] = std::move(maximum);
  summary["mean"] = std::move(mean);
  if (nonFinite) summary["non_finite"] = nonFinite;
  return summary;
}

std::vector<std::size_t> matchPoints(const PointCloud& expected, const PointCloud& actual,
                                     const CompareTolerance&) {
  std::vector<std::size_t> match(expected.size());
  const Column* expectedOrigin = expected.find("origin");
  const Column* actualOrigin = actual.find("origin");
  if (expectedOrigin && actualOrigin && expectedOrigin->width() == 1 && actualOrigin->width() == 1) {
    std::unordered_map<double, std::size_t> byOrigin;
    for (std::size_t i = 0; i < actual.size(); ++i) byOrigin.emplace(actualOrigin->at(i), i);
    if (byOrigin.size() == actual.size()) {
      bool complete = true;
      for (std::size_t i = 0; i < expected.size() && complete; ++i) {
        auto found = byOrigin.find(expectedOrigin->at(i));
        complete = found != byOrigin.end();
        if (complete) match[i] = found->second;
      }
      if (complete) return match;
    }
  }
  for (std::size_t i = 0; i < match.size(); ++i) match[i] = i;
  return match;
}

void WorstOffenders::add(std::size_t index, double error, bool failed) {
  if (!failed) return;
  ++failures_;
  worst_.emplace_back(std::isnan(error) ? std::numeric_limits<double>::infinity() : error, index);
  std::sort(worst_.begin(), worst_.end(), std::greater<>());
  if (worst_.size() > 5) worst_.pop_back();
}

void WorstOffenders::reportTo(CompareReport& report, std::size_t total) const {
  if (!failures_) return;
  std::ostringstream line;
  line << what_ << ": " << failures_ << " of " << total << " differ by more than "
       << toleranceText_ << "; worst:";
  for (const auto& [error, index] : worst_) line << " #" << index << " (" << error << unit_ << ")";
  report.fail(line.str());
}

static std::string toText(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

void comparePositions(Positions expected, Positions actual, const std::vector<std::size_t>& match,
                      const CompareTolerance& tolerance, CompareReport& report) {
  const double scale = std::max(boundingBoxDiagonal(expected), std::numeric_limits<double>::min());
  WorstOffenders offenders("positions", " x diagonal", toText(tolerance.position) + " x diagonal");
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const double error = (expected[i] - actual[match[i]]).norm() / scale;
    offenders.add(i, error, !(error <= tolerance.position));
  }
  offenders.reportTo(report, expected.size());
}

bool isUnitOrZero(const Vec3& v) {
  const double norm = v.norm();
  return norm == 0 || std::abs(norm - 1) < 1e-6;
}

static bool isUnitVectorColumn(const Column& column) {
  if (column.width() != 3 || column.integer()) return false;
  for (const Vec3& v : column.vec3())
    if (!isUnitOrZero(v)) return false;
  return true;
}

// Angle between unit vectors in degrees, robust near 0 and 180.
static double angleDegrees(const Vec3& a, const Vec3& b, bool signFree) {
  const double sine = a.cross(b).norm();
  const double cosine = signFree ? std::abs(a.dot(b)) : a.dot(b);
  return std::atan2(sine, cosine) * 180.0 / 3.14159265358979323846;
}

void compareColumn(const Column& expected, const Column& actual, const std::vector<std::size_t>& match,
                   const CompareTolerance& tolerance, CompareReport& report) {
  const std::string what = "column '" + expected.name() + "'";
  if (expected.width() != actual.width() || expected.type() != actual.type()) {
    report.fail(what + ": width or type differs (" + std::to_string(expected.width()) + " " +
                std::string(columnTypeName(expected.type())) + " expected, " + std::to_string(actual.width()) + " " +
                std::string(columnTypeName(actual.type())) + " found)");
    return;
  }
  const std::size_t rows = expected.rows();
  // both sides: a normal that lost its unit length must fail, not pass by angle
  if (isUnitVectorColumn(expected) && isUnitVectorColumn(actual)) {
    const auto a = expected.vec3();
    const auto b = actual.vec3();
    WorstOffenders offenders(what, " deg", toText(tolerance.angleDegrees) + " deg");
    for (std::size_t i = 0; i < rows; ++i) {
      const Vec3& u = a[i];
      const Vec3& v = b[match[i]];
      const bool uZero = u.squaredNorm() == 0, vZero = v.squaredNorm() == 0;
      const double error = uZero && vZero   ? 0.0
                           : uZero || vZero ? 180.0
                                            : angleDegrees(u, v, tolerance.signFreeVectors);
      offenders.add(i, error, !(error <= tolerance.angleDegrees));
    }
    offenders.reportTo(report, rows);
    return;
  }
  WorstOffenders offenders(what, "", expected.integer() ? std::string("0 (integers)")
                                                          : "relative " + toText(tolerance.relative));
  for (std::size_t i = 0; i < rows; ++i) {
    double worst = 0;
    bool failed = false;
    for (int c = 0; c < expected.width(); ++c) {
      const double u = expected.at(i, c), v = actual.at(match[i], c);
      if (u == v || (std::isnan(u) && std::isnan(v))) continue;
      const double allowed = expected.integer()
                                 ? 0.0
                                 : tolerance.relative * std::max(std::abs(u), std::abs(v)) +
                                       tolerance.absolute;
      const double difference = std::abs(u - v);
      failed = failed || !(difference <= allowed);
      worst = std::isnan(difference) ? std::numeric_limits<double>::infinity()
                                     : std::max(worst, difference);
    }
    offenders.add(i, worst, failed);
  }
  offenders.reportTo(report, rows);
}

}  // namespace pcflow
