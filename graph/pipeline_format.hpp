// A loaded pipeline written back out: the canonical YAML of `pcflow fmt`, and
// pictures of the DAG for `pcflow graph` (Graphviz dot, Mermaid).
#pragma once
#include <string>

#include "pcflow/graph/pipeline.hpp"

namespace pcflow {

// One canonical form: the version key, name, description, params, then the
// nodes in file order, each with type, in and params as written (before
// ${} substitution). Full-line comments are kept above the parameter or node
// that follows them; comments inside a node's body move above the next node.
std::string formatPipeline(const Pipeline& pipeline);

std::string pipelineToDot(const Pipeline& pipeline);
std::string pipelineToMermaid(const Pipeline& pipeline);

}  // namespace pcflow
