// Node schemas rendered for people and programs: `pcflow describe` (text,
// --json) and the generated node reference docs/nodes.md.
#pragma once
#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

#include "pcflow/graph/registry.hpp"

namespace pcflow {

nlohmann::json describeJson(const NodeSpec& spec);
std::string describeText(const NodeSpec& spec);
// The whole reference, grouped by category, in a stable order; each node
// links to its page, docs/nodes/<Type>.md.
std::string nodeReferenceMarkdown(const Registry& registry);

// What a node's page shows: its example pipeline and the picture it renders.
struct NodeExample {
  std::string file;     // the pipeline, relative to the repository ("docs/examples/KNN.yaml")
  std::string yaml;     // its text
  std::string picture;  // relative to the page ("KNN.png")
  std::string caption;  // the pipeline's description
  std::string command = {};  // how to run it, when more than `pcflow run FILE`
};
// docs/nodes/<Type>.md: summary, picture, example, then the reference.
std::string nodePageMarkdown(const NodeSpec& spec, const NodeExample& example);

}  // namespace pcflow
