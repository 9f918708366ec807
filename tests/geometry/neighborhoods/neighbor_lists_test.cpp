// geometry/neighborhoods/neighbor_lists.hpp: the checks every fit over
// neighbor lists makes first.
#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"

using namespace pcflow;
using Catch::Contains;

TEST_CASE("checkNeighborLists refuses lists for another cloud, bad offsets and indices out of range", "[neighbors]") {
  NeighborLists lists;
  lists.offsets = {0, 2, 3, 4};
  lists.indices = {1, 2, 0, 1};
  CHECK_NOTHROW(checkNeighborLists("fit", lists, 3));
  CHECK_THROWS_WITH(checkNeighborLists("fit", lists, 4), Contains("fit: the neighbor lists are for 3 points, the cloud has 4"));
  NeighborLists unsorted = lists;
  unsorted.offsets = {0, 3, 2, 4};
  CHECK_THROWS_WITH(checkNeighborLists("fit", unsorted, 3), Contains("malformed neighbor lists"));
  NeighborLists outside = lists;
  outside.indices[3] = 3;
  CHECK_THROWS_WITH(checkNeighborLists("fit", outside, 3), Contains("neighbor index 3 is out of range for a cloud of 3"));
  CHECK_NOTHROW(checkNeighborLists("fit", NeighborLists{}, 0));
}

TEST_CASE("checkFinitePoints wants enough points, all finite", "[neighbors]") {
  std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  CHECK_NOTHROW(checkFinitePoints("fit", points, 3));
  CHECK_THROWS_WITH(checkFinitePoints("fit", points, 4), Contains("fit: a cloud of 3 points has too few: at least 4"));
  points[1].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(checkFinitePoints("fit", points, 3), Contains("point 1 has a non-finite coordinate"));
}
