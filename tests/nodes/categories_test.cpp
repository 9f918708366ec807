// The node reference's categories say what a node is: a source reads nothing.
#include <catch2/catch.hpp>

#include "pcflow/graph/registry.hpp"
#include "pcflow/nodes/builtin.hpp"

using namespace pcflow;

TEST_CASE("a node filed under sources has no required input: AddNoise and AttachColumns are not sources", "[nodes]") {
  Registry registry;
  registerBuiltinNodes(registry);
  for (const auto& name : registry.typeNames()) {
    const NodeSpec& spec = registry.find(name)->spec;
    bool readsInput = false;
    for (const auto& input : spec.inputs()) readsInput = readsInput || !input.options.optional;
    INFO(name << " is filed under " << spec.categoryName());
    if (spec.categoryName() == "sources") CHECK_FALSE(readsInput);
    // AddNoise and AttachColumns perturb or extend a cloud they are given
    if (name == "AddNoise" || name == "AttachColumns") CHECK(spec.categoryName() == "attributes");
  }
}
