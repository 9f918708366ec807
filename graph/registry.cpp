#include "pcflow/graph/registry.hpp"

#include <cctype>
#include <stdexcept>

#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/graph/trajectory.hpp"

namespace pcflow {

Registry::Registry() {
  addValueType(typeOf<PointCloud>());
  addValueType(typeOf<Neighbors>());
  addValueType(typeOf<Frames>());
  addValueType(typeOf<Mesh>());
  addValueType(typeOf<Table>());
  addValueType(typeOf<Trajectory>());
}

static bool isIdentifier(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

static void checkSpec(const NodeSpec& spec) {
  auto fail = [&](const std::string& message) { throw std::logic_error("node type " + spec.type() + ": " + message); };
  if (!isIdentifier(spec.type())) fail("the type name must be an identifier");
  if (spec.implementationVersion() < 1) fail("version must be at least 1");
  for (const auto& param : spec.params())
    if (!isIdentifier(param.name())) fail("parameter name '" + param.name() + "' must be an identifier");
  for (const auto* ports : {&spec.inputs(), &spec.outputs()})
    for (const auto& port : *ports) {
      if (!isIdentifier(port.name)) fail("port name '" + port.name + "' must be an identifier");
      if (!port.carriesColumns() && (!port.options.needs.empty() || !port.options.adds.empty()))
        fail("port '" + port.name + "' is not a PointCloud or a Mesh: it cannot need or add columns");
    }
  for (const auto& output : spec.outputs())
    if (!output.options.passes.empty() && !spec.findInput(output.options.passes))
      fail("output '" + output.name + "' passes unknown input '" + output.options.passes + "'");
}

void Registry::add(NodeSpec spec, RunFn run) {
  checkSpec(spec);
  if (!run) throw std::logic_error("node type " + spec.type() + ": no run function");
  if (nodes_.count(spec.type())) throw std::logic_error("node type " + spec.type() + " is already registered");
  for (const auto* ports : {&spec.inputs(), &spec.outputs()})
    for (const auto& port : *ports) addValueType(*port.type);
  std::string type = spec.type();
  nodes_.emplace(std::move(type), std::make_unique<NodeType>(NodeType{std::move(spec), std::move(run)}));
}

const NodeType* Registry::find(std::string_view type) const {
  auto found = nodes_.find(type);
  return found == nodes_.end() ? nullptr : found->second.get();
}

std::vector<std::string> Registry::typeNames() const {
  std::vector<std::string> names;
  for (const auto& [name, type] : nodes_) names.push_back(name);
  return names;
}

void Registry::addValueType(const TypeInfo& type) {
  auto [at, inserted] = valueTypes_.emplace(std::string(type.name()), &type);
  if (!inserted && at->second != &type)
    throw std::logic_error("value type " + std::string(type.name()) + " has two different definitions");
}

const TypeInfo* Registry::findValueType(std::string_view name) const {
  auto found = valueTypes_.find(name);
  return found == valueTypes_.end() ? nullptr : found->second;
}

}  // namespace pcflow
