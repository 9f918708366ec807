// What a node's run function sees: its typed inputs and parameters, where to
// put its outputs, and how to report progress, notes and warnings.
#pragma once
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/graph/node_spec.hpp"
#include "pcflow/graph/value.hpp"

namespace pcflow {

// Thrown out of a node when the run was cancelled (Ctrl-C, SIGTERM, a host
// application's cancel()).
class Cancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "cancelled"; }
};

// The runtime's side of a running node.
class NodeHooks {
 public:
  virtual ~NodeHooks() = default;
  virtual void progress(double fraction) = 0;  // 0..1, from any thread
  virtual bool cancelled() const = 0;
  virtual void warn(const std::string& message) = 0;
};

class NodeContext {
 public:
  // Per input port, one entry a wire: the output port that produced the
  // value (nullptr for a value the host bound, which no node produced).
  using Producers = std::map<std::string, std::vector<const PortSpec*>, std::less<>>;

  NodeContext(std::string nodeId, const NodeSpec& spec, const ParamValues& params,
              std::map<std::string, std::vector<Value>, std::less<>> inputs, NodeHooks& hooks,
              Producers producers = {});

  const std::string& nodeId() const { return nodeId_; }
  const NodeSpec& spec() const { return spec_; }

  // ---- inputs
  bool has(std::string_view port) const;  // an optional input is wired
  const Value& input(std::string_view port) const;
  const std::vector<Value>& inputs(std::string_view port) const;  // a multiple input
  template <class T>
  const T& in(std::string_view port) const {
    return input(port).as<T>();
  }
  template <class T>
  std::shared_ptr<const T> shared(std::string_view port) const {
    return input(port).share<T>();
  }
  // The schema of the output wired into `port` (its `wire`-th wire): the
  // columns it declares it adds and their roles. nullptr for a bound value,
  // or when the runtime did not say.
  const PortSpec* producer(std::string_view port, std::size_t wire = 0) const;

  // ---- parameters, typed by the schema (the loader checked kinds and ranges)
  bool hasParam(std::string_view name) const;  // set, or defaulted
  const ParamValues& params() const { return params_; }
  std::int64_t integer(std::string_view name) const;
  std::size_t count(std::string_view name) const;  // a non-negative integer
  double real(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& text(std::string_view name) const;  // choice, text, path
  Length length(std::string_view name) const;
  const std::vector<double>& reals(std::string_view name) const;
  const std::vector<std::int64_t>& integers(std::string_view name) const;
  const std::vector<std::string>& texts(std::string_view name) const;

  // ---- outputs
  // Whether anything reads `port`: a node may skip building an output nobody
  // wants (PCAFrame's `frames`). Every output is wanted unless the runtime
  // said otherwise.
  bool wants(std::string_view port) const;
  void set(std::string_view port, Value value);
  template <class T>
  void set(std::string_view port, T value) {
    set(port, Value::of<T>(std::move(value)));
  }

  // ---- progress, cancellation, notes
  // A callback for a loop of `total` items that moves this node's progress
  // from `from` to `to`; it throws Cancelled once the run is cancelled.
  ProgressFn progress(std::size_t total, double from = 0, double to = 1);
  void throwIfCancelled() const;
  // A fact worth showing in `--explain` (e.g. the spacing a length used),
  // once: a repeat of a noted key and value (three lengths in spacings) is dropped.
  void note(const std::string& key, const std::string& value);
  void warn(const std::string& message);
  // A file a sink wrote, as AtomicFile::commit() (or writePoints, writePng)
  // reports it: the cache records the digest of the bytes written, and a
  // later hit checks the file still holds them.
  void wrote(CommittedFile file);

  // ---- for the runtime
  // The outputs that are wired or kept; the others need not be set.
  void setWantedOutputs(std::vector<std::string> ports) { wanted_ = std::move(ports); }
  std::map<std::string, Value, std::less<>> takeOutputs() { return std::move(outputs_); }
  const std::vector<std::pair<std::string, std::string>>& notes() const { return notes_; }
  const std::vector<CommittedFile>& filesWritten() const { return files_; }

 private:
  const ParamValue& param(std::string_view name) const;
  template <class T>
  const T& typed(std::string_view name, const char* kind) const;

  std::string nodeId_;
  const NodeSpec& spec_;
  const ParamValues& params_;
  std::map<std::string, std::vector<Value>, std::less<>> inputs_;
  NodeHooks& hooks_;
  Producers producers_;
  std::map<std::string, Value, std::less<>> outputs_;
  std::optional<std::vector<std::string>> wanted_;
  std::vector<std::pair<std::string, std::string>> notes_;
  std::vector<CommittedFile> files_;
  std::vector<std::shared_ptr<std::atomic<std::size_t>>> counters_;
};

}  // namespace pcflow
