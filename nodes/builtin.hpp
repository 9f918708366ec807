// Registers every node type pcflow ships. Explicit, not static-initializer
// registration: that silently drops nodes living in a static library.
#pragma once
#include "pcflow/graph/registry.hpp"

namespace pcflow {

void registerBuiltinNodes(Registry& registry);

}  // namespace pcflow
