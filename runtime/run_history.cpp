#include "pcflow/runtime/run_history.hpp"

#include <nlohmann/json.hpp>

#include <fstream>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/graph/digest.hpp"

namespace pcflow {

std::filesystem::path runHistoryPath(const std::filesystem::path& cacheRoot, const std::filesystem::path& pipelineFile,
                                     const std::vector<std::string>& overrides) {
  Hasher hasher;
  std::error_code error;
  hasher.text(std::filesystem::absolute(pipelineFile, error).lexically_normal().string());
  for (const auto& override : overrides) hasher.text(override);
  return cacheRoot / "runs" / (hasher.finish().hex().substr(0, 24) + ".json");
}

void saveRunHistory(const std::filesystem::path& file, const std::vector<NodeRecord>& records) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& record : records)
    nodes.push_back({{"id", record.id},
                     {"type", record.type},
                     {"outcome", static_cast<int>(record.outcome)},
                     {"seconds", record.seconds},
                     {"bytes", record.bytes},
                     {"key", record.key.hex()}});
  std::filesystem::create_directories(file.parent_path());
  AtomicFile out(file);
  out.stream() << nlohmann::json{{"nodes", nodes}}.dump() << '\n';
  out.commit();
}

std::optional<std::vector<NodeRecord>> loadRunHistory(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  const auto document = nlohmann::json::parse(in, nullptr, false);
  if (!document.is_object() || !document.contains("nodes")) return std::nullopt;
  std::vector<NodeRecord> records;
  try {
    for (const auto& node : document.at("nodes")) {
      NodeRecord record;
      record.id = node.at("id").get<std::string>();
      record.type = node.at("type").get<std::string>();
      const int outcome = node.at("outcome").get<int>();
      if (outcome < 0 || outcome > static_cast<int>(NodeOutcome::cancelled)) return std::nullopt;
      record.outcome = static_cast<NodeOutcome>(outcome);
      record.seconds = node.at("seconds").get<double>();
      record.bytes = node.at("bytes").get<std::size_t>();
      record.key = Digest::fromHex(node.at("key").get<std::string>());
      records.push_back(std::move(record));
    }
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged history is no history
  }
  return records;
}

}  // namespace pcflow
