// A loaded pipeline written back out: the canonical YAML of `pcflow fmt`, and
// pictures of the DAG for `pcflow graph` (Graphviz dot, Mermaid).
#pragma once
#include <map>
#include <string>

#include "pcflow/graph/pipeline.hpp"

namespace pcflow {

// One canonical form: the version key, name, description, params, then the
// nodes in file order, each with type, in and params as written (before
// ${} substitution). Full-line comments are kept above the parameter or node
// that follows them; comments inside a node's body move above the next node.
std::string formatPipeline(const Pipeline& pipeline);

// How `pcflow graph --explain` marks a node: a fill colour and a line of
// text (e.g. "hit (disk), 0.01 s").
struct NodeDecoration {
  std::string fill;  // a Graphviz colour, e.g. "#c8e6c9"
  std::string note;
};

std::string pipelineToDot(const Pipeline& pipeline, const std::map<std::string, NodeDecoration>& decorations = {});
std::string pipelineToMermaid(const Pipeline& pipeline);

}  // namespace pcflow
