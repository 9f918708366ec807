#include "pcflow/graph/neighbors.hpp"

#include <algorithm>
#include <cmath>

namespace pcflow {

template <>
const TypeInfo& typeOf<Neighbors>() {
  static const TypeInfoFor<Neighbors> info("Neighbors");
  return info;
}

Digest digestValue(const Neighbors& neighbors) {
  Hasher hasher;
  hasher.text("Neighbors")
      .array(std::span<const std::size_t>(neighbors.offsets))
      .array(std::span<const Index>(neighbors.indices))
      .array(std::span<const double>(neighbors.sqDistances))
      .digest(neighbors.positions);
  return hasher.finish();
}

void serializeValue(const Neighbors& neighbors, ByteWriter& out) {
  out.array(std::span<const std::size_t>(neighbors.offsets));
  out.array(std::span<const Index>(neighbors.indices));
  out.array(std::span<const double>(neighbors.sqDistances));
  out.put(neighbors.positions.bytes);
}

std::shared_ptr<const void> deserializeValue(TypeTag<Neighbors>, ByteReader& in) {
  auto neighbors = std::make_shared<Neighbors>();
  neighbors->offsets = in.array<std::size_t>();
  neighbors->indices = in.array<Index>();
  neighbors->sqDistances = in.array<double>();
  neighbors->positions.bytes = in.get<decltype(Digest::bytes)>();
  const auto& offsets = neighbors->offsets;
  // Default-constructed lists (no offsets at all) serialize too, so they
  // must read back rather than count as corrupt.
  const bool empty = offsets.empty() && neighbors->indices.empty() && neighbors->sqDistances.empty();
  const bool consistent = empty || (!offsets.empty() && offsets.front() == 0 &&
                                    std::is_sorted(offsets.begin(), offsets.end()) &&
                                    offsets.back() == neighbors->indices.size() &&
                                    neighbors->indices.size() == neighbors->sqDistances.size());
  if (!consistent) throw CorruptData("neighbor lists are inconsistent");
  const std::size_t points = neighbors->size();
  for (Index index : neighbors->indices)
    if (index >= points) throw CorruptData("neighbor index out of range");
  return neighbors;
}

nlohmann::json summarizeValue(const Neighbors& neighbors) {
  const std::size_t points = neighbors.size();
  std::size_t least = points ? neighbors.indices.size() : 0, most = 0;
  for (std::size_t i = 0; i < points; ++i) {
    const std::size_t count = neighbors.offsets[i + 1] - neighbors.offsets[i];
    least = std::min(least, count);
    most = std::max(most, count);
  }
  double meanDistance = 0;
  for (double sq : neighbors.sqDistances) meanDistance += std::sqrt(sq);
  if (!neighbors.sqDistances.empty()) meanDistance /= static_cast<double>(neighbors.sqDistances.size());
  return {{"points", points},
          {"edges", neighbors.indices.size()},
          {"min_neighbors", least},
          {"max_neighbors", most},
          {"mean_distance", meanDistance}};
}

// The positions digest is left out: it identifies positions bit for bit, and a
// snapshot accepts positions within its tolerance.
CompareReport compareValues(const Neighbors& expected, const Neighbors& actual, const CompareTolerance& tolerance) {
  CompareReport report;
  if (expected.offsets != actual.offsets) {
    report.fail("neighbor list sizes differ");
    return report;
  }
  std::size_t differing = 0, first = 0;
  for (std::size_t e = 0; e < expected.indices.size(); ++e) {
    const double a = expected.sqDistances[e], b = actual.sqDistances[e];
    const bool same = expected.indices[e] == actual.indices[e] &&
                      std::abs(a - b) <= tolerance.relative * std::max(a, b) + tolerance.absolute;
    if (!same && differing++ == 0) first = e;
  }
  if (differing)
    report.fail(std::to_string(differing) + " of " + std::to_string(expected.indices.size()) +
                " neighbor entries differ; first at entry " + std::to_string(first));
  return report;
}

std::size_t byteSizeOf(const Neighbors& neighbors) {
  return neighbors.offsets.size() * sizeof(std::size_t) + neighbors.indices.size() * sizeof(Index) +
         neighbors.sqDistances.size() * sizeof(double);
}

}  // namespace pcflow
