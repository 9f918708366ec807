// What a cache holds for one node key: the node's output values with their
// digests, for sinks the files they wrote, and what the node said while it
// ran (a hit replays its warnings: the problem they report is still there).
//
// A disk hit knows each output's type, digest and size from the entry's
// header alone; the value itself is read through a loader the first time a
// node that runs (or the run's result) asks for it. So a fully cached rerun
// reads no payload, and downstream keys come from the digests.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "pcflow/graph/value.hpp"

namespace pcflow {

struct WrittenFile {
  std::filesystem::path path;  // absolute, normal
  std::uintmax_t size = 0;
  Digest digest;               // of the bytes as they were written
};

// One output port's value, as far as it is known without the value.
struct OutputInfo {
  const TypeInfo* type = nullptr;
  Digest digest;
  std::size_t bytes = 0;  // in-memory size, for --explain and the memory budget
};

// Reads a stored output back. Throws CorruptData when the store cannot give
// it (damaged or gone); the runtime then computes the node again.
using OutputLoader = std::function<Value(const std::string& port, const OutputInfo& info)>;

class CachedOutputs {
 public:
  // A value the node just produced (or a host bound).
  void set(const std::string& port, Value value, const Digest& digest);
  // A value in a store, read by `loader` on first use.
  void setStored(const std::string& port, const OutputInfo& info);
  void setLoader(OutputLoader loader) { loader_ = std::move(loader); }

  const std::map<std::string, OutputInfo, std::less<>>& ports() const { return ports_; }
  bool holds(std::string_view port) const { return ports_.find(port) != ports_.end(); }
  const Digest& digest(std::string_view port) const { return info(port).digest; }
  const OutputInfo& info(std::string_view port) const;
  // The value of `port`, loaded once and then shared; thread-safe.
  Value value(std::string_view port) const;
  std::size_t byteSize() const;

  std::vector<WrittenFile> files;
  std::vector<std::pair<std::string, std::string>> notes;  // what the node noted for --explain
  std::vector<std::string> warnings;                       // the node's own, as it gave them
  std::string nodeType;  // for `pcflow cache ls`
  std::string nodeId;

 private:
  std::map<std::string, OutputInfo, std::less<>> ports_;
  OutputLoader loader_;
  mutable std::mutex mutex_;  // values_
  mutable std::map<std::string, Value, std::less<>> values_;
};

}  // namespace pcflow
