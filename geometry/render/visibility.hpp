// The visibility buffer that drawPoints and drawMesh rasterize into before
// they shade: one 64-bit key per pixel, (depth, primitive index), kept at its
// minimum. The nearest fragment wins and a depth tie goes to the lower index,
// whatever the order fragments arrive in, so rasterizing image bands in
// parallel gives the same picture at any thread count.
// Shared by the .cpp files of geometry/render; no TBB here.
#pragma once
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pcflow/geometry/render/image.hpp"

namespace pcflow::render_detail {

inline constexpr std::uint32_t kNoPrimitive = 0xFFFFFFFFu;

// A float's bits made to order like the float itself (as unsigned integers):
// positives get the sign bit set, negatives are all inverted. Adding +0 turns
// -0 into +0, so that the two equal depths tie (and the index decides). NaN
// is never passed in.
inline std::uint32_t orderedBits(float depth) {
  const auto bits = std::bit_cast<std::uint32_t>(depth + 0.0f);
  return (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
}
inline float depthOfOrderedBits(std::uint32_t ordered) {
  const std::uint32_t bits = (ordered & 0x80000000u) ? (ordered & 0x7FFFFFFFu) : ~ordered;
  return std::bit_cast<float>(bits);
}

inline std::uint64_t visibilityKey(float depth, std::uint32_t primitive) {
  return (std::uint64_t{orderedBits(depth)} << 32) | primitive;
}
inline std::uint32_t keyPrimitive(std::uint64_t key) { return static_cast<std::uint32_t>(key); }
inline float keyDepth(std::uint64_t key) { return depthOfOrderedBits(static_cast<std::uint32_t>(key >> 32)); }

// Keys initialised from what the canvas already holds (depth, no primitive),
// so that a fragment behind an earlier draw call loses; at equal depth the
// new fragment wins, as its index is below kNoPrimitive.
inline std::vector<std::uint64_t> keysFromDepth(const DepthBuffer& depth) {
  std::vector<std::uint64_t> keys(depth.depth.size());
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = visibilityKey(depth.depth[i], kNoPrimitive);
  return keys;
}

// Image rows cut into bands of kBandRows; each band lists the primitives
// whose rows [firstRow, lastRow] reach into it, in increasing index order.
inline constexpr int kBandRows = 16;

struct Bands {
  int count = 0;
  std::vector<std::size_t> offsets;  // count + 1; band b holds items[offsets[b], offsets[b + 1])
  std::vector<std::uint32_t> items;
};

// rowsOf(i, firstRow, lastRow) -> bool: the primitive's row span, clipped to
// the image; false when it draws nothing.
template <class RowsOf>
Bands binByBands(std::size_t primitiveCount, int imageHeight, RowsOf&& rowsOf) {
  Bands bands;
  bands.count = (imageHeight + kBandRows - 1) / kBandRows;
  bands.offsets.assign(static_cast<std::size_t>(bands.count) + 1, 0);
  for (std::size_t i = 0; i < primitiveCount; ++i) {
    int first = 0, last = 0;
    if (!rowsOf(i, first, last)) continue;
    for (int b = first / kBandRows; b <= last / kBandRows; ++b) ++bands.offsets[static_cast<std::size_t>(b) + 1];
  }
  for (std::size_t b = 0; b < static_cast<std::size_t>(bands.count); ++b) bands.offsets[b + 1] += bands.offsets[b];
  bands.items.resize(bands.offsets.back());
  std::vector<std::size_t> fill(bands.offsets.begin(), bands.offsets.end() - 1);
  for (std::size_t i = 0; i < primitiveCount; ++i) {
    int first = 0, last = 0;
    if (!rowsOf(i, first, last)) continue;
    for (int b = first / kBandRows; b <= last / kBandRows; ++b)
      bands.items[fill[static_cast<std::size_t>(b)]++] = static_cast<std::uint32_t>(i);
  }
  return bands;
}

}  // namespace pcflow::render_detail
