// The visibility keys of geometry/render/visibility.hpp: ordered by depth,
// then by primitive index, for every float depth including -0 and infinity;
// and the binning of primitives into bands of rows.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "pcflow/geometry/render/visibility.hpp"

using namespace pcflow::render_detail;

TEST_CASE("visibility keys order by depth, then by index", "[render]") {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> depths = {-inf, -1e30f, -2.5f, -1e-30f, 0.0f, 1e-30f, 1.0f, 3.5f, 1e30f, inf};
  for (std::size_t a = 0; a < depths.size(); ++a) {
    CHECK(keyDepth(visibilityKey(depths[a], 7)) == depths[a]);
    CHECK(keyPrimitive(visibilityKey(depths[a], 7)) == 7);
    for (std::size_t b = 0; b < depths.size(); ++b) {
      INFO(depths[a] << " vs " << depths[b]);
      CHECK((visibilityKey(depths[a], 9) < visibilityKey(depths[b], 3)) == (depths[a] < depths[b]));
    }
  }
  CHECK(visibilityKey(2.0f, 3) < visibilityKey(2.0f, 4));
  CHECK(visibilityKey(2.0f, 4) < visibilityKey(2.0f, kNoPrimitive));
}

TEST_CASE("minus zero is the same depth as zero, so the index decides", "[render]") {
  CHECK(std::min(visibilityKey(-0.0f, 5), visibilityKey(0.0f, 2)) == visibilityKey(0.0f, 2));
  CHECK(std::min(visibilityKey(0.0f, 5), visibilityKey(-0.0f, 2)) == visibilityKey(-0.0f, 2));
  CHECK(keyPrimitive(std::min(visibilityKey(-0.0f, 5), visibilityKey(0.0f, 2))) == 2);
}

TEST_CASE("keysFromDepth lets a new fragment win a tie with what is there", "[render]") {
  pcflow::DepthBuffer depth(2, 1);
  depth.depth[0] = 1.5f;
  const std::vector<std::uint64_t> keys = keysFromDepth(depth);
  CHECK(keyPrimitive(keys[0]) == kNoPrimitive);
  CHECK(keyDepth(keys[0]) == 1.5f);
  CHECK(keyDepth(keys[1]) == pcflow::DepthBuffer::kEmpty);
  CHECK(visibilityKey(1.5f, 0) < keys[0]);
  CHECK(visibilityKey(1.6f, 0) > keys[0]);
}

TEST_CASE("binByBands lists each primitive in the bands its rows reach, in index order", "[render]") {
  // Rows [first, last] per primitive; 40 rows make 3 bands of 16 (the last 8).
  const std::vector<std::pair<int, int>> rows = {{0, 5}, {10, 20}, {-1, -1}, {30, 39}, {15, 16}, {0, 39}};
  const Bands bands = binByBands(rows.size(), 40, [&](std::size_t i, int& first, int& last) {
    first = rows[i].first;
    last = rows[i].second;
    return first >= 0;
  });
  REQUIRE(bands.count == 3);
  auto band = [&](int b) {
    return std::vector<std::uint32_t>(bands.items.begin() + static_cast<std::ptrdiff_t>(bands.offsets[b]),
                                      bands.items.begin() + static_cast<std::ptrdiff_t>(bands.offsets[b + 1]));
  };
  CHECK(band(0) == std::vector<std::uint32_t>{0, 1, 4, 5});
  CHECK(band(1) == std::vector<std::uint32_t>{1, 3, 4, 5});
  CHECK(band(2) == std::vector<std::uint32_t>{3, 5});
}
