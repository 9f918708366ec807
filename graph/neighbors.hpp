// Neighbors: CSR adjacency (geometry/neighbor_lists.hpp) as a graph value.
#pragma once
#include "pcflow/geometry/neighbor_lists.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

using Neighbors = NeighborLists;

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
