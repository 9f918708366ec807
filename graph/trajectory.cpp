#include "pcflow/graph/trajectory.hpp"

#include <cmath>
#include <numeric>
#include <string>

#include "pcflow/graph/compare_util.hpp"

namespace pcflow {

template <>
const TypeInfo& typeOf<Trajectory>() {
  static const TypeInfoFor<Trajectory> info("Trajectory");
  return info;
}

Digest digestValue(const Trajectory& trajectory) {
  Hasher hasher;
  hasher.text("Trajectory").raw(&trajectory.radius, sizeof trajectory.radius);
  hasher.array(std::span<const Index>(trajectory.origin)).u64(trajectory.stepCount());
  for (const auto& step : trajectory.steps) hasher.array(std::span<const Vec3>(*step));
  return hasher.finish();
}

void serializeValue(const Trajectory& trajectory, ByteWriter& out) {
  out.put(trajectory.radius);
  out.array(std::span<const Index>(trajectory.origin));
  out.put(static_cast<std::uint64_t>(trajectory.stepCount()));
  for (const auto& step : trajectory.steps) out.array(std::span<const Vec3>(*step));
}

std::shared_ptr<const void> deserializeValue(TypeTag<Trajectory>, ByteReader& in) {
  auto trajectory = std::make_shared<Trajectory>();
  trajectory->radius = in.get<double>();
  trajectory->origin = in.array<Index>();
  const auto steps = in.get<std::uint64_t>();
  for (std::uint64_t t = 0; t < steps; ++t) {
    auto positions = std::make_shared<const std::vector<Vec3>>(in.array<Vec3>());
    if (positions->size() != trajectory->size()) throw CorruptData("trajectory steps of different sizes");
    trajectory->steps.push_back(std::move(positions));
  }
  if (!(trajectory->radius >= 0) || !std::isfinite(trajectory->radius))
    throw CorruptData("trajectory radius is not a finite length");
  return trajectory;
}

nlohmann::json summarizeValue(const Trajectory& trajectory) {
  return {{"points", trajectory.size()}, {"steps", trajectory.stepCount()}, {"radius", trajectory.radius}};
}

CompareReport compareValues(const Trajectory& expected, const Trajectory& actual, const CompareTolerance& tolerance) {
  CompareReport report;
  if (expected.size() != actual.size() || expected.stepCount() != actual.stepCount()) {
    report.fail("trajectory of " + std::to_string(actual.size()) + " points and " +
                std::to_string(actual.stepCount()) + " steps, expected " + std::to_string(expected.size()) +
                " and " + std::to_string(expected.stepCount()));
    return report;
  }
  if (expected.origin != actual.origin) report.fail("trajectory origins differ");
  if (!(std::abs(expected.radius - actual.radius) <=
        tolerance.relative * std::max(std::abs(expected.radius), std::abs(actual.radius)) + tolerance.absolute))
    report.fail("trajectory radius " + std::to_string(actual.radius) + ", expected " +
                std::to_string(expected.radius));
  std::vector<std::size_t> rows(expected.size());
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  for (std::size_t t = 0; t < expected.stepCount(); ++t) {
    CompareReport step;
    comparePositions(expected.at(t), actual.at(t), rows, tolerance, step);
    for (auto& line : step.differences) report.fail("step " + std::to_string(t) + ": " + line);
  }
  return report;
}

std::size_t byteSizeOf(const Trajectory& trajectory) {
  std::size_t bytes = trajectory.origin.size() * sizeof(Index);
  for (const auto& step : trajectory.steps) bytes += step->size() * sizeof(Vec3);
  return bytes;
}

}  // namespace pcflow
