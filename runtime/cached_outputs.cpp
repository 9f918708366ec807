#include "pcflow/runtime/cached_outputs.hpp"

#include <stdexcept>

namespace pcflow {

void CachedOutputs::set(const std::string& port, Value value, const Digest& digest) {
  ports_[port] = {&value.type(), digest, value.byteSize()};
  std::lock_guard lock(mutex_);
  values_[port] = std::move(value);
}

void CachedOutputs::setStored(const std::string& port, const OutputInfo& info) { ports_[port] = info; }

const OutputInfo& CachedOutputs::info(std::string_view port) const {
  auto found = ports_.find(port);
  if (found == ports_.end()) throw std::out_of_range("no output '" + std::string(port) + "' is cached");
  return found->second;
}

Value CachedOutputs::value(std::string_view port) const {
  const OutputInfo& known = info(port);
  std::lock_guard lock(mutex_);
  if (auto found = values_.find(port); found != values_.end()) return found->second;
  if (!loader_) throw std::logic_error("output '" + std::string(port) + "' has no value and no store");
  Value loaded = loader_(std::string(port), known);
  values_.emplace(std::string(port), loaded);
  return loaded;
}

std::size_t CachedOutputs::byteSize() const {
  std::size_t bytes = 0;
  for (const auto& [port, info] : ports_) bytes += info.bytes;
  return bytes;
}

}  // namespace pcflow
