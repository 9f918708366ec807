// Frames: per point, the local frame of a fit — centroid, normal, two
// tangents, covariance eigenvalues λ0 ≤ λ1 ≤ λ2 — and the fit's status.
#pragma once
#include <cstdint>
#include <vector>

#include "pcflow/geometry/types.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

struct Frames {
  std::vector<Vec3> centroid, normal, tangent, bitangent, eigenvalues;
  std::vector<std::uint8_t> status;  // FitStatus: 0 stable, 1 unstable, 2 undefined

  std::size_t size() const { return normal.size(); }
};

template <>
const TypeInfo& typeOf<Frames>();

Digest digestValue(const Frames& frames);
void serializeValue(const Frames& frames, ByteWriter& out);
std::shared_ptr<const void> deserializeValue(TypeTag<Frames>, ByteReader& in);
nlohmann::json summarizeValue(const Frames& frames);
CompareReport compareValues(const Frames& expected, const Frames& actual, const CompareTolerance& tolerance);
std::size_t byteSizeOf(const Frames& frames);

}  // namespace pcflow
