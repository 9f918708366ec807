// graph/pipeline_format.hpp: `pcflow fmt` writes one canonical form that
// reloads to the same pipeline, and `pcflow graph` draws every node and wire.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "graph/graph_test_nodes.hpp"
#include "pcflow/graph/pipeline_format.hpp"

using namespace pcflow;

namespace {

const Registry& registry() {
  static const Registry instance = graph_test::graphTestRegistry();
  return instance;
}

// Valid, but written every which way: flow and block styles, keys out of
// order, odd spacing, comments everywhere, references inside text and lists.
const std::string kMessy = R"(# pipeline header
# second header line
pcflow:   1
name:   "messy demo"
description: normals, with comments
params:
  # neighbors per point
  k: {default: 12, doc: "neighbors, per point"}
  name: {default: run}
  label: { default: "a, b" }
  size: { default: [1,  2, 3] }
  free: { doc: set on the command line }
nodes:
  # the source
  src:
    params: {n: "${k}", center: "${size}", shape: torus}
    type: Source
  out: { type: Sink, in: { points: est }, params: { label: "out/${name}-k${k}.ply" } }
  est: {type: Estimate, in: {points: src}, params: {radius: 2 spacing, k: "${k}"}, doc: "estimate: normals"}
  other:
    type: Sink
    in:
      points: src
    # inside a node
    params:
      label: "${label}"
  join: { type: Merge, in: { clouds: [src, est] } }
  split: {type: Split, in: {points: join}}
  nb: {type: Neighborhood, in: {points: split.points}, params: {k: 4}}
  free: { type: Sink, in: { points: split.points }, params: { label: "${free}" } }
# trailing comment
)";

LoadOptions withFree() {
  LoadOptions options;
  options.overrides = {"free=given"};
  return options;
}

std::vector<std::string> wiresOf(const PipelineNode& node) {
  std::vector<std::string> wires;
  for (const auto& [port, list] : node.inputs)
    for (const auto& wire : list) wires.push_back(port + "<-" + wire.node + "." + wire.port);
  return wires;
}

}  // namespace

TEST_CASE("fmt: the canonical form is valid YAML, stable, and reloads to the same pipeline", "[graph]") {
  const Pipeline original = loadPipelineText(kMessy, registry(), withFree());
  const std::string once = formatPipeline(original);
  INFO(once);
  // references stay quoted: `{ n: ${k} }` would not parse
  REQUIRE_NOTHROW(YAML::Load(once));
  const Pipeline reloaded = loadPipelineText(once, registry(), withFree());
  CHECK(formatPipeline(reloaded) == once);

  CHECK(reloaded.name == original.name);
  CHECK(reloaded.description == original.description);
  CHECK(reloaded.fileOrder == original.fileOrder);
  REQUIRE(reloaded.params.size() == original.params.size());
  for (std::size_t i = 0; i < original.params.size(); ++i) {
    INFO(original.params[i].name);
    CHECK(reloaded.params[i].name == original.params[i].name);
    CHECK(reloaded.params[i].defaultText == original.params[i].defaultText);
    CHECK(reloaded.params[i].doc == original.params[i].doc);
  }
  REQUIRE(reloaded.nodes.size() == original.nodes.size());
  for (const auto& node : original.nodes) {
    INFO(node.id);
    const PipelineNode& again = reloaded.node(node.id);
    CHECK(again.spec().type() == node.spec().type());
    CHECK(again.params == node.params);
    CHECK(again.writtenParams == node.writtenParams);
    CHECK(wiresOf(again) == wiresOf(node));
    CHECK(again.doc == node.doc);
  }
}

TEST_CASE("fmt: values that need quotes inside { } keep them", "[graph]") {
  const std::string formatted = formatPipeline(loadPipelineText(kMessy, registry(), withFree()));
  CHECK_THAT(formatted, Catch::Contains("params: { n: \"${k}\", center: \"${size}\", shape: torus }"));
  CHECK_THAT(formatted, Catch::Contains("params: { label: \"out/${name}-k${k}.ply\" }"));
  CHECK_THAT(formatted, Catch::Contains("k: { default: 12, doc: \"neighbors, per point\" }"));
  CHECK_THAT(formatted, Catch::Contains("label: { default: \"a, b\" }"));
  CHECK_THAT(formatted, Catch::Contains("size: { default: [1, 2, 3] }"));
  CHECK_THAT(formatted, Catch::Contains("doc: \"estimate: normals\""));
  // the values themselves survive: the substituted label is the same text
  const Pipeline reloaded = loadPipelineText(formatted, registry(), withFree());
  CHECK(std::get<std::string>(reloaded.node("other").params.at("label")) == "a, b");
  CHECK(std::get<std::string>(reloaded.node("out").params.at("label")) == "out/run-k12.ply");
  CHECK(reloaded.params.front().doc == "neighbors, per point");
}

TEST_CASE("fmt: every full-line comment is kept, in order", "[graph]") {
  const std::string formatted = formatPipeline(loadPipelineText(kMessy, registry(), withFree()));
  std::size_t last = 0;
  for (const char* comment : {"# pipeline header", "# second header line", "# neighbors per point", "# the source",
                              "# inside a node", "# trailing comment"}) {
    INFO(comment);
    const std::size_t at = formatted.find(comment);
    REQUIRE(at != std::string::npos);
    CHECK(at >= last);
    last = at;
  }
  // the header stays above the version key, a node's comment right above it
  CHECK_THAT(formatted, Catch::StartsWith("# pipeline header\n# second header line\npcflow: 1\n"));
  CHECK_THAT(formatted, Catch::Contains("  # the source\n  src:\n"));
  CHECK_THAT(formatted, Catch::Contains("  # neighbors per point\n  k: {"));
  CHECK_THAT(formatted, Catch::EndsWith("# trailing comment\n"));
}

TEST_CASE("fmt: the canonical layout", "[graph]") {
  const Pipeline pipeline = loadPipelineText(R"(nodes:
  b: {params: {k: 4}, in: {points: a}, type: Neighborhood}
  a: {type: Source}
pcflow: 1
params:
  k: {doc: per point, default: 4}
)",
                                             registry());
  // version, name, params, then nodes in file order: type, in, params
  CHECK(formatPipeline(pipeline) ==
        "pcflow: 1\n"
        "params:\n"
        "  k: { default: 4, doc: per point }\n"
        "nodes:\n"
        "  b:\n"
        "    type: Neighborhood\n"
        "    in: { points: a }\n"
        "    params: { k: 4 }\n"
        "  a:\n"
        "    type: Source\n");
}

TEST_CASE("graph: dot and mermaid show every node and every wire", "[graph]") {
  const Pipeline pipeline = loadPipelineText(kMessy, registry(), withFree());
  const std::string dot = pipelineToDot(pipeline);
  const std::string mermaid = pipelineToMermaid(pipeline);
  CHECK_THAT(dot, Catch::StartsWith("digraph \"messy demo\" {\n"));
  CHECK_THAT(mermaid, Catch::StartsWith("flowchart LR\n"));
  std::size_t wires = 0;
  // Mermaid ids are n<position>: node ids may hold '-' or be Mermaid keywords
  auto mermaidId = [&](const std::string& id) {
    for (std::size_t i = 0; i < pipeline.nodes.size(); ++i)
      if (pipeline.nodes[i].id == id) return "n" + std::to_string(i);
    return std::string("?");
  };
  for (const auto& node : pipeline.nodes) {
    INFO(node.id);
    CHECK_THAT(dot, Catch::Contains("  \"" + node.id + "\" [label=\"" + node.id + "\\n" + node.spec().type()));
    CHECK_THAT(mermaid, Catch::Contains("  " + mermaidId(node.id) + "[\"" + node.id + "<br/>" + node.spec().type()));
    for (const auto& [port, list] : node.inputs)
      for (const auto& wire : list) {
        ++wires;
        const std::string label = wire.port == port ? port : wire.port + " -> " + port;
        CHECK_THAT(dot, Catch::Contains("  \"" + wire.node + "\" -> \"" + node.id + "\" [label=\"" + label + "\"];"));
        CHECK_THAT(mermaid, Catch::Contains("  " + mermaidId(wire.node) + " -->|" + label + "| " + mermaidId(node.id) + "\n"));
      }
  }
  CHECK(wires == 8);
  // one line per node and per wire, nothing else drawn
  auto count = [](const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count(dot, "\" -> \"") == wires);
  CHECK(count(dot, " [label=\"") == pipeline.nodes.size() + wires);
  CHECK(count(mermaid, " -->|") == wires);
  // the labels show the parameters as written
  CHECK_THAT(dot, Catch::Contains("\\nradius=2 spacing"));
  CHECK_THAT(mermaid, Catch::Contains("<br/>k=4"));
}

TEST_CASE("graph: quotes in names and labels are escaped", "[graph]") {
  const Pipeline pipeline = loadPipelineText(R"(pcflow: 1
name: 'say "hi"'
nodes:
  a: { type: Source }
  b: { type: Sink, in: { points: a }, params: { label: 'a "quoted" label' } }
)",
                                             registry());
  CHECK_THAT(pipelineToDot(pipeline), Catch::StartsWith("digraph \"say \\\"hi\\\"\" {"));
  CHECK_THAT(pipelineToDot(pipeline), Catch::Contains("label=a \\\"quoted\\\" label"));
  CHECK_THAT(pipelineToMermaid(pipeline), Catch::Contains("label=a #quot;quoted#quot; label"));
  CHECK(pipelineToMermaid(pipeline).find("\"quoted\"") == std::string::npos);
}
