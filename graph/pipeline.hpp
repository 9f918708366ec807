// A loaded, validated pipeline: nodes keyed by id, typed parameters with
// defaults filled in, explicit wires, in an order where every node comes
// after the nodes it reads from.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/graph/diagnostics.hpp"
#include "pcflow/graph/param.hpp"
#include "pcflow/graph/registry.hpp"

namespace pcflow {

struct Wire {
  std::string node;  // the producing node's id
  std::string port;  // its output port (resolved even when the YAML omits it)
  std::string written;  // as written: "pca" or "pca.points"
  SourceLocation where;
};

struct PipelineNode {
  std::string id;
  const NodeType* type = nullptr;
  ParamValues params;  // every parameter with a value: written, overridden or defaulted
  std::map<std::string, std::vector<Wire>, std::less<>> inputs;
  SourceLocation where;
  std::string doc;
  // Parameters as written in the file, before ${} substitution, in file
  // order (for `pcflow fmt`): name and YAML text.
  std::vector<std::pair<std::string, std::string>> writtenParams;
  // Columns each PointCloud output will carry, when known before running.
  std::map<std::string, std::optional<std::vector<std::string>>, std::less<>> outputColumns;
  // Per output: the columns known to be without consistent signs
  // (PortOptions::unoriented), followed along the wires like outputColumns.
  std::map<std::string, std::vector<std::string>, std::less<>> unorientedColumns;

  const NodeSpec& spec() const { return type->spec; }
};

struct PipelineParam {
  std::string name;
  std::optional<std::string> defaultText;  // YAML text of the default
  std::string doc;
  std::string value;  // YAML text in effect (the default or a --set override)
  SourceLocation where;
};

class Pipeline {
 public:
  std::string name;         // as written, else the file's stem
  bool nameWritten = false;
  std::string description;
  std::filesystem::path file;          // empty for pipelines loaded from text
  std::vector<PipelineParam> params;
  std::vector<PipelineNode> nodes;     // dependencies first; file order among independent nodes
  std::vector<std::string> fileOrder;  // node ids in the order the file lists them
  std::vector<std::pair<int, std::string>> comments;  // full-line comments: line, text (for fmt)

  const PipelineNode* find(std::string_view id) const;
  const PipelineNode& node(std::string_view id) const;  // throws std::out_of_range
  // Ids of the nodes that read an output of `id`.
  std::vector<std::string> consumersOf(std::string_view id) const;
  std::vector<std::string> sinkIds() const;  // nodes no other node reads from
};

struct LoadOptions {
  // "name=value" (a pipeline parameter) or "node.param=value"; the value is YAML.
  std::vector<std::string> overrides{};
  // The name errors use for a pipeline loaded from text.
  std::string displayName = "<string>";
};

// Load and validate; every problem found is reported at once in a PipelineError.
Pipeline loadPipelineFile(const std::filesystem::path& file, const Registry& registry,
                          const LoadOptions& options = {});
Pipeline loadPipelineText(const std::string& yaml, const Registry& registry, const LoadOptions& options = {});

}  // namespace pcflow
