#include "pcflow/graph/node_spec.hpp"

#include <algorithm>
#include <stdexcept>

#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow {

bool PortSpec::carriesColumns() const {
  return type->name() == typeOf<PointCloud>().name() || type->name() == typeOf<Mesh>().name();
}

NodeSpec::NodeSpec(std::string type, std::string summary)
    : type_(std::move(type)), summary_(std::move(summary)) {}

NodeSpec& NodeSpec::version(int value) {
  version_ = value;
  return *this;
}

NodeSpec& NodeSpec::category(std::string name) {
  category_ = std::move(name);
  return *this;
}

NodeSpec& NodeSpec::input(std::string name, const TypeInfo& type, PortOptions options) {
  if (findInput(name)) throw std::logic_error(type_ + ": duplicate input '" + name + "'");
  inputs_.push_back({std::move(name), &type, std::move(options)});
  return *this;
}

const std::string* PortSpec::statusOf(std::string_view column) const {
  for (const auto& role : options.status)
    if (std::find(role.of.begin(), role.of.end(), column) != role.of.end()) return &role.column;
  return nullptr;
}

NodeSpec& NodeSpec::output(std::string name, const TypeInfo& type, PortOptions options) {
  if (findOutput(name)) throw std::logic_error(type_ + ": duplicate output '" + name + "'");
  // a status role speaks of columns this output writes
  const auto& adds = options.adds;
  for (const auto& role : options.status) {
    std::vector<std::string> named = role.of;
    named.push_back(role.column);
    for (const auto& column : named)
      if (std::find(adds.begin(), adds.end(), column) == adds.end())
        throw std::logic_error(type_ + ": output '" + name + "' declares a status role for column '" + column +
                               "', which it does not add");
  }
  outputs_.push_back({std::move(name), &type, std::move(options)});
  return *this;
}

NodeSpec& NodeSpec::param(Param param) {
  if (findParam(param.name())) throw std::logic_error(type_ + ": duplicate parameter '" + param.name() + "'");
  param.finalize();
  params_.push_back(std::move(param));
  return *this;
}

NodeSpec& NodeSpec::requireAnyInput(std::vector<std::string> names) {
  anyInput_ = std::move(names);
  return *this;
}

NodeSpec& NodeSpec::nondeterministic() {
  deterministic_ = false;
  return *this;
}

NodeSpec& NodeSpec::probeColumns(std::string outputPort, ColumnProbe probe) {
  probes_.emplace_back(std::move(outputPort), std::move(probe));
  return *this;
}

NodeSpec& NodeSpec::doc(std::string markdown) {
  doc_ = std::move(markdown);
  return *this;
}

template <class Items>
static auto findNamed(const Items& items, std::string_view name) -> decltype(&items.front()) {
  for (const auto& item : items)
    if (item.name == name) return &item;
  return nullptr;
}

const PortSpec* NodeSpec::findInput(std::string_view name) const { return findNamed(inputs_, name); }
const PortSpec* NodeSpec::findOutput(std::string_view name) const { return findNamed(outputs_, name); }

const Param* NodeSpec::findParam(std::string_view name) const {
  for (const auto& param : params_)
    if (param.name() == name) return &param;
  return nullptr;
}

std::vector<std::string> NodeSpec::inputNames() const {
  std::vector<std::string> names;
  for (const auto& port : inputs_) names.push_back(port.name);
  return names;
}

std::vector<std::string> NodeSpec::outputNames() const {
  std::vector<std::string> names;
  for (const auto& port : outputs_) names.push_back(port.name);
  return names;
}

std::vector<std::string> NodeSpec::paramNames() const {
  std::vector<std::string> names;
  for (const auto& param : params_) names.push_back(param.name());
  return names;
}

const PortSpec* NodeSpec::passedInput(const PortSpec& output) const {
  if (!output.options.passes.empty()) return findInput(output.options.passes);
  const PortSpec* same = findInput(output.name);
  return same && same->type == output.type ? same : nullptr;
}

const ColumnProbe* NodeSpec::columnProbe(std::string_view outputPort) const {
  for (const auto& [port, probe] : probes_)
    if (port == outputPort) return &probe;
  return nullptr;
}

}  // namespace pcflow
