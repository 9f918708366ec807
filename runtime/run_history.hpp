// The last run of each pipeline (with its overrides), kept beside the cache
// so `pcflow graph --explain` can colour what hit and what ran.
#pragma once
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/runtime/run_record.hpp"

namespace pcflow {

// root/runs/<digest of the pipeline's absolute path and the overrides>.json
std::filesystem::path runHistoryPath(const std::filesystem::path& cacheRoot, const std::filesystem::path& pipelineFile,
                                     const std::vector<std::string>& overrides);
void saveRunHistory(const std::filesystem::path& file, const std::filesystem::path& pipelineFile,
                    const std::vector<NodeRecord>& records);
// nullopt when there is none or it cannot be read.
std::optional<std::vector<NodeRecord>> loadRunHistory(const std::filesystem::path& file);

// Removes the records (root/runs/<24 hex digits>.json) older than maxAge,
// and those whose pipeline file no longer exists (or that do not say which
// it is); how many. Other files in root/runs are never touched.
std::size_t pruneRunHistory(const std::filesystem::path& cacheRoot, std::optional<std::chrono::seconds> maxAge);
// Removes every record, and root/runs if nothing else is in it; how many records.
std::size_t clearRunHistory(const std::filesystem::path& cacheRoot);

}  // namespace pcflow
