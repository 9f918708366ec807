// graph/schema_docs.hpp: `pcflow describe` (text and JSON) and the generated
// node reference list every port and every parameter with its default.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "graph/graph_test_nodes.hpp"
#include "pcflow/graph/schema_docs.hpp"
#include "pcflow/nodes/builtin.hpp"

using namespace pcflow;

namespace {

Registry everything() {
  Registry registry = graph_test::graphTestRegistry();
  registerBuiltinNodes(registry);
  return registry;
}

}  // namespace

TEST_CASE("describeJson: every parameter with its type, default or required flag", "[graph]") {
  const Registry registry = everything();
  for (const auto& name : registry.typeNames()) {
    INFO(name);
    const NodeSpec& spec = registry.find(name)->spec;
    const nlohmann::json json = describeJson(spec);
    CHECK(json["type"] == name);
    CHECK(json["version"] == spec.implementationVersion());
    REQUIRE(json["params"].size() == spec.params().size());
    for (std::size_t i = 0; i < spec.params().size(); ++i) {
      const Param& param = spec.params()[i];
      const nlohmann::json& entry = json["params"][i];
      INFO(param.name());
      CHECK(entry["name"] == param.name());
      CHECK(entry["type"] == param.typeDescription());
      CHECK(entry["required"] == param.required());
      if (param.defaultValue())
        CHECK(entry["default"] == param.toJson(*param.defaultValue()));
      else
        CHECK_FALSE(entry.contains("default"));
    }
    CHECK(json["inputs"].size() == spec.inputs().size());
    CHECK(json["outputs"].size() == spec.outputs().size());
  }
}

TEST_CASE("describeJson: defaults in their canonical form, ports with their columns", "[graph]") {
  const Registry registry = graph_test::graphTestRegistry();
  const nlohmann::json estimate = describeJson(registry.find("Estimate")->spec);
  CHECK(estimate["category"] == "frames");
  CHECK(estimate["params"][0] == nlohmann::json{{"name", "radius"},
                                                {"type", "length in (0, inf) (N | N spacing | N diagonal | auto)"},
                                                {"required", false},
                                                {"default", "auto"},
                                                {"auto", "the k-th neighbor's distance"}});
  CHECK(estimate["params"][1]["default"] == 8);
  CHECK(estimate["params"][2]["default"] == false);
  CHECK(estimate["outputs"][0]["adds_columns"] == nlohmann::json::array({"normal"}));
  CHECK(describeJson(registry.find("Source")->spec)["params"][3]["default"] == nlohmann::json::array({0, 0, 0}));
  CHECK(describeJson(registry.find("Source")->spec)["params"][2]["choices"] ==
        nlohmann::json::array({"sphere", "torus", "plane"}));
  const nlohmann::json oriented = describeJson(registry.find("Oriented")->spec);
  CHECK(oriented["inputs"][0]["needs_columns"] == nlohmann::json::array({"normal"}));
  const nlohmann::json sink = describeJson(registry.find("Sink")->spec);
  CHECK(sink["params"][0]["required"] == true);
  CHECK(sink["params"][0]["doc"] == "what to call it");
  CHECK(describeJson(registry.find("Merge")->spec)["inputs"][0]["multiple"] == true);
}

TEST_CASE("describe and the node reference show which column is the status of which", "[graph]") {
  const Registry registry = everything();
  const NodeSpec& pca = registry.find("PCAFrame")->spec;
  CHECK(describeJson(pca)["outputs"][0]["status_columns"] ==
        nlohmann::json::array({{{"column", "frame_status"}, {"of", {"normal", "surface_variation"}}}}));
  CHECK_THAT(describeText(pca), Catch::Contains("adds [normal, surface_variation, frame_status] "
                                                "(frame_status grades normal, surface_variation)"));
  CHECK_THAT(nodeReferenceMarkdown(registry),
             Catch::Contains("(`curvature_status` grades `kmin`, `kmax`, `mean_curvature`, `gauss_curvature`, `dmin`, "
                             "`dmax`, `normal`)"));
  CHECK_FALSE(describeJson(registry.find("KNN")->spec)["outputs"][0].contains("status_columns"));
}

TEST_CASE("describeText: a line per parameter with its default", "[graph]") {
  const Registry registry = graph_test::graphTestRegistry();
  const std::string estimate = describeText(registry.find("Estimate")->spec);
  CHECK_THAT(estimate, Catch::StartsWith("Estimate — adds normals\n"));
  CHECK_THAT(estimate, Catch::Contains("  radius = auto   length in (0, inf)"));
  CHECK_THAT(estimate, Catch::Contains("      auto: the k-th neighbor's distance"));
  CHECK_THAT(estimate, Catch::Contains("  k = 8   integer in [3, 64]"));
  CHECK_THAT(estimate, Catch::Contains("  robust = false   boolean"));
  CHECK_THAT(estimate, Catch::Contains("  points (PointCloud) adds [normal]"));
  CHECK_THAT(describeText(registry.find("Sink")->spec), Catch::Contains("  label = (required)   text"));
  CHECK_THAT(describeText(registry.find("Source")->spec), Catch::Contains("  center = [0, 0, 0]   list of 3 of reals"));
  CHECK_THAT(describeText(registry.find("Merge")->spec), Catch::Contains("  clouds (PointCloud, list)"));
}

TEST_CASE("nodeReferenceMarkdown: every node and every parameter with its default", "[graph]") {
  const Registry registry = everything();
  const std::string markdown = nodeReferenceMarkdown(registry);
  for (const auto& name : registry.typeNames()) {
    INFO(name);
    const NodeSpec& spec = registry.find(name)->spec;
    CHECK_THAT(markdown, Catch::Contains("\n### " + name + "\n"));
    for (const auto& param : spec.params()) {
      INFO(param.name());
      const std::string shown = param.defaultValue() ? param.toText(*param.defaultValue())
                                                     : param.required() ? "(required)" : "(unset)";
      // `| name | type | `default` |` on one row; '|' inside cells is escaped
      std::string cell;
      for (char c : shown) cell += c == '|' ? std::string("\\|") : std::string(1, c);
      CHECK_THAT(markdown, Catch::Contains("| `" + param.name() + "` | "));
      CHECK_THAT(markdown, Catch::Contains(" | `" + cell + "` | "));
    }
  }
  // categories in the documented order, unknown ones under Other
  const auto at = [&](const std::string& heading) { return markdown.find("\n## " + heading + "\n"); };
  CHECK(at("Sources") < at("Neighborhoods"));
  CHECK(at("Neighborhoods") < at("Frames and normals"));
  CHECK(at("Frames and normals") < at("Evaluation"));
  CHECK(at("Evaluation") < at("Sinks"));
  CHECK(at("Sinks") < at("Other"));
  CHECK(at("Other") != std::string::npos);
  // a choice's type has '|' in it: escaped so the table keeps its columns
  CHECK_THAT(markdown, Catch::Contains("| `shape` | one of sphere \\| torus \\| plane | `sphere` |"));
}
