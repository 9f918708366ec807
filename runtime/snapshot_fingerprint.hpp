// What a snapshot keeps of a value too large for its payload, so that a
// change at any one point is still seen (docs/snapshots.md, "Values too large
// for a payload"; docs/design-notes.md, "Snapshot fingerprints"):
//  - a fixed sample of rows, stored exactly and compared by the type's own
//    compare with the snapshot's tolerances;
//  - per column, weighted sums over fixed blocks of rows, compared within a
//    bound that the per-point tolerances imply, so a within-tolerance change
//    can never fail them;
//  - per integer column, an order-free hash of the exact values.
#pragma once
#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/graph/value.hpp"

namespace pcflow {

struct FingerprintOptions {
  std::size_t budget = 256 * 1024;  // bytes, before base64: half for the sample, half for the block sums
  std::size_t minSample = 1024;     // sampled rows, at least (when the value has that many) ...
  std::size_t maxSample = 4096;     // ... and at most, besides the bounding-box and witness rows
};

// The fingerprint of a PointCloud, Frames or Neighbors; nullopt for other
// types. `tolerance` decides only whether unit vectors are kept up to sign.
std::optional<nlohmann::json> makeFingerprint(const Value& value, const CompareTolerance& tolerance,
                                              const FingerprintOptions& options = {});

// Differences between `value` and a fingerprint of a value of the same type
// and size (empty: no difference the fingerprint can see).
std::vector<std::string> compareWithFingerprint(const nlohmann::json& fingerprint, const Value& value,
                                                const CompareTolerance& tolerance);

}  // namespace pcflow
