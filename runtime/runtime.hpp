// The runtime: runs a loaded pipeline on a oneTBB arena — independent nodes
// concurrently, per-point loops inside nodes on the same pool — with the
// memory and disk caches, progress events and cancellation.
#pragma once
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/graph/pipeline.hpp"
#include "pcflow/runtime/memory_cache.hpp"
#include "pcflow/runtime/progress.hpp"
#include "pcflow/runtime/run_record.hpp"

namespace pcflow {

struct RuntimeOptions {
  std::size_t memoryBudgetBytes = std::size_t{2} << 30;
  // The on-disk store (see defaultCacheDir()); empty: memory only.
  std::filesystem::path cacheDir{};
  // The disk store's cap: after a run that stored something, least recently
  // used entries go until the store is within it. 0: no cap.
  std::uintmax_t cacheMaxBytes = std::uintmax_t{10} << 30;
};

struct RunOptions {
  int threads = 0;        // 0: every core
  bool useCache = true;   // false: compute every node, read and write no cache
  bool runSinks = true;   // false: sinks are not run (snapshot checks read their inputs)
  ProgressListener* progress = nullptr;
  // Values a host application gives to source nodes, by node id: the node
  // is not run and its single output is this value.
  std::map<std::string, Value, std::less<>> bindings{};
  // Which outputs the result keeps once nobody needs them; default: all.
  // It sees the type, not the value: a disk hit's values are read only when
  // a node that runs, or the result, needs them.
  std::function<bool(const std::string& node, const std::string& port, const TypeInfo& type)> keep{};
  // Which outputs that no node reads are built at all; default: all, since a
  // host application may read any of them. `pcflow run` builds only tables.
  std::function<bool(const std::string& node, const PortSpec& port)> buildUnwired{};
};

class RunResult {
 public:
  bool ok() const { return ok_; }
  bool cancelled() const { return cancelled_; }
  const std::string& error() const { return error_; }  // the first failure, "node 'x' (Type): message"
  const std::vector<NodeRecord>& records() const { return records_; }  // in pipeline order
  const NodeRecord& record(std::string_view node) const;
  // An output value that was kept; std::out_of_range otherwise.
  const Value& output(std::string_view node, std::string_view port = {}) const;
  bool hasOutput(std::string_view node, std::string_view port) const;

 private:
  friend class Runtime;
  bool ok_ = true, cancelled_ = false;
  std::string error_;
  std::vector<NodeRecord> records_;
  std::map<std::string, std::map<std::string, Value, std::less<>>, std::less<>> outputs_;
};

class Runtime {
 public:
  explicit Runtime(const Registry& registry, RuntimeOptions options = {});
  ~Runtime();

  // Runs every node (and so every sink). Node failures and cancellation are
  // reported in the result, not thrown.
  RunResult run(const Pipeline& pipeline, const RunOptions& options = {});
  // Asks the current run to stop; async-signal-safe (a lock-free flag).
  void cancel() { cancelRequested_.store(true); }

  MemoryCache& memoryCache() { return memory_; }
  const std::filesystem::path& cacheDir() const { return options_.cacheDir; }

 private:
  struct Run;
  const Registry& registry_;
  RuntimeOptions options_;
  MemoryCache memory_;
  std::atomic<bool> cancelRequested_{false};
};

}  // namespace pcflow
