// Node schemas rendered for people and programs: `pcflow describe` (text,
// --json) and the generated node reference docs/nodes.md.
#pragma once
#include <nlohmann/json.hpp>

#include <string>

#include "pcflow/graph/registry.hpp"

namespace pcflow {

nlohmann::json describeJson(const NodeSpec& spec);
std::string describeText(const NodeSpec& spec);
// The whole reference, grouped by category, in a stable order.
std::string nodeReferenceMarkdown(const Registry& registry);

}  // namespace pcflow
