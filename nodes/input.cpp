// Input: a point cloud given by the host application (Runtime::run's
// bindings) or on the command line (`pcflow run --input ID=FILE`).
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec inputSpec() {
  return NodeSpec("Input", "A point cloud handed in by the host application or `--input ID=FILE`")
      .category("sources")
      .version(1)
      .output("points", typeOf<PointCloud>(), {.doc = "the bound cloud"})
      .param(Param::texts("columns").def(std::vector<std::string>{})
                 .doc("columns the bound cloud will carry, so the pipeline's wiring can be checked before it runs"))
      .probeColumns("points", [](const ParamValues& params, const auto&) {
        return std::optional(std::get<std::vector<std::string>>(params.at("columns")));
      })
      .doc("The host binds a value to the node's id: `runtime.run(pipeline, {.bindings = {{\"cloud\", "
           "Value::of(cloud)}}})`. A bound cloud must carry the declared `columns`.");
}

static void runInput(NodeContext& context) {
  throw std::runtime_error("no value is bound to this Input; bind one with RunOptions::bindings or `--input " +
                           context.nodeId() + "=FILE`");
}

void addInput(Registry& registry) { registry.add(inputSpec(), runInput); }

}  // namespace pcflow::nodes
