// Per-point neighbor lists in compressed sparse row (CSR) form: the payload
// of the `Neighbors` value (DESIGN.md, "Values").
#pragma once
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

// Point i's neighbors are indices[offsets[i] .. offsets[i+1]). Each list is
// sorted by (squared distance to point i, then index), so ties are broken the
// same way whatever built the lists and whatever the thread count. The
// distances themselves are not kept: every consumer has the positions and
// recomputes (p_j - p_i).squaredNorm(), the same double the search compared,
// for a third of the memory (8 bytes a neighbor fewer).
struct NeighborLists {
  std::vector<std::size_t> offsets;  // size() + 1 entries, offsets[0] == 0
  std::vector<Index> indices;        // offsets.back() entries

  // Number of points (lists); 0 for default-constructed lists.
  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }

  // Point i's neighbor indices, nearest first.
  std::span<const Index> of(std::size_t i) const {
    return std::span<const Index>(indices).subspan(offsets[i], offsets[i + 1] - offsets[i]);
  }
};

// The checks every per-point fit over neighbor lists makes first; each
// throws std::invalid_argument with a message that starts with `who`.
// One list for each of `points` points, consistent offsets, every index in range.
void checkNeighborLists(std::string_view who, const NeighborLists& lists, std::size_t points);
// At least `minPoints` points, all finite.
void checkFinitePoints(std::string_view who, Positions points, std::size_t minPoints);

}  // namespace pcflow
