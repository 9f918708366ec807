// Snapshot testing of pipeline outputs (insta's workflow, tolerances fit for
// geometry): each sink's input — or, with allPorts, every node output — is
// compared with tests/snapshots/<pipeline>/<name>.snap.json, a diffable
// summary plus, for small values, the serialized value itself. A mismatch
// writes <name>.snap.new beside it (never under CI=true) for review.
#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/graph/pipeline.hpp"
#include "pcflow/runtime/runtime.hpp"

namespace pcflow {

struct SnapshotTarget {
  std::string name;    // file stem: "<sink>.<input port>" or "<node>.<port>"
  std::string source;  // the producing "<node>.<port>"
  Value value;
};

// What a run's snapshot covers: each sink's inputs, or every node output.
std::vector<SnapshotTarget> snapshotTargets(const Pipeline& pipeline, const RunResult& result, bool allPorts);

// A snapshot document. The payload (base64 of the serialized value) is kept
// when the value's byteSize() is at most payloadLimit bytes; a larger
// PointCloud, Frames or Neighbors keeps a fingerprint instead (a fixed sample
// and block sums, at most about payloadLimit bytes: snapshot_fingerprint.hpp),
// made for `tolerance`.
nlohmann::json makeSnapshot(const Value& value, const std::string& source, std::size_t payloadLimit,
                            const CompareTolerance& tolerance = {});

// Differences between a stored snapshot and a value (empty: they match),
// with the snapshot's own tolerances: values compared by their type's compare
// when the snapshot has a payload, by the fingerprint when it has one,
// summaries number by number otherwise (snapshots of other large types).
std::vector<std::string> compareWithSnapshot(const nlohmann::json& snapshot, const Value& value,
                                             const Registry& types);

// True when new snapshots may be written: not under CI=true.
bool snapshotWritesAllowed();

enum class SnapshotStatus { matched, mismatched, missing, recorded };

struct SnapshotVerdict {
  std::string name;
  SnapshotStatus status = SnapshotStatus::matched;
  std::vector<std::string> differences;
  std::filesystem::path file;     // the .snap.json
  std::filesystem::path pending;  // the .snap.new written, if any
};

struct SnapshotOptions {
  std::filesystem::path dir = "tests/snapshots";
  bool allPorts = false;
  std::size_t payloadLimit = 256 * 1024;
};

// The folder of one pipeline's snapshots: dir/<pipeline name>.
std::filesystem::path snapshotFolder(const SnapshotOptions& options, const std::string& pipelineName);

// record: writes every target's .snap.json (refused under CI=true).
std::vector<SnapshotVerdict> recordSnapshots(const Pipeline& pipeline, const RunResult& result,
                                             const SnapshotOptions& options);
// check: compares; writes .snap.new for mismatched or missing ones unless CI=true.
std::vector<SnapshotVerdict> checkSnapshots(const Pipeline& pipeline, const RunResult& result,
                                            const Registry& types, const SnapshotOptions& options);

// <name>.snap.new beside <name>.snap.json.
std::filesystem::path pendingSnapshotFor(const std::filesystem::path& snapshot);
// Writes the .snap.new of `value` with the tolerances of `stored` (the
// snapshot it failed, or none), as both checkSnapshots and MatchesSnapshot do.
void writePendingSnapshot(const std::filesystem::path& pending, const Value& value, const std::string& source,
                          const nlohmann::json* stored, std::size_t payloadLimit);

// The .snap.new files waiting under a folder (recursively).
std::vector<std::filesystem::path> pendingSnapshots(const std::filesystem::path& folder);
// accept: .snap.new replaces .snap.json; reject: .snap.new is deleted.
void acceptSnapshot(const std::filesystem::path& pending);
void rejectSnapshot(const std::filesystem::path& pending);

}  // namespace pcflow
