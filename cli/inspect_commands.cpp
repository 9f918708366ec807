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

Command addGraphCommand(CLI::App& app) {
  struct Args {
    std::string pipeline;
    std::string format = "dot";
    std::vector<std::string> overrides;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand("graph", "Print the pipeline's DAG as Graphviz dot or Mermaid");
  command->add_option("pipeline", args->pipeline, "the pipeline YAML file")->required();
  command->add_option("--format", args->format, "dot or mermaid")->check(CLI::IsMember({"dot", "mermaid"}));
  command->add_option("--set", args->overrides, "override NAME=VALUE or NODE.PARAM=VALUE")->take_all();
  return [args] {
    auto pipeline = loadOrReport(args->pipeline, args->overrides);
    if (!pipeline) return int(kInvalid);
    std::cout << (args->format == "mermaid" ? pipelineToMermaid(*pipeline) : pipelineToDot(*pipeline));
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
