// Node types and value types known to a runtime. Built-in nodes are added by
// registerBuiltinNodes() (nodes/builtin.hpp); host applications add their own
// through the same add().
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pcflow/graph/node_context.hpp"
#include "pcflow/graph/node_spec.hpp"

namespace pcflow {

using RunFn = std::function<void(NodeContext&)>;

struct NodeType {
  NodeSpec spec;
  RunFn run;
};

class Registry {
 public:
  Registry();  // knows the built-in value types, no node types

  // Adds a node type; throws std::logic_error on a duplicate name or a
  // schema that contradicts itself.
  void add(NodeSpec spec, RunFn run);
  const NodeType* find(std::string_view type) const;
  std::vector<std::string> typeNames() const;  // sorted

  void addValueType(const TypeInfo& type);
  const TypeInfo* findValueType(std::string_view name) const;

 private:
  std::map<std::string, std::unique_ptr<NodeType>, std::less<>> nodes_;
  std::map<std::string, const TypeInfo*, std::less<>> valueTypes_;
};

}  // namespace pcflow
