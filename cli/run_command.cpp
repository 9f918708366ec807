// pcflow run PIPELINE: validate, schedule, cache, report.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/point_table_conversion.hpp"
#include "pcflow/runtime/disk_cache.hpp"
#include "pcflow/runtime/progress_printers.hpp"
#include "pcflow/runtime/run_history.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "run_report.hpp"

namespace pcflow::cli {
namespace {


struct RunArgs {
  std::string pipeline;
  std::vector<std::string> overrides;
  std::vector<std::string> inputs;
  int threads = 0;
  std::string progress = "auto";
  std::string cacheDir;
  bool noCache = false;
  bool explain = false;
  bool dryRun = false;
  bool quiet = false;
  std::string memoryBudget = "2G";
  std::optional<std::string> cacheMaxSize;  // unset: $PCFLOW_CACHE_MAX_SIZE, else RuntimeOptions' default
};

int run(const RunArgs& args) {
  auto pipeline = loadOrReport(args.pipeline, args.overrides);
  if (!pipeline) return kInvalid;
  if (args.dryRun) {
    printPlan(*pipeline, std::cout);
    return kOk;
  }
  RunOptions options;
  for (const std::string& input : args.inputs) {
    const auto equals = input.find('=');
    if (equals == std::string::npos) {
      std::cerr << "--input " << input << ": expected ID=FILE\n";
      return kInvalid;
    }
    const std::string id = input.substr(0, equals);
    if (!pipeline->find(id)) {
      std::cerr << "--input " << input << ": the pipeline has no node '" << id << "'\n";
      return kInvalid;
    }
    try {
      options.bindings[id] = Value::of(nodes::toPointCloud(readPoints(input.substr(equals + 1))));
    } catch (const std::exception& e) {
      std::cerr << "--input " << input << ": " << e.what() << '\n';
      return kRuntimeError;
    }
  }
  RuntimeOptions runtimeOptions;
  try {
    runtimeOptions.memoryBudgetBytes = static_cast<std::size_t>(parseBytes(args.memoryBudget));
  } catch (const std::invalid_argument& e) {
    std::cerr << "--memory-budget: " << e.what() << '\n';
    return kInvalid;
  }
  const char* envMaxSize = std::getenv("PCFLOW_CACHE_MAX_SIZE");
  const bool fromEnv = !args.cacheMaxSize && envMaxSize && *envMaxSize;
  try {
    if (args.cacheMaxSize || fromEnv)
      runtimeOptions.cacheMaxBytes = parseBytes(fromEnv ? std::string(envMaxSize) : *args.cacheMaxSize);
  } catch (const std::invalid_argument& e) {
    std::cerr << (fromEnv ? "PCFLOW_CACHE_MAX_SIZE" : "--cache-max-size") << ": " << e.what() << '\n';
    return kInvalid;
  }
  if (!args.noCache) runtimeOptions.cacheDir = args.cacheDir.empty() ? defaultCacheDir() : std::filesystem::path(args.cacheDir);
  Runtime runtime(builtinRegistry(), runtimeOptions);

  const std::unique_ptr<ProgressListener> progress = makeProgress(args.progress);
  options.progress = progress.get();
  options.threads = args.threads;
  options.useCache = !args.noCache;
  // tables are printed at the end; everything else is freed once consumed
  options.keep = [](const std::string&, const std::string&, const TypeInfo& type) { return &type == &typeOf<Table>(); };
  options.buildUnwired = [](const std::string&, const PortSpec& port) { return port.type == &typeOf<Table>(); };

  const RunResult result = runInterruptibly(runtime, *pipeline, options);

  if (!progress) printWarnings(result, std::cerr);
  try {
    const std::filesystem::path root = args.cacheDir.empty() ? defaultCacheDir() : std::filesystem::path(args.cacheDir);
    saveRunHistory(runHistoryPath(root, args.pipeline, args.overrides), args.pipeline, result.records());
  } catch (const std::exception& e) {
    std::cerr << "warning: the run's record for `pcflow graph --explain` was not saved: " << e.what() << '\n';
  }
  if (result.cancelled()) {
    std::cerr << "pcflow: interrupted; no output was left half-written\n";
    return kInterrupted;
  }
  if (!args.quiet && result.ok()) printResultTables(*pipeline, result, std::cout);
  if (args.explain) printExplain(*pipeline, result, std::cout);
  if (!result.ok()) {
    for (const auto& record : result.records())
      if (record.outcome == NodeOutcome::failed) std::cerr << "error: " << record.error << '\n';
    return kRuntimeError;
  }
  return kOk;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* command = app.add_subcommand("run", "Run a pipeline");
  command->add_option("pipeline", args->pipeline, "the pipeline YAML file")->required();
  command->add_option("--set", args->overrides, "override a pipeline parameter NAME=VALUE or NODE.PARAM=VALUE")
      ->take_all();
  command->add_option("--input", args->inputs, "bind a file to a source node: ID=FILE");
  command->add_option("--threads,-j", args->threads, "worker threads (default: every core)")->check(CLI::NonNegativeNumber);
  command->add_option("--progress", args->progress, "auto (a live line on a terminal), tty, json or none")
      ->check(CLI::IsMember({"auto", "tty", "json", "none"}));
  command->add_option("--cache-dir", args->cacheDir, "on-disk cache folder (default: $XDG_CACHE_HOME/pcflow)");
  command->add_flag("--no-cache", args->noCache, "compute every node; read and write no cache");
  command->add_option("--memory-budget", args->memoryBudget, "in-memory cache size, e.g. 512M or 2G");
  command->add_option("--cache-max-size", args->cacheMaxSize,
                      "on-disk cache cap, least recently used entries removed first, e.g. 20G; 0: none "
                      "(default: $PCFLOW_CACHE_MAX_SIZE, else 10G)");
  command->add_flag("--explain", args->explain, "print per node: cache hit or miss, key, time, bytes, notes");
  command->add_flag("--dry-run", args->dryRun, "validate and print the plan without running");
  command->add_flag("--quiet,-q", args->quiet, "do not print the result tables");
  return [args] { return run(*args); };
}

}  // namespace pcflow::cli
