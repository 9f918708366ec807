#include "pcflow/runtime/cached_outputs.hpp"

namespace pcflow {

std::size_t CachedOutputs::byteSize() const {
  std::size_t bytes = 0;
  for (const auto& [port, value] : values) bytes += value.byteSize();
  return bytes;
}

}  // namespace pcflow
