// What a cache holds for one node key: the node's output values with their
// digests, for sinks the files they wrote, and what the node said while it
// ran (a hit replays its warnings: the problem they report is still there).
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pcflow/graph/value.hpp"

namespace pcflow {

struct WrittenFile {
  std::filesystem::path path;  // absolute, normal
  std::uintmax_t size = 0;
  Digest digest;               // of the bytes as they were written
};

struct CachedOutputs {
  std::map<std::string, Value, std::less<>> values;
  std::map<std::string, Digest, std::less<>> digests;
  std::vector<WrittenFile> files;
  std::vector<std::pair<std::string, std::string>> notes;  // what the node noted for --explain
  std::vector<std::string> warnings;                       // the node's own, as it gave them
  std::string nodeType;  // for `pcflow cache ls`
  std::string nodeId;

  std::size_t byteSize() const;
};

}  // namespace pcflow
