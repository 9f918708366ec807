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
      .digest(neighbors.positions);
  return hasher.finish();
}

void serializeValue(const Neighbors& neighbors, ByteWriter& out) {
  out.array(std::span<const std::size_t>(neighbors.offsets));
  out.array(std::span<const Index>(neighbors.indices));
  out.put(neighbors.positions.bytes);
}

std::shared_ptr<const void> deserializeValue(TypeTag<Neighbors>, ByteReader& in) {
  auto neighbors = std::make_shared<Neighbors>();
  neighbors->offsets = in.array<std::size_t>();
  neighbors->indices = in.array<Index>();
  neighbors->positions.bytes = in.get<decltype(Digest::bytes)>();
  const auto& offsets = neighbors->offsets;
  // Default-constructed lists (no offsets at all) serialize too, so they
  // must read back rather than count as corrupt.
  const bool empty = offsets.empty() && neighbors->indices.empty();
  const bool consistent = empty || (!offsets.empty() && offsets.front() == 0 &&
                                    std::is_sorted(offsets.begin(), offsets.end()) &&
                                    offsets.back() == neighbors->indices.size());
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
  return {{"points", points}, {"edges", neighbors.indices.size()}, {"min_neighbors", least}, {"max_neighbors", most}};
}

// Lists are exact (indices), so no tolerance applies. The positions digest is
// left out: it identifies positions bit for bit, and a snapshot accepts
// positions within its tolerance.
CompareReport compareValues(const Neighbors& expected, const Neighbors& actual, const CompareTolerance&) {
  CompareReport report;
  if (expected.offsets != actual.offsets) {
    report.fail("neighbor list sizes differ");
    return report;
  }
  std::size_t differing = 0, first = 0;
  for (std::size_t e = 0; e < expected.indices.size(); ++e) {
    if (expected.indices[e] != actual.indices[e] && differing++ == 0) first = e;
  }
  if (differing)
    report.fail(std::to_string(differing) + " of " + std::to_string(expected.indices.size()) +
                " neighbor entries differ; first at entry " + std::to_string(first));
  return report;
}

std::size_t byteSizeOf(const Neighbors& neighbors) {
  return neighbors.offsets.size() * sizeof(std::size_t) + neighbors.indices.size() * sizeof(Index);
}

}  // namespace pcflow
