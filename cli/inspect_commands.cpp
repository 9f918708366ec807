// pcflow validate | nodes | describe | graph | fmt: work on schemas and
// loaded pipelines, never run anything.
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/graph/pipeline_format.hpp"
#include "pcflow/graph/schema_docs.hpp"
#include "pcflow/runtime/disk_cache.hpp"
#include "pcflow/runtime/progress_printers.hpp"
#include "pcflow/runtime/run_history.hpp"
#include "graphviz.hpp"

namespace pcflow::cli {

Command addValidateCommand(CLI::App& app) {
  struct Args {
    std::string pipeline;
    std::vector<std::string> overrides;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand("validate", "Check a pipeline without running it (exit 2 when invalid)");
  command->add_option("pipeline", args->pipeline, "the pipeline YAML file")->required();
  command->add_option("--set", args->overrides, "override NAME=VALUE or NODE.PARAM=VALUE")->take_all();
  return [args] {
    auto pipeline = loadOrReport(args->pipeline, args->overrides);
    if (!pipeline) return int(kInvalid);
    std::cout << args->pipeline << ": valid (" << pipeline->nodes.size() << " nodes)\n";
    return int(kOk);
  };
}

Command addNodesCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand("nodes", "List the node types");
  (void)command;
  return [] {
    const Registry& registry = builtinRegistry();
    std::size_t width = 0;
    for (const auto& name : registry.typeNames()) width = std::max(width, name.size());
    for (const auto& name : registry.typeNames())
      std::cout << name << std::string(width + 2 - name.size(), ' ') << registry.find(name)->spec.summary() << '\n';
    return int(kOk);
  };
}

Command addDescribeCommand(CLI::App& app) {
  struct Args {
    std::string type;
    bool json = false;
    bool all = false;
    std::string format = "text";
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand("describe", "Show a node type's ports and parameters");
  command->add_option("type", args->type, "the node type, e.g. KNN");
  command->add_flag("--json", args->json, "machine-readable schema (same as --format json)");
  command->add_flag("--all", args->all, "every node type");
  command->add_option("--format", args->format, "text, json or markdown (markdown with --all: docs/nodes.md)")
      ->check(CLI::IsMember({"text", "json", "markdown"}));
  return [args] {
    const Registry& registry = builtinRegistry();
    const std::string format = args->json ? "json" : args->format;
    std::vector<std::string> types;
    if (args->all) {
      if (format == "markdown") {
        std::cout << nodeReferenceMarkdown(registry);
        return int(kOk);
      }
      types = registry.typeNames();
    } else {
      if (args->type.empty()) {
        std::cerr << "describe: name a node type or pass --all\n";
        return int(kInvalid);
      }
      if (!registry.find(args->type)) {
        std::cerr << "describe: unknown node type '" << args->type << "' ("
                  << didYouMean(args->type, registry.typeNames(), "node types") << ")\n";
        return int(kInvalid);
      }
      types = {args->type};
    }
    nlohmann::json all = nlohmann::json::array();
    for (const auto& type : types) {
      const NodeSpec& spec = registry.find(type)->spec;
      if (format == "json") all.push_back(describeJson(spec));
      else std::cout << describeText(spec) << (types.size() > 1 ? "\n" : "");
    }
    if (format == "json") std::cout << (args->all ? all : all.front()).dump(2) << '\n';
    return int(kOk);
  };
}

// --explain colours: what the last run did with each node
static NodeDecoration decorationOf(const NodeRecord& record) {
  const char* fill = isCacheHit(record.outcome)                ? "#c8e6c9"   // green: from the cache
                     : record.outcome == NodeOutcome::failed    ? "#ffcdd2"   // red
                     : record.outcome == NodeOutcome::notRun ||
                           record.outcome == NodeOutcome::cancelled ? "#eeeeee"  // grey
                                                                : "#ffe0b2";  // orange: computed
  return {fill, std::string(outcomeName(record.outcome)) + ", " + formatSeconds(record.seconds)};
}

Command addGraphCommand(CLI::App& app) {
  struct Args {
    std::string pipeline;
    std::string format = "dot";
    std::string output;
    std::string cacheDir;
    bool explain = false;
    std::vector<std::string> overrides;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand("graph", "Draw the pipeline's DAG: dot, mermaid, or svg/png through Graphviz");
  command->add_option("pipeline", args->pipeline, "the pipeline YAML file")->required();
  command->add_option("--format", args->format, "dot, mermaid, svg or png")->check(CLI::IsMember({"dot", "mermaid", "svg", "png"}));
  command->add_option("--output,-o", args->output, "write to this file (default: standard output)");
  command->add_flag("--explain", args->explain, "colour the nodes by what the last `pcflow run` of this pipeline did, with times");
  command->add_option("--cache-dir", args->cacheDir, "where that run was recorded (default: $XDG_CACHE_HOME/pcflow)");
  command->add_option("--set", args->overrides, "override NAME=VALUE or NODE.PARAM=VALUE (as in that run)")->take_all();
  return [args] {
    auto pipeline = loadOrReport(args->pipeline, args->overrides);
    if (!pipeline) return int(kInvalid);
    if (args->format == "mermaid" && args->explain) {
      std::cerr << "graph --explain: use --format dot, svg or png\n";
      return int(kInvalid);
    }
    std::map<std::string, NodeDecoration> decorations;
    if (args->explain) {
      const std::filesystem::path root = args->cacheDir.empty() ? defaultCacheDir() : std::filesystem::path(args->cacheDir);
      const auto records = loadRunHistory(runHistoryPath(root, args->pipeline, args->overrides));
      if (!records) {
        std::cerr << "graph --explain: no recorded run of " << args->pipeline
                  << " with these --set values; run `pcflow run` first\n";
        return int(kRuntimeError);
      }
      for (const auto& record : *records) decorations[record.id] = decorationOf(record);
    }
    std::string text = args->format == "mermaid" ? pipelineToMermaid(*pipeline) : pipelineToDot(*pipeline, decorations);
    if (args->format == "svg" || args->format == "png") text = runGraphviz(text, args->format);
    if (args->output.empty()) {
      std::cout << text;
    } else {
      AtomicFile out(args->output);
      out.stream() << text;
      out.commit();
    }
    return int(kOk);
  };
}

Command addFmtCommand(CLI::App& app) {
  struct Args {
    std::string pipeline;
    bool check = false;
    bool inPlace = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand("fmt", "Print a pipeline in the one canonical form");
  command->add_option("pipeline", args->pipeline, "the pipeline YAML file")->required();
  command->add_flag("--check", args->check, "exit 1 when the file is not in canonical form");
  command->add_flag("--in-place,-i", args->inPlace, "rewrite the file in canonical form");
  return [args] {
    auto pipeline = loadOrReport(args->pipeline, {});
    if (!pipeline) return int(kInvalid);
    const std::string formatted = formatPipeline(*pipeline);
    std::ifstream in(args->pipeline, std::ios::binary);
    std::ostringstream current;
    current << in.rdbuf();
    if (args->check) {
      if (current.str() == formatted) return int(kOk);
      std::cerr << args->pipeline << ": not in canonical form (run `pcflow fmt --in-place " << args->pipeline << "`)\n";
      return int(kRuntimeError);
    }
    if (args->inPlace) {
      if (current.str() != formatted) {
        AtomicFile out(args->pipeline);
        out.stream() << formatted;
        out.commit();
      }
      return int(kOk);
    }
    std::cout << formatted;
    return int(kOk);
  };
}

}  // namespace pcflow::cli
