#include "pcflow/runtime/runtime.hpp"

#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <chrono>
#include <mutex>

#include "pcflow/graph/path_identity.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/runtime/disk_cache.hpp"
#include "pcflow/runtime/file_digests.hpp"
#include "pcflow/runtime/node_key.hpp"

namespace pcflow {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

const NodeRecord& RunResult::record(std::string_view node) const {
  for (const auto& record : records_)
    if (record.id == node) return record;
  throw std::out_of_range("the run has no node '" + std::string(node) + "'");
}

bool RunResult::hasOutput(std::string_view node, std::string_view port) const {
  auto found = outputs_.find(node);
  return found != outputs_.end() && found->second.count(port);
}

const Value& RunResult::output(std::string_view node, std::string_view port) const {
  auto found = outputs_.find(node);
  if (found == outputs_.end() || found->second.empty())
    throw std::out_of_range("the run kept no output of node '" + std::string(node) + "'");
  if (port.empty()) {
    if (found->second.size() != 1)
      throw std::out_of_range("node '" + std::string(node) + "' has several outputs; name the port");
    return found->second.begin()->second;
  }
  auto value = found->second.find(port);
  if (value == found->second.end())
    throw std::out_of_range("the run kept no output '" + std::string(port) + "' of node '" + std::string(node) + "'");
  return value->second;
}

struct Runtime::Run {
  struct State {
    const PipelineNode* node = nullptr;
    std::vector<std::size_t> producers, consumers;
    std::atomic<int> pendingProducers{0};
    std::atomic<int> pendingConsumers{0};
    std::shared_ptr<const CachedOutputs> outputs;  // read through outputsOf()
    std::mutex outputsMutex;  // outputs, replaced when recomputed for a consumer
    std::mutex recomputeMutex;  // one recomputation at a time
    std::vector<std::string> wanted;  // the output ports to build
    NodeRecord record;
    std::mutex mutex;  // record.warnings
  };

  // A running node's side of NodeContext: throttled progress, cancellation, warnings.
  class Hooks final : public NodeHooks {
   public:
    Hooks(Run& run, State& state) : run_(run), state_(state), start_(Clock::now()) {}
    void progress(double fraction) override {
      if (!run_.options.progress) return;
      const auto now = Clock::now();
      const auto nowNs = std::chrono::duration_cast<std::chrono::nanoseconds>(now - start_).count();
      auto last = lastReportNs_.load(std::memory_order_relaxed);
      if (nowNs - last < 100'000'000 || !lastReportNs_.compare_exchange_strong(last, nowNs)) return;
      const double elapsed = static_cast<double>(nowNs) * 1e-9;
      const double eta = fraction > 0.01 ? elapsed * (1 - fraction) / fraction : -1;
      run_.options.progress->nodeProgress(state_.node->id, std::min(fraction, 1.0), eta);
    }
    bool cancelled() const override { return run_.shouldStop(); }
    void warn(const std::string& message) override {
      {
        std::lock_guard lock(state_.mutex);
        state_.record.warnings.push_back(message);
      }
      if (run_.options.progress) run_.options.progress->warning(state_.node->id, message);
    }

   private:
    Run& run_;
    State& state_;
    Clock::time_point start_;
    std::atomic<std::int64_t> lastReportNs_{-1'000'000'000};
  };

  Run(Runtime& owner, const Pipeline& pipelineToRun, const RunOptions& runOptions)
      : runtime(owner), pipeline(pipelineToRun), options(runOptions),
        files(owner.options_.cacheDir.empty() || !runOptions.useCache
                  ? std::filesystem::path()
                  : DiskCache(owner.options_.cacheDir).namespaceDir() / "file-digests.txt"),
        states(pipelineToRun.nodes.size()) {
    if (!owner.options_.cacheDir.empty() && runOptions.useCache) disk.emplace(owner.options_.cacheDir);
    std::map<std::string, std::size_t, std::less<>> index;
    for (std::size_t i = 0; i < states.size(); ++i) {
      index[pipeline.nodes[i].id] = i;
      states[i].node = &pipeline.nodes[i];
      states[i].record.id = pipeline.nodes[i].id;
      states[i].record.type = pipeline.nodes[i].spec().type();
    }
    for (std::size_t i = 0; i < states.size(); ++i)
      for (const auto& [port, wires] : pipeline.nodes[i].inputs)
        for (const auto& wire : wires) {
          const std::size_t producer = index.at(wire.node);
          auto& producers = states[i].producers;
          if (std::find(producers.begin(), producers.end(), producer) != producers.end()) continue;
          producers.push_back(producer);
          states[producer].consumers.push_back(i);
        }
    for (auto& state : states) {
      state.pendingProducers = static_cast<int>(state.producers.size());
      state.pendingConsumers = static_cast<int>(state.consumers.size());
    }
    for (std::size_t i = 0; i < states.size(); ++i)
      for (const auto& port : pipeline.nodes[i].spec().outputs())
        if (!options.buildUnwired || isWired(pipeline.nodes[i].id, port.name) ||
            options.buildUnwired(pipeline.nodes[i].id, port))
          states[i].wanted.push_back(port.name);
  }

  bool isWired(const std::string& node, const std::string& port) const {
    for (const auto& consumer : pipeline.nodes)
      for (const auto& [input, wires] : consumer.inputs)
        for (const auto& wire : wires)
          if (wire.node == node && wire.port == port) return true;
    return false;
  }

  // An entry serves a node only when it holds every output this run builds.
  static bool holdsAll(const CachedOutputs& outputs, const std::vector<std::string>& ports) {
    return std::all_of(ports.begin(), ports.end(), [&](const std::string& port) { return outputs.holds(port); });
  }

  bool shouldStop() const { return runtime.cancelRequested_.load() || failed.load(); }

  void start(std::size_t i) {
    group.run([this, i] { execute(i); });
  }

  void execute(std::size_t i) {
    State& state = states[i];
    NodeRecord& record = state.record;
    const bool producersOk = std::all_of(state.producers.begin(), state.producers.end(),
                                         [&](std::size_t p) { return outputsOf(p) != nullptr; });
    if (runtime.cancelRequested_.load()) {
      record.outcome = NodeOutcome::cancelled;
    } else if (failed.load() || !producersOk) {
      record.outcome = NodeOutcome::notRun;
    } else {
      try {
        evaluate(state);
      } catch (const Cancelled&) {
        record.outcome = NodeOutcome::cancelled;
      } catch (const std::exception& e) {
        fail(state, e.what());
      }
    }
    if (options.progress && record.outcome != NodeOutcome::notRun) options.progress->nodeFinished(record);
    for (std::size_t producer : state.producers) release(producer);
    for (std::size_t consumer : state.consumers)
      if (--states[consumer].pendingProducers == 0) start(consumer);
  }

  void fail(State& state, const std::string& message) {
    state.record.outcome = NodeOutcome::failed;
    state.record.error = "node '" + state.node->id + "' (" + state.node->spec().type() + "): " + message;
    setOutputs(state, nullptr);
    std::lock_guard lock(errorMutex);
    if (firstError.empty()) firstError = state.record.error;
    failed = true;
  }

  // Drops a producer's outputs once its last consumer is done, unless kept.
  void release(std::size_t producer) {
    State& state = states[producer];
    if (--state.pendingConsumers > 0 || !options.keep) return;
    const auto outputs = outputsOf(producer);
    if (!outputs) return;
    bool keepAny = false;
    for (const auto& [port, info] : outputs->ports()) keepAny = keepAny || options.keep(state.node->id, port, *info.type);
    if (!keepAny) setOutputs(state, nullptr);
  }

  std::shared_ptr<const CachedOutputs> outputsOf(std::size_t i) {
    std::lock_guard lock(states[i].outputsMutex);
    return states[i].outputs;
  }

  void setOutputs(State& state, std::shared_ptr<const CachedOutputs> outputs) {
    std::lock_guard lock(state.outputsMutex);
    state.outputs = std::move(outputs);
  }

  // The value of a producer's output for a node that runs (or for the
  // result). A hit's values are read only here; one that cannot be read back
  // (its entry damaged since the hit) makes the producer compute again.
  Value input(std::size_t producer, const std::string& port) {
    auto outputs = outputsOf(producer);
    if (outputs) {
      try {
        return outputs->value(port);
      } catch (const CorruptData& e) {
        return recompute(producer, outputs, std::string(e.what()) + "; recomputing")->value(port);
      }
    }
    return recompute(producer, nullptr, {})->value(port);
  }

  // Computes node i again, bypassing the caches, because its outputs are
  // damaged (`stale`) or were dropped by release() (null; the memory cache
  // may still hold them).
  std::shared_ptr<const CachedOutputs> recompute(std::size_t i, const std::shared_ptr<const CachedOutputs>& stale,
                                                 const std::string& problem) {
    State& state = states[i];
    std::lock_guard lock(state.recomputeMutex);
    if (auto current = outputsOf(i); current && current != stale) return current;  // another consumer did
    if (!stale)
      if (auto held = runtime.memory_.find(state.record.key)) {
        setOutputs(state, held);
        return held;
      }
    {
      // the record tells of this evaluation, the one the run's values come from
      std::lock_guard warningsLock(state.mutex);
      state.record.warnings.clear();
      if (!problem.empty()) state.record.warnings.push_back(problem);
    }
    if (!problem.empty() && options.progress) options.progress->warning(state.node->id, problem);
    evaluate(state, /*fromCaches=*/false);
    if (options.progress) options.progress->nodeFinished(state.record);
    if (auto current = outputsOf(i)) return current;
    throw std::runtime_error("node '" + state.node->id + "' produced no outputs");
  }

  // A cached sink counts only while the files it wrote are still there,
  // unchanged. Its key holds the absolute paths it writes, so these are the
  // files this run would write.
  bool filesIntact(const CachedOutputs& outputs) {
    for (const auto& file : outputs.files) {
      const auto digest = files.of(file.path);
      if (!digest || *digest != file.digest) return false;
    }
    return true;
  }

  void evaluate(State& state, bool fromCaches = true) {
    const PipelineNode& node = *state.node;
    const NodeSpec& spec = node.spec();
    NodeRecord& record = state.record;
    const auto started = Clock::now();

    if (auto bound = options.bindings.find(node.id); bound != options.bindings.end()) {
      if (spec.outputs().size() != 1 || bound->second.typeName() != spec.outputs().front().type->name())
        throw std::invalid_argument("the bound value is a " + std::string(bound->second.typeName()) +
                                    "; this node's output is a " +
                                    (spec.outputs().empty() ? "nothing" : spec.outputs().front().typeName()));
      const std::string& port = spec.outputs().front().name;
      // a bound cloud must carry the columns the pipeline was checked against
      if (auto declared = node.outputColumns.find(port);
          declared != node.outputColumns.end() && declared->second && bound->second.is<PointCloud>())
        for (const auto& column : *declared->second)
          if (!bound->second.as<PointCloud>().has(column))
            throw std::invalid_argument("the bound cloud lacks the declared column '" + column + "'");
      auto outputs = std::make_shared<CachedOutputs>();
      outputs->set(port, bound->second, bound->second.digest());
      record.key = outputs->digest(port);
      record.outcome = NodeOutcome::bound;
      record.bytes = outputs->byteSize();
      setOutputs(state, std::move(outputs));
      return;
    }
    if (spec.isSink() && !options.runSinks) {
      record.outcome = NodeOutcome::notRun;
      setOutputs(state, std::make_shared<CachedOutputs>());
      return;
    }

    // The key needs only the inputs' digests; their values are read once
    // the node is known to run.
    InputDigests inputDigests;
    NodeContext::Producers producers;
    for (const auto& [port, wires] : node.inputs)
      for (const auto& wire : wires) {
        const std::size_t producer = indexOf(wire.node);
        auto from = outputsOf(producer);
        if (!from) from = recompute(producer, nullptr, {});
        inputDigests[port].push_back(from->digest(wire.port));
        producers[port].push_back(options.bindings.count(wire.node) ? nullptr
                                                                    : states[producer].node->spec().findOutput(wire.port));
      }
    record.key = nodeKey(node, inputDigests, files);
    const bool cacheable = options.useCache && spec.deterministic();

    if (cacheable && fromCaches) {
      if (auto hit = runtime.memory_.find(record.key); hit && holdsAll(*hit, state.wanted) && filesIntact(*hit)) {
        record.outcome = NodeOutcome::memoryHit;
        replayWarnings(state, *hit);
        finish(state, std::move(hit), started);
        return;
      }
      if (disk) {
        std::string problem;
        if (auto hit = disk->load(record.key, runtime.registry_, &problem);
            hit && holdsAll(*hit, state.wanted) && filesIntact(*hit)) {
          runtime.memory_.insert(record.key, hit);
          record.outcome = NodeOutcome::diskHit;
          replayWarnings(state, *hit);
          finish(state, std::move(hit), started);
          return;
        }
        if (!problem.empty()) record.warnings.push_back(problem);
      }
    }

    std::map<std::string, std::vector<Value>, std::less<>> inputValues;
    for (const auto& [port, wires] : node.inputs)
      for (const auto& wire : wires) inputValues[port].push_back(input(indexOf(wire.node), wire.port));

    if (options.progress) options.progress->nodeStarted(node.id, spec.type());
    Hooks hooks(*this, state);
    NodeContext context(node.id, spec, node.params, std::move(inputValues), hooks, std::move(producers));
    if (options.buildUnwired) context.setWantedOutputs(state.wanted);
    const std::size_t warningsBefore = record.warnings.size();  // the cache's own come first
    tbb::this_task_arena::isolate([&] { node.type->run(context); });
    if (shouldStop() && runtime.cancelRequested_.load()) throw Cancelled();

    auto outputs = std::make_shared<CachedOutputs>();
    outputs->nodeType = spec.type();
    outputs->nodeId = node.id;
    auto values = context.takeOutputs();
    for (const auto& port : spec.outputs()) {
      auto value = values.find(port.name);
      if (value == values.end()) {
        if (!context.wants(port.name)) continue;
        throw std::logic_error("the node did not set its output '" + port.name + "'");
      }
      if (value->second.is<PointCloud>())
        for (const auto& column : port.options.adds)
          if (!value->second.as<PointCloud>().has(column))
            throw std::logic_error("output '" + port.name + "' lacks the column '" + column + "' it promises");
      outputs->set(port.name, value->second, value->second.digest());
    }
    for (const auto& file : context.filesWritten())
      outputs->files.push_back({absoluteNormalPath(file.path), file.size, Digest{file.contentHash}});
    outputs->notes = context.notes();
    {
      std::lock_guard lock(state.mutex);
      outputs->warnings.assign(record.warnings.begin() + static_cast<std::ptrdiff_t>(warningsBefore),
                               record.warnings.end());
    }
    record.outcome = cacheable ? NodeOutcome::computed : NodeOutcome::uncached;
    if (cacheable) runtime.memory_.insert(record.key, outputs);
    // The values are immutable: the consumers start while they are written.
    if (cacheable && disk) group.run([this, &state, outputs] { store(state, *outputs); });
    finish(state, std::move(outputs), started);
  }

  void store(State& state, const CachedOutputs& outputs) {
    try {
      disk->store(state.record.key, outputs);
      stored = true;
    } catch (const std::exception& e) {
      Hooks(*this, state).warn(std::string("could not store the result in the disk cache: ") + e.what());
    }
  }

  // A hit's warnings, marked: the problem they report is in the cached result.
  void replayWarnings(State& state, const CachedOutputs& outputs) {
    for (const auto& warning : outputs.warnings) {
      const std::string message = "(cached) " + warning;
      state.record.warnings.push_back(message);
      if (options.progress) options.progress->warning(state.node->id, message);
    }
  }

  void finish(State& state, std::shared_ptr<const CachedOutputs> outputs, Clock::time_point started) {
    state.record.seconds = secondsSince(started);
    state.record.notes = outputs->notes;
    state.record.bytes = outputs->byteSize();
    setOutputs(state, std::move(outputs));
  }

  std::size_t indexOf(const std::string& id) const {
    for (std::size_t i = 0; i < states.size(); ++i)
      if (states[i].node->id == id) return i;
    throw std::out_of_range(id);
  }

  Runtime& runtime;
  const Pipeline& pipeline;
  const RunOptions& options;
  std::optional<DiskCache> disk;
  FileDigests files;
  std::vector<State> states;
  tbb::task_group group;
  std::atomic<bool> failed{false};
  std::atomic<bool> stored{false};  // something went into the disk store
  std::mutex errorMutex;
  std::string firstError;
};

Runtime::Runtime(const Registry& registry, RuntimeOptions options)
    : registry_(registry), options_(std::move(options)), memory_(options_.memoryBudgetBytes) {}

Runtime::~Runtime() = default;

RunResult Runtime::run(const Pipeline& pipeline, const RunOptions& options) {
  cancelRequested_ = false;
  for (const auto& [id, value] : options.bindings)
    if (!pipeline.find(id)) {
      RunResult refused;
      refused.ok_ = false;
      refused.error_ = "a value is bound to unknown node '" + id + "'";
      return refused;
    }
  Run run(*this, pipeline, options);
  if (options.progress) options.progress->runStarted(pipeline.nodes.size());
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (std::size_t i = 0; i < run.states.size(); ++i)
      if (run.states[i].producers.empty()) run.start(i);
    run.group.wait();
  });
  try {
    run.files.save();
  } catch (const std::exception&) {
    // the stat cache is an optimisation: losing it costs a rehash next time
  }

  RunResult result;
  // the kept values of hits are read now (the arena: a damaged one is recomputed)
  arena.execute([&] {
    for (std::size_t i = 0; i < run.states.size(); ++i) {
      const auto outputs = run.outputsOf(i);
      if (!outputs) continue;
      const std::string& id = run.states[i].node->id;
      for (const auto& [port, info] : outputs->ports())
        if (!options.keep || options.keep(id, port, *info.type)) {
          try {
            result.outputs_[id][port] = run.input(i, port);
          } catch (const std::exception& e) {
            run.fail(run.states[i], e.what());
          }
        }
    }
    run.group.wait();  // the stores of producers computed again just now
  });
  // after the result read its values: an evicted hit would be recomputed
  if (run.disk && run.stored && options_.cacheMaxBytes) {
    try {
      run.disk->evict(options_.cacheMaxBytes);
    } catch (const std::exception&) {
      // the cap is kept after the next run that stores something
    }
  }
  result.cancelled_ = cancelRequested_.load();
  result.ok_ = !run.failed.load() && !result.cancelled_;
  result.error_ = run.firstError;
  for (auto& state : run.states) result.records_.push_back(state.record);
  if (options.progress) options.progress->runFinished(result.ok_);
  return result;
}

}  // namespace pcflow
