#include "pcflow/graph/node_context.hpp"

#include <algorithm>
#include <stdexcept>

namespace pcflow {

NodeContext::NodeContext(std::string nodeId, const NodeSpec& spec, const ParamValues& params,
                         std::map<std::string, std::vector<Value>, std::less<>> inputs, NodeHooks& hooks,
                         Producers producers)
    : nodeId_(std::move(nodeId)),
      spec_(spec),
      params_(params),
      inputs_(std::move(inputs)),
      hooks_(hooks),
      producers_(std::move(producers)) {}

bool NodeContext::has(std::string_view port) const {
  auto found = inputs_.find(port);
  return found != inputs_.end() && !found->second.empty();
}

const std::vector<Value>& NodeContext::inputs(std::string_view port) const {
  auto found = inputs_.find(port);
  if (found == inputs_.end())
    throw std::logic_error(spec_.type() + " has no input '" + std::string(port) + "'");
  return found->second;
}

const Value& NodeContext::input(std::string_view port) const {
  const auto& values = inputs(port);
  if (values.empty()) throw std::logic_error("input '" + std::string(port) + "' is not wired");
  return values.front();
}

const PortSpec* NodeContext::producer(std::string_view port, std::size_t wire) const {
  auto found = producers_.find(port);
  return found == producers_.end() || wire >= found->second.size() ? nullptr : found->second[wire];
}

bool NodeContext::hasParam(std::string_view name) const { return params_.find(name) != params_.end(); }

const ParamValue& NodeContext::param(std::string_view name) const {
  auto found = params_.find(name);
  if (found == params_.end())
    throw std::logic_error(spec_.type() + ": parameter '" + std::string(name) + "' is not set");
  return found->second;
}

template <class T>
const T& NodeContext::typed(std::string_view name, const char* kind) const {
  const T* value = std::get_if<T>(&param(name));
  if (!value)
    throw std::logic_error(spec_.type() + ": parameter '" + std::string(name) + "' is not " + kind);
  return *value;
}

std::int64_t NodeContext::integer(std::string_view name) const {
  return typed<std::int64_t>(name, "an integer");
}
std::size_t NodeContext::count(std::string_view name) const {
  const std::int64_t value = integer(name);
  if (value < 0) throw std::logic_error(spec_.type() + ": parameter '" + std::string(name) + "' is negative");
  return static_cast<std::size_t>(value);
}
double NodeContext::real(std::string_view name) const { return typed<double>(name, "a real"); }
bool NodeContext::boolean(std::string_view name) const { return typed<bool>(name, "a boolean"); }
const std::string& NodeContext::text(std::string_view name) const { return typed<std::string>(name, "text"); }
Length NodeContext::length(std::string_view name) const { return typed<Length>(name, "a length"); }
const std::vector<double>& NodeContext::reals(std::string_view name) const {
  return typed<std::vector<double>>(name, "a list of reals");
}
const std::vector<std::int64_t>& NodeContext::integers(std::string_view name) const {
  return typed<std::vector<std::int64_t>>(name, "a list of integers");
}
const std::vector<std::string>& NodeContext::texts(std::string_view name) const {
  return typed<std::vector<std::string>>(name, "a list of texts");
}

bool NodeContext::wants(std::string_view port) const {
  return !wanted_ || std::find(wanted_->begin(), wanted_->end(), port) != wanted_->end();
}

void NodeContext::set(std::string_view port, Value value) {
  const PortSpec* spec = spec_.findOutput(port);
  if (!spec) throw std::logic_error(spec_.type() + " has no output '" + std::string(port) + "'");
  if (value.typeName() != spec->type->name())
    throw std::logic_error(spec_.type() + ": output '" + std::string(port) + "' is a " + spec->typeName() +
                           ", not a " + std::string(value.typeName()));
  outputs_[std::string(port)] = std::move(value);
}

ProgressFn NodeContext::progress(std::size_t total, double from, double to) {
  auto done = std::make_shared<std::atomic<std::size_t>>(0);
  counters_.push_back(done);
  NodeHooks* hooks = &hooks_;
  const double scale = total ? (to - from) / static_cast<double>(total) : 0.0;
  return [hooks, done, scale, from](std::size_t items) {
    if (hooks->cancelled()) throw Cancelled();
    const std::size_t now = done->fetch_add(items, std::memory_order_relaxed) + items;
    hooks->progress(from + scale * static_cast<double>(now));
  };
}

void NodeContext::throwIfCancelled() const {
  if (hooks_.cancelled()) throw Cancelled();
}

void NodeContext::note(const std::string& key, const std::string& value) {
  const std::pair<std::string, std::string> fact(key, value);
  if (std::find(notes_.begin(), notes_.end(), fact) == notes_.end()) notes_.push_back(fact);
}

void NodeContext::warn(const std::string& message) { hooks_.warn(message); }

void NodeContext::wrote(CommittedFile file) { files_.push_back(std::move(file)); }

}  // namespace pcflow
