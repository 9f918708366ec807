// graph/registry.hpp and node_spec.hpp: what a node schema may declare, and
// what the registry refuses before a pipeline ever sees it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/registry.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/builtin.hpp"

using namespace pcflow;

namespace {

void noRun(NodeContext&) {}

NodeSpec minimal(std::string type) {
  return NodeSpec(std::move(type), "test").output("points", typeOf<PointCloud>());
}

// A value type a host application brings, with the name of a built-in one
// when asked.
class HostType final : public TypeInfo {
 public:
  explicit HostType(std::string name) : name_(std::move(name)) {}
  std::string_view name() const override { return name_; }
  Digest digest(const void*) const override { return {}; }
  void serialize(const void*, ByteWriter&) const override {}
  std::shared_ptr<const void> deserialize(ByteReader&) const override { return nullptr; }
  nlohmann::json summary(const void*) const override { return {}; }
  CompareReport compare(const void*, const void*, const CompareTolerance&) const override { return {}; }
  std::size_t byteSize(const void*) const override { return 0; }

 private:
  std::string name_;
};

}  // namespace

TEST_CASE("Registry: knows the built-in value types and no node types at first", "[graph]") {
  const Registry registry;
  for (const char* name : {"PointCloud", "Neighbors", "Frames", "Mesh", "Table", "Trajectory"}) {
    INFO(name);
    REQUIRE(registry.findValueType(name) != nullptr);
    CHECK(registry.findValueType(name)->name() == name);
  }
  CHECK(registry.findValueType("Voxels") == nullptr);
  CHECK(registry.typeNames().empty());
  CHECK(registry.find("KNN") == nullptr);
  // the registry holds the one TypeInfo of each type
  CHECK(registry.findValueType("PointCloud") == &typeOf<PointCloud>());
  CHECK(registry.findValueType("Mesh") == &typeOf<Mesh>());
}

TEST_CASE("Registry: node types are found by name and listed sorted", "[graph]") {
  Registry registry;
  registry.add(minimal("Zeta"), noRun);
  registry.add(minimal("Alpha"), noRun);
  registry.add(minimal("Mid"), noRun);
  CHECK(registry.typeNames() == std::vector<std::string>{"Alpha", "Mid", "Zeta"});
  REQUIRE(registry.find("Mid") != nullptr);
  CHECK(registry.find("Mid")->spec.type() == "Mid");
  CHECK(registry.find("mid") == nullptr);  // names are case-sensitive
  CHECK_THROWS_WITH(registry.add(minimal("Mid"), noRun), "node type Mid is already registered");
}

TEST_CASE("Registry: schemas that contradict themselves are refused", "[graph]") {
  Registry registry;
  CHECK_THROWS_WITH(registry.add(minimal("Bad Name"), noRun), Catch::Contains("must be an identifier"));
  CHECK_THROWS_WITH(registry.add(minimal("1st"), noRun), Catch::Contains("must be an identifier"));
  CHECK_THROWS_WITH(registry.add(minimal("Old").version(0), noRun), Catch::Contains("version must be at least 1"));
  CHECK_THROWS_WITH(registry.add(minimal("P").param(Param::integer("my-k").def(1)), noRun),
                    Catch::Contains("parameter name 'my-k' must be an identifier"));
  CHECK_THROWS_WITH(registry.add(NodeSpec("Port", "x").output("out put", typeOf<PointCloud>()), noRun),
                    Catch::Contains("port name 'out put' must be an identifier"));
  CHECK_THROWS_WITH(
      registry.add(NodeSpec("Needs", "x").input("neighbors", typeOf<Neighbors>(), {.needs = {"normal"}}), noRun),
      "node type Needs: port 'neighbors' is not a PointCloud or a Mesh: it cannot need or add columns");
  CHECK_THROWS_WITH(registry.add(NodeSpec("Adds", "x").output("table", typeOf<Table>(), {.adds = {"x"}}), noRun),
                    Catch::Contains("cannot need or add columns"));
  CHECK_THROWS_WITH(
      registry.add(NodeSpec("Passes", "x").input("points", typeOf<PointCloud>())
                       .output("points", typeOf<PointCloud>(), {.passes = "cloud"}),
                   noRun),
      Catch::Contains("output 'points' passes unknown input 'cloud'"));
  // a status role speaks of columns the output adds
  CHECK_THROWS_WITH(NodeSpec("Status", "x").output("points", typeOf<PointCloud>(),
                                                   {.adds = {"normal"}, .status = {{.column = "fit", .of = {"normal"}}}}),
                    "Status: output 'points' declares a status role for column 'fit', which it does not add");
  CHECK_THROWS_WITH(NodeSpec("Status", "x").output("points", typeOf<PointCloud>(),
                                                   {.adds = {"fit"}, .status = {{.column = "fit", .of = {"normal"}}}}),
                    Catch::Contains("column 'normal', which it does not add"));
  CHECK_THROWS_WITH(registry.add(minimal("NoRun"), RunFn{}), "node type NoRun: no run function");
  // nothing half-registered
  CHECK(registry.typeNames().empty());
}

TEST_CASE("Registry: a Mesh port needs and adds vertex columns", "[graph]") {
  Registry registry;
  CHECK_NOTHROW(registry.add(NodeSpec("MeshNeeds", "x").input("mesh", typeOf<Mesh>(), {.needs = {"normal"}}), noRun));
  CHECK_NOTHROW(registry.add(NodeSpec("MeshAdds", "x").output("mesh", typeOf<Mesh>(), {.adds = {"quality"}}), noRun));
}

TEST_CASE("NodeSpec: duplicate ports and parameters are schema bugs", "[graph]") {
  NodeSpec spec("Dup", "x");
  spec.input("points", typeOf<PointCloud>()).output("points", typeOf<PointCloud>()).param(Param::integer("k").def(1));
  CHECK_THROWS_WITH(spec.input("points", typeOf<PointCloud>()), "Dup: duplicate input 'points'");
  CHECK_THROWS_WITH(spec.output("points", typeOf<Neighbors>()), "Dup: duplicate output 'points'");
  CHECK_THROWS_WITH(spec.param(Param::real("k").def(1.0)), "Dup: duplicate parameter 'k'");
  // param() completes text defaults, so a bad one fails at declaration
  CHECK_THROWS_WITH(spec.param(Param::length("radius").def("auto")), Catch::Contains("bad default 'auto'"));
  spec.param(Param::length("sigma").def("auto").allowAuto("rule"));
  REQUIRE(spec.findParam("sigma")->defaultValue().has_value());
  CHECK(std::get<Length>(*spec.findParam("sigma")->defaultValue()).unit == LengthUnit::automatic);
}

TEST_CASE("NodeSpec: lookups, sinks, determinism and pass-through inputs", "[graph]") {
  NodeSpec spec = NodeSpec("Frames", "x")
                      .input("points", typeOf<PointCloud>())
                      .input("neighbors", typeOf<Neighbors>(), {.optional = true})
                      .output("points", typeOf<PointCloud>(), {.adds = {"normal"}})
                      .output("frames", typeOf<Frames>())
                      .output("copy", typeOf<PointCloud>(), {.passes = "points"})
                      .param(Param::integer("k").def(3))
                      .probeColumns("copy", [](const ParamValues&, const auto& passed) { return passed; });
  CHECK(spec.inputNames() == std::vector<std::string>{"points", "neighbors"});
  CHECK(spec.outputNames() == std::vector<std::string>{"points", "frames", "copy"});
  CHECK(spec.paramNames() == std::vector<std::string>{"k"});
  CHECK(spec.findInput("neighbors")->options.optional);
  CHECK(spec.findOutput("nope") == nullptr);
  CHECK(spec.findParam("nope") == nullptr);
  CHECK(spec.findOutput("frames")->typeName() == "Frames");
  // same name and type passes; an explicit `passes` names the input; else none
  CHECK(spec.passedInput(*spec.findOutput("points")) == spec.findInput("points"));
  CHECK(spec.passedInput(*spec.findOutput("copy")) == spec.findInput("points"));
  CHECK(spec.passedInput(*spec.findOutput("frames")) == nullptr);
  CHECK(spec.columnProbe("copy") != nullptr);
  CHECK(spec.columnProbe("points") == nullptr);
  CHECK_FALSE(spec.isSink());
  CHECK(spec.deterministic());
  CHECK_FALSE(NodeSpec("Random", "x").nondeterministic().deterministic());
  CHECK(NodeSpec("Sink", "x").input("points", typeOf<PointCloud>()).isSink());
  CHECK(NodeSpec("Plain", "x").categoryName() == "other");
  CHECK(NodeSpec("Plain", "x").implementationVersion() == 1);
}

TEST_CASE("Registry: a host's value types arrive with its nodes and must not clash", "[graph]") {
  static const HostType host("Voxels");
  Registry registry;
  registry.add(NodeSpec("Voxelize", "x").input("points", typeOf<PointCloud>()).output("voxels", host), noRun);
  CHECK(registry.findValueType("Voxels") == &host);
  // the same instance again is fine; another definition of the name is not
  CHECK_NOTHROW(registry.addValueType(host));
  static const HostType impostor("PointCloud");
  CHECK_THROWS_WITH(registry.addValueType(impostor), "value type PointCloud has two different definitions");
}

TEST_CASE("Registry: the built-in nodes register once", "[graph]") {
  Registry registry;
  registerBuiltinNodes(registry);
  const std::vector<std::string> names = registry.typeNames();
  for (const char* type : {"AddNoise", "AttachColumns", "Compare", "Input", "KNN", "PCAFrame", "ReadPoints", "Sample",
                           "WritePoints", "WriteTable"})
    CHECK(std::find(names.begin(), names.end(), type) != names.end());
  CHECK(std::is_sorted(names.begin(), names.end()));
  CHECK_THROWS_AS(registerBuiltinNodes(registry), std::logic_error);
}
