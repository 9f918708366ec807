// Points joined into groups by links (union-find with path halving): the
// rims of HoleDetect, the pieces of a ring's outer edge, the pieces of a
// local triangulation. The smaller index is always the root, so the groups
// and their roots do not depend on the order the links come in.
#pragma once
#include <algorithm>
#include <numeric>
#include <vector>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

class LinkedGroups {
 public:
  explicit LinkedGroups(std::size_t points) : parent_(points) { std::iota(parent_.begin(), parent_.end(), Index(0)); }
  // The smallest index of i's group.
  Index root(Index i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void link(Index a, Index b) {
    a = root(a);
    b = root(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<Index> parent_;
};

}  // namespace pcflow
