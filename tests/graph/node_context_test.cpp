// graph/node_context.hpp: what a running node sees of the outputs wired
// into it — the producers' port schemas, or none for a bound value.
#include <catch2/catch.hpp>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/runtime.hpp"

using namespace pcflow;

TEST_CASE("NodeContext: each wired input names the output port that produced it", "[graph]") {
  Registry registry;
  registerBuiltinNodes(registry);
  std::vector<const PortSpec*> seen;
  const TypeInfo& cloud = typeOf<PointCloud>();
  registry.add(NodeSpec("Probe", "test: records its inputs' producers")
                   .input("points", cloud, {.multiple = true})
                   .output("points", cloud, {.passes = "points"}),
               [&seen](NodeContext& context) {
                 for (std::size_t wire = 0; wire < context.inputs("points").size(); ++wire)
                   seen.push_back(context.producer("points", wire));
                 seen.push_back(context.producer("points", context.inputs("points").size()));  // past the last wire
                 context.set("points", context.input("points"));
               });
  const Pipeline pipeline = loadPipelineText(R"(pcflow: 1
nodes:
  sample: { type: Sample, params: { n: 100 } }
  knn: { type: KNN, in: { points: sample } }
  pca: { type: PCAFrame, in: { points: sample, neighbors: knn } }
  bound: { type: Input }
  probe: { type: Probe, in: { points: [pca.points, bound, sample] } }
)",
                                             registry);
  Runtime runtime(registry);
  RunOptions options{.useCache = false};
  options.bindings["bound"] = Value::of(PointCloud(std::vector<Vec3>(100, Vec3(0, 0, 0))));
  const RunResult result = runtime.run(pipeline, options);
  INFO(result.error());
  REQUIRE(result.ok());
  REQUIRE(seen.size() == 4);
  CHECK(seen[0] == registry.find("PCAFrame")->spec.findOutput("points"));
  CHECK(seen[0]->options.adds == std::vector<std::string>{"normal", "surface_variation", "frame_status"});
  CHECK(seen[1] == nullptr);  // a bound value: no node produced it
  CHECK(seen[2] == registry.find("Sample")->spec.findOutput("points"));
  CHECK(seen[3] == nullptr);
}
