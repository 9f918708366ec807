// The last run of each pipeline (with its overrides), kept beside the cache
// so `pcflow graph --explain` can colour what hit and what ran.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/runtime/run_record.hpp"

namespace pcflow {

// root/runs/<digest of the pipeline's absolute path and the overrides>.json
std::filesystem::path runHistoryPath(const std::filesystem::path& cacheRoot, const std::filesystem::path& pipelineFile,
                                     const std::vector<std::string>& overrides);
void saveRunHistory(const std::filesystem::path& file, const std::vector<NodeRecord>& records);
// nullopt when there is none or it cannot be read.
std::optional<std::vector<NodeRecord>> loadRunHistory(const std::filesystem::path& file);

}  // namespace pcflow
