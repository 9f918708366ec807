#include "pcflow/runtime/run_history.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/graph/digest.hpp"
#include "pcflow/runtime/store_file.hpp"

namespace pcflow {

std::filesystem::path runHistoryPath(const std::filesystem::path& cacheRoot, const std::filesystem::path& pipelineFile,
                                     const std::vector<std::string>& overrides) {
  Hasher hasher;
  std::error_code error;
  hasher.text(std::filesystem::absolute(pipelineFile, error).lexically_normal().string());
  for (const auto& override : overrides) hasher.text(override);
  return cacheRoot / "runs" / (hasher.finish().hex().substr(0, 24) + ".json");
}

void saveRunHistory(const std::filesystem::path& file, const std::filesystem::path& pipelineFile,
                    const std::vector<NodeRecord>& records) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& record : records)
    nodes.push_back({{"id", record.id},
                     {"type", record.type},
                     {"outcome", static_cast<int>(record.outcome)},
                     {"seconds", record.seconds},
                     {"bytes", record.bytes},
                     {"key", record.key.hex()}});
  std::filesystem::create_directories(file.parent_path());
  AtomicFile out(file, SpecialTarget::replace);
  std::error_code error;
  const std::string pipeline = std::filesystem::absolute(pipelineFile, error).lexically_normal().string();
  out.stream() << nlohmann::json{{"pipeline", pipeline}, {"nodes", nodes}}.dump() << '\n';
  out.commit();
}

std::optional<std::vector<NodeRecord>> loadRunHistory(const std::filesystem::path& file) {
  if (!isStoreFile(file, kStoreTextMaxBytes)) return std::nullopt;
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

// The records in root/runs: files named as runHistoryPath names them, and
// nothing else (runs/ is a common name; other programs' files stay).
static std::vector<std::filesystem::path> historyFiles(const std::filesystem::path& cacheRoot) {
  static const std::regex name("[0-9a-f]{24}\\.json");
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& item : std::filesystem::directory_iterator(cacheRoot / "runs", error))
    if (std::regex_match(item.path().filename().string(), name) && !item.is_directory(error))
      files.push_back(item.path());
  return files;
}

std::size_t pruneRunHistory(const std::filesystem::path& cacheRoot, std::optional<std::chrono::seconds> maxAge) {
  std::size_t removed = 0;
  std::error_code error;
  const auto now = std::filesystem::file_time_type::clock::now();
  for (const auto& file : historyFiles(cacheRoot)) {
    // in seconds: a huge maxAge must not overflow the clock's nanoseconds
    bool stale = maxAge && std::chrono::duration_cast<std::chrono::seconds>(
                               now - std::filesystem::last_write_time(file, error)) > *maxAge;
    if (!stale && !isStoreFile(file, kStoreTextMaxBytes)) {
      stale = true;  // not a record pcflow wrote: a FIFO or device under a record's name
    } else if (!stale) {
      std::ifstream in(file);
      const auto document = nlohmann::json::parse(in, nullptr, false);
      stale = !document.is_object() || !document.contains("pipeline") || !document["pipeline"].is_string() ||
              !std::filesystem::exists(document["pipeline"].get<std::string>(), error);
    }
    if (stale && std::filesystem::remove(file, error)) ++removed;
  }
  return removed;
}

std::size_t clearRunHistory(const std::filesystem::path& cacheRoot) {
  std::size_t removed = 0;
  std::error_code error;
  for (const auto& file : historyFiles(cacheRoot))
    if (std::filesystem::remove(file, error)) ++removed;
  std::filesystem::remove(cacheRoot / "runs", error);  // only if nothing else is in it
  return removed;
}

}  // namespace pcflow
