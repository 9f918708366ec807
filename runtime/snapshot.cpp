#include "pcflow/runtime/snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/runtime/base64.hpp"
#include "pcflow/runtime/snapshot_fingerprint.hpp"

namespace pcflow {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSnapshotExtension = ".snap.json";
constexpr const char* kPendingExtension = ".snap.new";

nlohmann::json toleranceJson(const CompareTolerance& tolerance) {
  return {{"position", tolerance.position},
          {"angle_degrees", tolerance.angleDegrees},
          {"relative", tolerance.relative},
          {"absolute", tolerance.absolute},
          {"sign_free_vectors", tolerance.signFreeVectors}};
}

CompareTolerance toleranceFrom(const nlohmann::json& snapshot) {
  CompareTolerance tolerance;
  if (!snapshot.contains("tolerance")) return tolerance;
  const auto& t = snapshot.at("tolerance");
  tolerance.position = t.value("position", tolerance.position);
  tolerance.angleDegrees = t.value("angle_degrees", tolerance.angleDegrees);
  tolerance.relative = t.value("relative", tolerance.relative);
  tolerance.absolute = t.value("absolute", tolerance.absolute);
  tolerance.signFreeVectors = t.value("sign_free_vectors", tolerance.signFreeVectors);
  return tolerance;
}

// Summaries number by number: same structure, numbers within tolerance.
void compareSummaries(const nlohmann::json& expected, const nlohmann::json& actual, const std::string& path,
                      const CompareTolerance& tolerance, std::vector<std::string>& differences) {
  if (expected.is_number() && actual.is_number()) {
    const double a = expected.get<double>(), b = actual.get<double>();
    if (!(std::abs(a - b) <= tolerance.relative * std::max(std::abs(a), std::abs(b)) + tolerance.absolute))
      differences.push_back("summary " + path + ": expected " + expected.dump() + ", got " + actual.dump());
    return;
  }
  if (expected.type() != actual.type()) {
    differences.push_back("summary " + path + ": expected " + expected.dump() + ", got " + actual.dump());
    return;
  }
  if (expected.is_object()) {
    for (const auto& [key, value] : expected.items()) {
      if (!actual.contains(key))
        differences.push_back("summary " + path + "." + key + ": missing");
      else
        compareSummaries(value, actual.at(key), path + "." + key, tolerance, differences);
    }
    for (const auto& [key, value] : actual.items())
      if (!expected.contains(key)) differences.push_back("summary " + path + "." + key + ": unexpected");
  } else if (expected.is_array()) {
    if (expected.size() != actual.size()) {
      differences.push_back("summary " + path + ": expected " + std::to_string(expected.size()) + " items, got " +
                            std::to_string(actual.size()));
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i)
      compareSummaries(expected[i], actual[i], path + "[" + std::to_string(i) + "]", tolerance, differences);
  } else if (expected != actual) {
    differences.push_back("summary " + path + ": expected " + expected.dump() + ", got " + actual.dump());
  }
}

std::optional<nlohmann::json> readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  auto parsed = nlohmann::json::parse(in, nullptr, false);
  if (parsed.is_discarded()) return std::nullopt;
  return parsed;
}

void writeJson(const fs::path& file, const nlohmann::json& document) {
  fs::create_directories(file.parent_path());
  AtomicFile out(file);
  out.stream() << document.dump(2) << '\n';
  out.commit();
}

}  // namespace

bool snapshotWritesAllowed() {
  const char* ci = std::getenv("CI");
  return !(ci && (std::string(ci) == "true" || std::string(ci) == "1"));
}

std::vector<SnapshotTarget> snapshotTargets(const Pipeline& pipeline, const RunResult& result, bool allPorts) {
  std::vector<SnapshotTarget> targets;
  for (const auto& node : pipeline.nodes) {
    if (allPorts && !node.spec().isSink()) {
      for (const auto& port : node.spec().outputs())
        if (result.hasOutput(node.id, port.name))
          targets.push_back({node.id + "." + port.name, node.id + "." + port.name, result.output(node.id, port.name)});
    }
    if (!node.spec().isSink()) continue;
    for (const auto& [port, wires] : node.inputs)
      for (std::size_t w = 0; w < wires.size(); ++w) {
        const Wire& wire = wires[w];
        if (!result.hasOutput(wire.node, wire.port)) continue;
        const std::string suffix = wires.size() > 1 ? "." + std::to_string(w) : "";
        targets.push_back({node.id + "." + port + suffix, wire.node + "." + wire.port, result.output(wire.node, wire.port)});
      }
  }
  return targets;
}

nlohmann::json makeSnapshot(const Value& value, const std::string& source, std::size_t payloadLimit,
                            const CompareTolerance& tolerance) {
  nlohmann::json snapshot;
  snapshot["pcflow_snapshot"] = 1;
  snapshot["source"] = source;
  snapshot["type"] = std::string(value.typeName());
  snapshot["digest"] = value.digest().hex();
  snapshot["tolerance"] = toleranceJson(tolerance);
  snapshot["summary"] = value.summary();
  if (value.byteSize() <= payloadLimit) {
    ByteWriter bytes;
    value.type().serialize(value.raw(), bytes);
    snapshot["payload"] = base64Encode(bytes.bytes());
  } else if (auto fingerprint = makeFingerprint(value, tolerance, {.budget = payloadLimit})) {
    snapshot["fingerprint"] = std::move(*fingerprint);
  }
  return snapshot;
}

std::vector<std::string> compareWithSnapshot(const nlohmann::json& snapshot, const Value& value, const Registry& types) {
  std::vector<std::string> differences;
  const std::string type = snapshot.value("type", "");
  if (type != value.typeName()) {
    differences.push_back("type: expected " + type + ", got " + std::string(value.typeName()));
    return differences;
  }
  if (snapshot.value("digest", "") == value.digest().hex()) return differences;  // identical bytes
  const CompareTolerance tolerance = toleranceFrom(snapshot);
  if (snapshot.contains("payload")) {
    const TypeInfo* info = types.findValueType(type);
    if (!info) {
      differences.push_back("unknown value type " + type);
      return differences;
    }
    try {
      const std::string bytes = base64Decode(snapshot.at("payload").get<std::string>());
      ByteReader reader(bytes);
      const auto expected = info->deserialize(reader);
      reader.expectEnd();
      CompareReport report = info->compare(expected.get(), value.raw(), tolerance);
      return report.differences;
    } catch (const std::exception& e) {
      differences.push_back(std::string("the snapshot payload is unreadable: ") + e.what());
      return differences;
    }
  }
  const nlohmann::json expected = snapshot.at("summary"), actual = value.summary();
  // a different count makes every statistic differ: say that alone
  for (const char* count : {"points", "frames", "vertices", "faces", "edges"})
    if (expected.contains(count) && actual.contains(count) && expected.at(count) != actual.at(count)) {
      differences.push_back(std::string(count == std::string("points") ? "point" : count) + " count: expected " +
                            expected.at(count).dump() + ", got " + actual.at(count).dump());
      return differences;
    }
  // A fingerprint checks every point within the tolerances; the summary's
  // statistics would not be held to the same tolerances (a shift of every
  // point within `position` moves a centroid near 0 by more than `relative`).
  if (snapshot.contains("fingerprint"))
    differences = compareWithFingerprint(snapshot.at("fingerprint"), value, tolerance);
  else
    compareSummaries(expected, actual, "", tolerance, differences);
  constexpr std::size_t kShown = 12;
  if (differences.size() > kShown) {
    const std::size_t more = differences.size() - kShown;
    differences.resize(kShown);
    differences.push_back("... and " + std::to_string(more) + " more");
  }
  return differences;
}

fs::path snapshotFolder(const SnapshotOptions& options, const std::string& pipelineName) {
  return options.dir / pipelineName;
}

std::vector<SnapshotVerdict> recordSnapshots(const Pipeline& pipeline, const RunResult& result,
                                             const SnapshotOptions& options) {
  if (!snapshotWritesAllowed()) throw std::runtime_error("snapshots are not recorded under CI=true");
  std::vector<SnapshotVerdict> verdicts;
  const fs::path folder = snapshotFolder(options, pipeline.name);
  for (const auto& target : snapshotTargets(pipeline, result, options.allPorts)) {
    SnapshotVerdict verdict;
    verdict.name = target.name;
    verdict.status = SnapshotStatus::recorded;
    verdict.file = folder / (target.name + kSnapshotExtension);
    writeJson(verdict.file, makeSnapshot(target.value, target.source, options.payloadLimit));
    std::error_code error;
    fs::remove(folder / (target.name + kPendingExtension), error);
    verdicts.push_back(std::move(verdict));
  }
  return verdicts;
}

std::vector<SnapshotVerdict> checkSnapshots(const Pipeline& pipeline, const RunResult& result, const Registry& types,
                                            const SnapshotOptions& options) {
  std::vector<SnapshotVerdict> verdicts;
  const fs::path folder = snapshotFolder(options, pipeline.name);
  for (const auto& target : snapshotTargets(pipeline, result, options.allPorts)) {
    SnapshotVerdict verdict;
    verdict.name = target.name;
    verdict.file = folder / (target.name + kSnapshotExtension);
    const auto stored = readJson(verdict.file);
    if (!stored) {
      verdict.status = SnapshotStatus::missing;
      verdict.differences.push_back("no snapshot at " + verdict.file.string());
    } else {
      verdict.differences = compareWithSnapshot(*stored, target.value, types);
      verdict.status = verdict.differences.empty() ? SnapshotStatus::matched : SnapshotStatus::mismatched;
    }
    const fs::path pending = folder / (target.name + kPendingExtension);
    std::error_code error;
    if (verdict.status == SnapshotStatus::matched) {
      if (snapshotWritesAllowed()) fs::remove(pending, error);
    } else if (snapshotWritesAllowed()) {
      writePendingSnapshot(pending, target.value, target.source, stored ? &*stored : nullptr, options.payloadLimit);
      verdict.pending = pending;
    }
    verdicts.push_back(std::move(verdict));
  }
  return verdicts;
}

fs::path pendingSnapshotFor(const fs::path& snapshot) {
  std::string name = snapshot.filename().string();
  if (name.ends_with(kSnapshotExtension))
    name.resize(name.size() - std::string(kSnapshotExtension).size());
  else
    name = snapshot.stem().string();
  return snapshot.parent_path() / (name + kPendingExtension);
}

void writePendingSnapshot(const fs::path& pending, const Value& value, const std::string& source,
                          const nlohmann::json* stored, std::size_t payloadLimit) {
  // the stored tolerances, so that an edited tolerance survives accept
  const CompareTolerance tolerance = stored ? toleranceFrom(*stored) : CompareTolerance{};
  writeJson(pending, makeSnapshot(value, source, payloadLimit, tolerance));
}

std::vector<fs::path> pendingSnapshots(const fs::path& folder) {
  std::vector<fs::path> pending;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return pending;
  for (const auto& item : fs::recursive_directory_iterator(folder, error)) {
    const std::string name = item.path().filename().string();
    if (item.is_regular_file(error) && name.size() > 9 && name.ends_with(kPendingExtension)) pending.push_back(item.path());
  }
  std::sort(pending.begin(), pending.end());
  return pending;
}

static fs::path acceptedName(const fs::path& pending) {
  std::string name = pending.filename().string();
  name.resize(name.size() - std::string(kPendingExtension).size());
  return pending.parent_path() / (name + kSnapshotExtension);
}

void acceptSnapshot(const fs::path& pending) {
  if (!snapshotWritesAllowed()) throw std::runtime_error("snapshots are not accepted under CI=true");
  fs::rename(pending, acceptedName(pending));
}

void rejectSnapshot(const fs::path& pending) {
  if (!snapshotWritesAllowed()) throw std::runtime_error("snapshots are not rejected under CI=true");
  fs::remove(pending);
}

}  // namespace pcflow
