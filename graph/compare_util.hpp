// Shared pieces of the tolerance-aware compares and summaries of point-based
// values (PointCloud, Frames, Mesh vertices).
#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "pcflow/graph/point_cloud.hpp"

namespace pcflow {

std::string joinNames(const std::vector<std::string>& names);

// min / max / mean / non-finite count of each component of a column.
nlohmann::json summarizeColumn(const Column& column);

// For each point of `expected`, the index of the point of `actual` it is
// compared with: by the `origin` column when both carry one, else by index.
std::vector<std::size_t> matchPoints(const PointCloud& expected, const PointCloud& actual,
                                     const CompareTolerance& tolerance);


void comparePositions(Positions expected, Positions actual, const std::vector<std::size_t>& match,
                      const CompareTolerance& tolerance, CompareReport& report);

// What makes a row of a 3-wide column a unit vector for compareColumn: unit
// length (within 1e-6) or zero. A column is compared by angle when every row
// of both sides is one.
bool isUnitOrZero(const Vec3& v);

// Unit-vector columns (every row of unit length or zero) by angle; integer
// columns exactly; others by relative tolerance.
void compareColumn(const Column& expected, const Column& actual, const std::vector<std::size_t>& match,
                   const CompareTolerance& tolerance, CompareReport& report);

// Keeps the few largest errors and renders them as one report line.
class WorstOffenders {
 public:
  WorstOffenders(std::string what, std::string unit, std::string toleranceText)
      : what_(std::move(what)), unit_(std::move(unit)), toleranceText_(std::move(toleranceText)) {}
  // Records `error` at `index` when `failed`.
  void add(std::size_t index, double error, bool failed);
  void reportTo(CompareReport& report, std::size_t total) const;

 private:
  std::string what_, unit_, toleranceText_;
  std::size_t failures_ = 0;
  std::vector<std::pair<double, std::size_t>> worst_;
};

}  // namespace pcflow
