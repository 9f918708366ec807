// Neighbors: CSR adjacency (geometry/neighborhoods/neighbor_lists.hpp) as a graph value,
// tied to the cloud it was built on.
#pragma once
#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

// Lists whose indices and distances only mean something on the positions
// they were searched in: `positions` is that cloud's
// PointCloud::positionsDigest(), which consumers check against their own
// `points` input (nodes/neighbor_check.hpp). Algorithms take the
// NeighborLists base.
struct Neighbors : NeighborLists {
  Digest positions{};  // all zero: built on no known cloud
};

template <>
const TypeInfo& typeOf<Neighbors>();

Digest digestValue(const Neighbors& neighbors);
void serializeValue(const Neighbors& neighbors, ByteWriter& out);
std::shared_ptr<const void> deserializeValue(TypeTag<Neighbors>, ByteReader& in);
nlohmann::json summarizeValue(const Neighbors& neighbors);
CompareReport compareValues(const Neighbors& expected, const Neighbors& actual,
                            const CompareTolerance& tolerance);
std::size_t byteSizeOf(const Neighbors& neighbors);

}  // namespace pcflow
