// graph/loader.cpp: one test per validation rule of DESIGN.md "Pipelines",
// each checking where the error points (line:column, 1-based) and its hint.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "graph/graph_test_nodes.hpp"
#include "pcflow/graph/pipeline.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "support/files.hpp"

using namespace pcflow;
using pcflow::graph_test::loadErrors;
using pcflow::graph_test::graphTestRegistry;

namespace {

// A pipeline from its lines: line i of the list is line i + 1 of the file.
std::string yaml(std::initializer_list<std::string> lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

const Registry& registry() {
  static const Registry instance = graphTestRegistry();
  return instance;
}

const Registry& builtins() {
  static const Registry instance = [] {
    Registry r;
    registerBuiltinNodes(r);
    return r;
  }();
  return instance;
}

// The single diagnostic a pipeline raises.
Diagnostic onlyError(const std::string& text, const Registry& types = registry(), const LoadOptions& options = {}) {
  const std::vector<Diagnostic> errors = loadErrors(text, types, options);
  INFO(PipelineError(errors).what());
  REQUIRE(errors.size() == 1);
  return errors.front();
}

void checkAt(const Diagnostic& error, int line, int column) {
  INFO(error.text());
  CHECK(error.where.file == "<string>");
  CHECK(error.where.line == line);
  CHECK(error.where.column == column);
}

}  // namespace

// ---- YAML syntax and the file's shape ---------------------------------------

TEST_CASE("loader: malformed YAML is one error at the parser's position", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source",
      "  b: { type: Sink, in: { points: a } }",
  }));
  CHECK_THAT(error.message, Catch::StartsWith("invalid YAML:"));
  CHECK(error.hint == "check the indentation and the brackets near here");
  // yaml-cpp notices the unclosed '{' at the next entry's ':'
  checkAt(error, 4, 4);
}

TEST_CASE("loader: an unquoted ${ref} inside { } gets the quoting hint", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "params:",
      "  r: { default: 0.1 }",
      "nodes:",
      "  a: { type: Source }",
      "  e: { type: Estimate, in: { points: a }, params: { radius: ${r} } }",
  }));
  CHECK_THAT(error.message, Catch::StartsWith("invalid YAML:"));
  CHECK(error.hint == "inside { } or [ ], quote parameter references: \"${name}\"");
  // yaml-cpp stops at the '{' after '$'
  checkAt(error, 6, 62);
}

TEST_CASE("loader: duplicate keys are errors at the second occurrence, at every level", "[graph]") {
  SECTION("top level") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "name: first",
        "nodes:",
        "  a: { type: Source }",
        "name: second",
    }));
    CHECK(error.message == "duplicate key 'name'");
    CHECK(error.hint == "each key may appear once in a mapping");
    checkAt(error, 5, 1);
  }
  SECTION("inside params") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "nodes:",
        "  a: { type: Source, params: { n: 10, n: 20 } }",
    }));
    CHECK(error.message == "duplicate key 'n'");
    checkAt(error, 3, 39);
  }
  SECTION("inside a node, block style") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "nodes:",
        "  a:",
        "    type: Source",
        "    type: NormalSource",
    }));
    CHECK(error.message == "duplicate key 'type'");
    checkAt(error, 5, 5);
  }
  SECTION("two nodes with one id") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "nodes:",
        "  a: { type: Source }",
        "  a: { type: NormalSource }",
    }));
    CHECK(error.message == "duplicate key 'a'");
    checkAt(error, 4, 3);
  }
  SECTION("equal keys in different mappings are fine") {
    CHECK(loadErrors(yaml({
                         "pcflow: 1",
                         "nodes:",
                         "  a: { type: Source, params: { n: 10 } }",
                         "  b: { type: Source, params: { n: 10 } }",
                     }),
                     registry())
              .empty());
  }
}

TEST_CASE("loader: the version key is required and must be 1", "[graph]") {
  const Diagnostic missing = onlyError(yaml({
      "nodes:",
      "  a: { type: Source }",
  }));
  CHECK(missing.message == "missing the version key `pcflow: 1`");
  CHECK(missing.hint == "add `pcflow: 1` as the first line");
  checkAt(missing, 1, 1);

  const Diagnostic wrong = onlyError(yaml({
      "pcflow: 2",
      "nodes:",
      "  a: { type: Source }",
  }));
  CHECK(wrong.message == "unsupported pipeline format version '2'");
  CHECK(wrong.hint == "this pcflow reads `pcflow: 1`");
  checkAt(wrong, 1, 9);
}

TEST_CASE("loader: unknown top-level keys are errors with a did-you-mean", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "descripton: a typo",
      "nodes:",
      "  a: { type: Source }",
  }));
  CHECK(error.message == "unknown key 'descripton' in the pipeline");
  CHECK(error.hint == "did you mean \"description\"?");
  checkAt(error, 2, 1);
}

TEST_CASE("loader: a file without nodes, or not a mapping, is rejected", "[graph]") {
  const Diagnostic noNodes = onlyError("pcflow: 1\n");
  CHECK(noNodes.message == "the pipeline has no nodes");
  CHECK_THAT(noNodes.hint, Catch::Contains("nodes:"));

  const Diagnostic empty = onlyError("");
  CHECK(empty.message == "the pipeline is empty");
  checkAt(empty, 1, 1);

  CHECK(onlyError("- a\n- b\n").message == "a pipeline must be a YAML mapping");
}

// ---- nodes ------------------------------------------------------------------

TEST_CASE("loader: unknown keys in a node are errors with a did-you-mean", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source, param: { n: 3 } }",
  }));
  CHECK(error.message == "unknown key 'param' in node 'a'");
  CHECK(error.hint == "did you mean \"params\"?");
  checkAt(error, 3, 22);
}

TEST_CASE("loader: a node without a type is an error at its id", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { params: { n: 3 } }",
  }));
  CHECK(error.message == "node 'a' has no 'type'");
  CHECK(error.hint == "add e.g. `type: ReadPoints`");
  checkAt(error, 3, 3);
}

TEST_CASE("loader: an unknown node type suggests the closest registered one", "[graph]") {
  const Diagnostic error = onlyError(yaml({
                                         "pcflow: 1",
                                         "nodes:",
                                         "  pts: { type: Sample }",
                                         "  nbrs: { type: KNNN, in: { points: pts } }",
                                     }),
                                     builtins());
  CHECK(error.message == "unknown node type 'KNNN'");
  CHECK(error.hint == "did you mean \"KNN\"?");
  checkAt(error, 4, 17);
}

TEST_CASE("loader: sections of the wrong shape say what shape they need", "[graph]") {
  const Diagnostic body = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: Source",
  }));
  CHECK(body.message == "node 'a' must be a mapping with a 'type'");
  CHECK(body.hint == "e.g. a: { type: KNN, ... }");
  checkAt(body, 3, 6);

  const Diagnostic in = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source }",
      "  e: { type: Estimate, in: a }",
  }));
  CHECK(in.message == "'in' of node 'e' must map input ports to nodes");
  CHECK(in.hint == "e.g. in: { points: raw }");
  checkAt(in, 4, 28);

  const Diagnostic param = onlyError(yaml({
      "pcflow: 1",
      "params:",
      "  k: 12",
      "nodes:",
      "  a: { type: Source }",
  }));
  CHECK(param.message == "pipeline parameter 'k' must be a mapping");
  CHECK(param.hint == "write `k: { default: 12 }`");
  checkAt(param, 3, 6);
}

TEST_CASE("loader: errors of a text pipeline carry its display name", "[graph]") {
  LoadOptions options;
  options.displayName = "inline.yaml";
  const std::vector<Diagnostic> errors = loadErrors("nodes:\n  a: { type: Source }\n", registry(), options);
  REQUIRE(errors.size() == 1);
  CHECK(errors.front().where.text() == "inline.yaml:1:1");
  CHECK(errors.front().text() ==
        "inline.yaml:1:1: error: missing the version key `pcflow: 1` (hint: add `pcflow: 1` as the first line)");
}

TEST_CASE("loader: node ids must be identifiers", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a.b: { type: Source }",
      "  c: { type: Source }",
  }));
  CHECK(error.message == "node id 'a.b' is not an identifier");
  CHECK_THAT(error.hint, Catch::Contains("'.' separates a node from its port"));
  checkAt(error, 3, 3);
}

// ---- parameters ---------------------------------------------------------------

TEST_CASE("loader: an unknown parameter suggests the closest one", "[graph]") {
  const Diagnostic error = onlyError(yaml({
                                         "pcflow: 1",
                                         "nodes:",
                                         "  pts: { type: Sample }",
                                         "  nbrs: { type: KNN, in: { points: pts } }",
                                         "  pca: { type: PCAFrame, in: { points: pts, neighbors: nbrs },",
                                         "         params: { radus: 0.1 } }",
                                     }),
                                     builtins());
  CHECK(error.message == "node type PCAFrame has no parameter 'radus'");
  CHECK(error.hint == "did you mean \"radius\"?");
  checkAt(error, 6, 20);
}

TEST_CASE("loader: a value of the wrong type is an error at the value", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source }",
      "  e:",
      "    type: Estimate",
      "    in: { points: a }",
      "    params: { k: many }",
  }));
  CHECK(error.message == "parameter 'k' of node 'e': expected an integer, got 'many'");
  CHECK(error.hint == "'k' is integer in [3, 64]");
  checkAt(error, 7, 18);

  const Diagnostic list = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source, params: { n: [1, 2] } }",
  }));
  CHECK(list.message == "parameter 'n' of node 'a': expected a single value, got a list");
  checkAt(list, 3, 35);

  const Diagnostic mapping = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source, params: { n: { value: 1 } } }",
  }));
  CHECK(mapping.message == "parameter 'n' of node 'a' must be a value or a list, not a mapping");
}

TEST_CASE("loader: an out-of-range value names the bounds", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source }",
      "  e: { type: Estimate, in: { points: a }, params: { k: 100 } }",
  }));
  CHECK(error.message == "parameter 'k' of node 'e': value 100 is out of range");
  CHECK(error.hint == "'k' must be >= 3 and <= 64");
  checkAt(error, 4, 56);
}

TEST_CASE("loader: a missing required parameter is an error at the node", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source }",
      "  out: { type: Sink, in: { points: a } }",
  }));
  CHECK(error.message == "node 'out' (Sink) needs parameter 'label'");
  CHECK(error.hint == "label is text");
  checkAt(error, 4, 3);
}

TEST_CASE("loader: parameters get their defaults, typed", "[graph]") {
  const Pipeline pipeline = loadPipelineText(yaml({
                                                 "pcflow: 1",
                                                 "nodes:",
                                                 "  a: { type: Source, params: { n: 1e3 } }",
                                                 "  e: { type: Estimate, in: { points: a } }",
                                             }),
                                             registry());
  const PipelineNode& source = pipeline.node("a");
  CHECK(std::get<std::int64_t>(source.params.at("n")) == 1000);
  CHECK(std::get<double>(source.params.at("scale")) == 1.0);
  CHECK(std::get<std::string>(source.params.at("shape")) == "sphere");
  CHECK(std::get<std::vector<double>>(source.params.at("center")) == std::vector<double>{0, 0, 0});
  CHECK(std::get<Length>(pipeline.node("e").params.at("radius")).unit == LengthUnit::automatic);
  CHECK(std::get<std::int64_t>(pipeline.node("e").params.at("k")) == 8);
  // only what the file wrote, as written, is kept for `pcflow fmt`
  REQUIRE(source.writtenParams.size() == 1);
  CHECK(source.writtenParams.front() == std::pair<std::string, std::string>{"n", "1e3"});
}

// ---- wires --------------------------------------------------------------------

TEST_CASE("loader: a missing required input is an error at the node", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  e: { type: Estimate }",
  }));
  CHECK(error.message == "node 'e' (Estimate) needs input 'points' (PointCloud)");
  CHECK(error.hint == "wire it: in: { points: NODE }");
  checkAt(error, 3, 3);
}

TEST_CASE("loader: an unknown input port suggests the closest one", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source }",
      "  e: { type: Estimate, in: { point: a, points: a } }",
  }));
  CHECK(error.message == "node type Estimate has no input 'point'");
  CHECK(error.hint == "did you mean \"points\"?");
  checkAt(error, 4, 30);
}

TEST_CASE("loader: a wire to an unknown node suggests the closest id", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  raw: { type: Source }",
      "  e: { type: Estimate, in: { points: raww } }",
  }));
  CHECK(error.message == "node 'e' reads from unknown node 'raww'");
  CHECK(error.hint == "did you mean \"raw\"?");
  checkAt(error, 4, 38);
}

TEST_CASE("loader: a wire to an unknown port suggests the closest output", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  raw: { type: Source }",
      "  e: { type: Estimate, in: { points: raw.point } }",
  }));
  CHECK(error.message == "node 'raw' (Source) has no output 'point'");
  CHECK(error.hint == "did you mean \"points\"?");
  checkAt(error, 4, 38);
}

TEST_CASE("loader: a wire to a node with several outputs must name the port", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  raw: { type: Source }",
      "  split: { type: Split, in: { points: raw } }",
      "  e: { type: Estimate, in: { points: split } }",
  }));
  CHECK(error.message == "node 'split' has several outputs; say which");
  CHECK(error.hint == "write split.points (outputs: points, neighbors)");
  checkAt(error, 5, 38);

  const Pipeline named = loadPipelineText(yaml({
                                              "pcflow: 1",
                                              "nodes:",
                                              "  raw: { type: Source }",
                                              "  split: { type: Split, in: { points: raw } }",
                                              "  e: { type: Estimate, in: { points: split.points } }",
                                          }),
                                          registry());
  const Wire& wire = named.node("e").inputs.at("points").front();
  CHECK(wire.node == "split");
  CHECK(wire.port == "points");
  CHECK(wire.written == "split.points");
}

TEST_CASE("loader: a wire's port is resolved when its node has one output", "[graph]") {
  const Pipeline pipeline = loadPipelineText(yaml({
                                                 "pcflow: 1",
                                                 "nodes:",
                                                 "  raw: { type: Source }",
                                                 "  e: { type: Estimate, in: { points: raw } }",
                                             }),
                                             registry());
  const Wire& wire = pipeline.node("e").inputs.at("points").front();
  CHECK(wire.node == "raw");
  CHECK(wire.port == "points");
  CHECK(wire.written == "raw");
  CHECK(wire.where.line == 4);
  CHECK(wire.where.column == 38);
}

TEST_CASE("loader: a wire between ports of different types is an error", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  raw: { type: Source }",
      "  nbrs: { type: Neighborhood, in: { points: raw } }",
      "  e: { type: Estimate, in: { points: nbrs } }",
  }));
  CHECK(error.message ==
        "type mismatch: input 'points' of node 'e' takes a PointCloud, but 'nbrs.neighbors' is a Neighbors");
  checkAt(error, 5, 38);
}

TEST_CASE("loader: wires into sinks and lists into single inputs are rejected", "[graph]") {
  const Diagnostic fromSink = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  raw: { type: Source }",
      "  out: { type: Sink, in: { points: raw }, params: { label: x } }",
      "  e: { type: Estimate, in: { points: out } }",
  }));
  CHECK(fromSink.message == "node 'out' (Sink) has no outputs to read");

  const Diagnostic list = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  raw: { type: Source }",
      "  e: { type: Estimate, in: { points: [raw, raw] } }",
  }));
  // one error: the input is written, so it is not also "missing"
  CHECK(list.message == "input 'points' of node 'e' takes one wire, not a list");
  checkAt(list, 4, 38);

  const Diagnostic item = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  raw: { type: Source }",
      "  m: { type: Merge, in: { clouds: [raw, { a: b }] } }",
  }));
  CHECK(item.message == "a wire is written `node` or `node.port`");
  checkAt(item, 4, 41);
}

TEST_CASE("loader: a list input takes several wires in order", "[graph]") {
  const Pipeline pipeline = loadPipelineText(yaml({
                                                 "pcflow: 1",
                                                 "nodes:",
                                                 "  a: { type: Source }",
                                                 "  b: { type: NormalSource }",
                                                 "  m: { type: Merge, in: { clouds: [b, a] } }",
                                             }),
                                             registry());
  const auto& wires = pipeline.node("m").inputs.at("clouds");
  REQUIRE(wires.size() == 2);
  CHECK(wires[0].node == "b");
  CHECK(wires[1].node == "a");
}

// ---- columns -------------------------------------------------------------------

TEST_CASE("loader: a node needing a column fails when nothing upstream adds it", "[graph]") {
  SECTION("straight from a source") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "nodes:",
        "  raw: { type: Source }",
        "  o: { type: Oriented, in: { points: raw } }",
    }));
    CHECK(error.message ==
          "input 'points' of node 'o' (Oriented) needs column 'normal', but 'raw.points' carries no columns");
    CHECK(error.hint == "estimate normals first, e.g. with a PCAFrame node");
    checkAt(error, 4, 38);
  }
  SECTION("through pass-through nodes that add nothing") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "nodes:",
        "  raw: { type: Source }",
        "  s1: { type: Smooth, in: { points: raw } }",
        "  s2: { type: Smooth, in: { points: s1 } }",
        "  o: { type: Oriented, in: { points: s2 } }",
    }));
    CHECK_THAT(error.message, Catch::Contains("needs column 'normal', but 's2.points' carries no columns"));
  }
}

TEST_CASE("loader: a mesh input needing vertex normals fails on a mesh without them", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "nodes:",
      "  raw: { type: MeshSource }",
      "  smooth: { type: SmoothMesh, in: { mesh: raw } }",
      "  shade: { type: ShadeMesh, in: { mesh: smooth } }",
  }));
  CHECK(error.message ==
        "input 'mesh' of node 'shade' (ShadeMesh) needs vertex column 'normal', but 'smooth.mesh' carries no columns");
  CHECK(error.hint == "compute 'normal' upstream");
  // a mesh that has them passes them through
  const Pipeline pipeline = loadPipelineText(yaml({
                                                 "pcflow: 1",
                                                 "nodes:",
                                                 "  raw: { type: NormalMesh }",
                                                 "  smooth: { type: SmoothMesh, in: { mesh: raw } }",
                                                 "  shade: { type: ShadeMesh, in: { mesh: smooth } }",
                                             }),
                                             registry());
  const auto& columns = pipeline.node("smooth").outputColumns.at("mesh");
  REQUIRE(columns.has_value());
  CHECK(*columns == std::vector<std::string>{"normal"});
}

TEST_CASE("loader: a needed column is found when any upstream node adds it", "[graph]") {
  for (const std::string& upstream : {
           std::string("  raw: { type: NormalSource }"),
           std::string("  raw0: { type: Source }\n  raw: { type: Estimate, in: { points: raw0 } }"),
       }) {
    INFO(upstream);
    const Pipeline pipeline = loadPipelineText(yaml({
                                                   "pcflow: 1",
                                                   "nodes:",
                                                   upstream,
                                                   "  s1: { type: Smooth, in: { points: raw } }",
                                                   "  s2: { type: Smooth, in: { points: s1 } }",
                                                   "  o: { type: Oriented, in: { points: s2 } }",
                                               }),
                                               registry());
    // the pass-through chain carries `normal` down to s2
    const auto& columns = pipeline.node("s2").outputColumns.at("points");
    REQUIRE(columns.has_value());
    CHECK(*columns == std::vector<std::string>{"normal"});
  }
  // a list input passes the columns of its first wire
  CHECK(loadErrors(yaml({
                       "pcflow: 1",
                       "nodes:",
                       "  n: { type: NormalSource }",
                       "  a: { type: Source }",
                       "  m: { type: Merge, in: { clouds: [n, a] } }",
                       "  o: { type: Oriented, in: { points: m } }",
                   }),
                   registry())
            .empty());
}

// ---- order and cycles ------------------------------------------------------------

TEST_CASE("loader: a cycle is an error naming the nodes around it", "[graph]") {
  SECTION("two nodes") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "nodes:",
        "  a: { type: Smooth, in: { points: b } }",
        "  b: { type: Smooth, in: { points: a } }",
    }));
    // data flows a -> b (b reads a) -> a (a reads b)
    CHECK(error.message == "the pipeline has a cycle: a -> b -> a");
    CHECK(error.hint == "a node cannot depend on its own output");
    checkAt(error, 3, 3);
  }
  SECTION("three nodes behind a source") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "nodes:",
        "  raw: { type: Source }",
        "  m: { type: Merge, in: { clouds: [raw, c] } }",
        "  b: { type: Smooth, in: { points: m } }",
        "  c: { type: Smooth, in: { points: b } }",
    }));
    CHECK(error.message == "the pipeline has a cycle: m -> b -> c -> m");
    checkAt(error, 4, 3);
  }
  SECTION("a node reading itself") {
    const Diagnostic error = onlyError(yaml({
        "pcflow: 1",
        "nodes:",
        "  a: { type: Smooth, in: { points: a } }",
    }));
    CHECK(error.message == "the pipeline has a cycle: a -> a");
  }
}

TEST_CASE("loader: nodes come out dependencies first, file order among independent ones", "[graph]") {
  const Pipeline pipeline = loadPipelineText(yaml({
                                                 "pcflow: 1",
                                                 "nodes:",
                                                 "  out: { type: Sink, in: { points: e }, params: { label: x } }",
                                                 "  other: { type: Source }",
                                                 "  e: { type: Estimate, in: { points: raw } }",
                                                 "  raw: { type: Source }",
                                                 "  last: { type: Source }",
                                             }),
                                             registry());
  std::vector<std::string> ids;
  for (const auto& node : pipeline.nodes) ids.push_back(node.id);
  // `other` is ready at once and comes first in the file; out waits for e, e for raw
  CHECK(ids == std::vector<std::string>{"other", "raw", "e", "out", "last"});
  CHECK(pipeline.fileOrder == std::vector<std::string>{"out", "other", "e", "raw", "last"});
}

TEST_CASE("loader: diamonds are fine, consumersOf and sinkIds follow the wires", "[graph]") {
  const Pipeline pipeline = loadPipelineText(yaml({
                                                 "pcflow: 1",
                                                 "nodes:",
                                                 "  raw: { type: Source }",
                                                 "  left: { type: Smooth, in: { points: raw } }",
                                                 "  right: { type: Estimate, in: { points: raw } }",
                                                 "  join: { type: Merge, in: { clouds: [left, right, raw] } }",
                                                 "  out: { type: Sink, in: { points: join }, params: { label: x } }",
                                                 "  spare: { type: Source }",
                                             }),
                                             registry());
  CHECK(pipeline.consumersOf("raw") == std::vector<std::string>{"left", "right", "join"});
  CHECK(pipeline.consumersOf("join") == std::vector<std::string>{"out"});
  CHECK(pipeline.consumersOf("out").empty());
  CHECK(pipeline.sinkIds() == std::vector<std::string>{"out", "spare"});
  CHECK(pipeline.find("nope") == nullptr);
  CHECK_THROWS_AS(pipeline.node("nope"), std::out_of_range);
}

// ---- pipeline parameters, substitution and --set ------------------------------------

TEST_CASE("loader: a second YAML document is an error, not ignored", "[graph][bad_input]") {
  const Diagnostic error = onlyError(yaml({"pcflow: 1", "nodes:", "  a: { type: Source }", "---", "pcflow: 1"}));
  CHECK(error.message == "the file holds 2 YAML documents; a pipeline is one");
  CHECK_THAT(error.hint, Catch::Contains("---"));
  // a leading '---' alone is one document
  CHECK_NOTHROW(loadPipelineText(yaml({"---", "pcflow: 1", "nodes:", "  a: { type: Source }"}), registry()));
}

TEST_CASE("echoable escapes control bytes and bad UTF-8 and cuts long text", "[graph]") {
  CHECK(echoable("plain") == "plain");
  CHECK(echoable("\x1b[31mred") == "\\x1b[31mred");          // ESC cannot reach the terminal
  CHECK(echoable(std::string("a\0b", 3)) == "a\\x00b");         // nor a NUL cut the message
  CHECK(echoable("caf\xc3\xa9") == "caf\xc3\xa9");             // UTF-8 stays
  CHECK(echoable("bad \xff\xc3") == "bad \\xff\\xc3");       // a byte that is not UTF-8 does not
  CHECK(echoable(std::string(100, 'x'), 10) == std::string(10, 'x') + "... (100 bytes)");
}

TEST_CASE("loader: huge or unterminated ${...} and huge ids are clear errors, not a stack overflow", "[graph][bad_input]") {
  // issue 14, C1-C3: std::regex recursed once a character and overflowed the stack past 25,000
  const std::string huge(30000, 'q');
  auto withValue = [](const std::string& value) {
    return yaml({"pcflow: 1", "params:", "  count: { default: 50 }", "nodes:",
                 "  a: { type: Source, params: { n: \"" + value + "\" } }"});
  };
  const Diagnostic unknown = onlyError(withValue("${" + huge + "}"));
  CHECK_THAT(unknown.message, Catch::Contains("unknown pipeline parameter") && Catch::Contains("(30000 bytes)"));
  CHECK(unknown.message.size() < 300);
  const Diagnostic open = onlyError(withValue("${" + huge));
  CHECK_THAT(open.message, Catch::Contains("without a closing '}'"));
  CHECK(open.message.size() < 300);
  CHECK_THAT(open.message, Catch::Contains("(30002 bytes)"));
  // the same through --set
  LoadOptions options;
  options.overrides = {"count=${" + huge + "}"};
  const std::vector<Diagnostic> errors = loadErrors(withValue("${count}"), registry(), options);
  REQUIRE_FALSE(errors.empty());
  CHECK(errors.front().message.size() < 300);
  // a node id of 40,000 characters as an explicit key
  const Diagnostic id = onlyError(yaml({"pcflow: 1", "nodes:", "  ? " + std::string(40000, 'a'), "  : { type: Source }"}));
  CHECK_THAT(id.message, Catch::Contains("is not an identifier") && Catch::Contains("(40000 bytes)"));
  CHECK_THAT(id.hint, Catch::Contains("at most 256"));
  // text around references is spliced as before
  const Pipeline spliced = loadPipelineText(
      yaml({"pcflow: 1", "params:", "  stem: { default: out }", "nodes:", "  a: { type: Source }",
            "  w: { type: Sink, in: { points: a }, params: { label: \"x/${stem}-${stem}.ply\" } }"}),
      registry());
  CHECK(std::get<std::string>(spliced.node("w").params.at("label")) == "x/out-out.ply");
}

TEST_CASE("loader: ${name} of a whole value keeps its YAML type", "[graph]") {
  const std::string text = yaml({
      "pcflow: 1",
      "params:",
      "  count: { default: 50 }",
      "  center: { default: [1, 2, 3] }",
      "  radius: { default: 2 spacing }",
      "nodes:",
      "  a: { type: Source, params: { n: \"${count}\", center: \"${center}\" } }",
      "  e: { type: Estimate, in: { points: a }, params: { radius: \"${radius}\" } }",
  });
  const Pipeline pipeline = loadPipelineText(text, registry());
  CHECK(std::get<std::int64_t>(pipeline.node("a").params.at("n")) == 50);
  CHECK(std::get<std::vector<double>>(pipeline.node("a").params.at("center")) == std::vector<double>{1, 2, 3});
  CHECK(std::get<Length>(pipeline.node("e").params.at("radius")) == Length{2, LengthUnit::spacing});
  // the file's text is kept for fmt, before substitution
  CHECK(pipeline.node("a").writtenParams.front().first == "n");
  CHECK_THAT(pipeline.node("a").writtenParams.front().second, Catch::Contains("${count}"));

  // --set replaces the default and the new value is typed by the node's schema
  LoadOptions options;
  options.overrides = {"count=7", "center=[4, 5, 6]"};
  const Pipeline overridden = loadPipelineText(text, registry(), options);
  CHECK(std::get<std::int64_t>(overridden.node("a").params.at("n")) == 7);
  CHECK(std::get<std::vector<double>>(overridden.node("a").params.at("center")) == std::vector<double>{4, 5, 6});

  // a substituted value is checked like a written one, at the reference
  options.overrides = {"count=0"};
  const Diagnostic error = onlyError(text, registry(), options);
  CHECK(error.message == "parameter 'n' of node 'a': value 0 is out of range");
  checkAt(error, 7, 35);
}

TEST_CASE("loader: ${name} inside text is spliced in", "[graph]") {
  const std::string text = yaml({
      "pcflow: 1",
      "params:",
      "  name: { default: run }",
      "  k: { default: 12 }",
      "nodes:",
      "  a: { type: Source }",
      "  out: { type: Sink, in: { points: a }, params: { label: \"out/${name}-k${k}.ply\" } }",
  });
  CHECK(std::get<std::string>(loadPipelineText(text, registry()).node("out").params.at("label")) ==
        "out/run-k12.ply");
  LoadOptions options;
  options.overrides = {"name=other"};
  CHECK(std::get<std::string>(loadPipelineText(text, registry(), options).node("out").params.at("label")) ==
        "out/other-k12.ply");

  options.overrides = {"name=[a, b]"};
  const Diagnostic list = onlyError(text, registry(), options);
  CHECK(list.message == "'${name}' is a list and cannot be spliced into text");
  checkAt(list, 7, 58);
}

TEST_CASE("loader: an unknown ${ref} suggests a declared parameter", "[graph]") {
  const Diagnostic error = onlyError(yaml({
      "pcflow: 1",
      "params:",
      "  radius: { default: 0.1 }",
      "nodes:",
      "  a: { type: Source }",
      "  e: { type: Estimate, in: { points: a }, params: { radius: \"${radus}\" } }",
  }));
  CHECK(error.message == "unknown pipeline parameter '${radus}'");
  CHECK(error.hint == "did you mean \"radius\"?");
  checkAt(error, 6, 61);
}

TEST_CASE("loader: a pipeline parameter without default must be set", "[graph]") {
  const std::string text = yaml({
      "pcflow: 1",
      "params:",
      "  label: { doc: where the output goes }",
      "nodes:",
      "  a: { type: Source }",
      "  out: { type: Sink, in: { points: a }, params: { label: \"${label}\" } }",
  });
  // one error: the reference to the unset parameter does not add another
  const Diagnostic error = onlyError(text, registry());
  CHECK(error.message == "pipeline parameter 'label' has no default and is not set");
  CHECK(error.hint == "pass --set label=VALUE");
  checkAt(error, 3, 3);

  LoadOptions options;
  options.overrides = {"label=given"};
  const Pipeline pipeline = loadPipelineText(text, registry(), options);
  CHECK(std::get<std::string>(pipeline.node("out").params.at("label")) == "given");
  CHECK(pipeline.params.front().doc == "where the output goes");
  CHECK_FALSE(pipeline.params.front().defaultText.has_value());
}

TEST_CASE("loader: --set of a node parameter overrides the file", "[graph]") {
  const std::string text = yaml({
      "pcflow: 1",
      "nodes:",
      "  a: { type: Source, params: { n: 10 } }",
      "  e: { type: Estimate, in: { points: a } }",
  });
  LoadOptions options;
  options.overrides = {"a.n=20", "e.radius=3 spacing"};
  const Pipeline pipeline = loadPipelineText(text, registry(), options);
  CHECK(std::get<std::int64_t>(pipeline.node("a").params.at("n")) == 20);
  CHECK(std::get<Length>(pipeline.node("e").params.at("radius")) == Length{3, LengthUnit::spacing});

  options.overrides = {"e.k=2"};
  const Diagnostic range = onlyError(text, registry(), options);
  CHECK(range.message == "parameter 'k' of node 'e': value 2 is out of range");
  CHECK(range.where.file == "--set e.k=2");
  CHECK(range.where.line == 0);
}

TEST_CASE("loader: --set of unknown names is an error naming the override", "[graph]") {
  const std::string text = yaml({
      "pcflow: 1",
      "params:",
      "  radius: { default: 0.1 }",
      "nodes:",
      "  raw: { type: Source }",
      "  est: { type: Estimate, in: { points: raw }, params: { radius: \"${radius}\" } }",
  });
  LoadOptions options;

  options.overrides = {"radus=0.2"};
  Diagnostic error = onlyError(text, registry(), options);
  CHECK(error.message == "unknown pipeline parameter 'radus'");
  CHECK(error.hint == "did you mean \"radius\"?; use NODE.PARAM to set a node's parameter");
  CHECK(error.where.file == "--set radus=0.2");
  CHECK(error.where.line == 0);
  CHECK(error.where.text() == "--set radus=0.2");

  options.overrides = {"ets.k=5"};
  error = onlyError(text, registry(), options);
  CHECK(error.message == "unknown node 'ets'");
  CHECK(error.hint == "did you mean \"est\"?");
  CHECK(error.where.file == "--set ets.k=5");

  options.overrides = {"est.kk=5"};
  error = onlyError(text, registry(), options);
  CHECK(error.message == "node type Estimate has no parameter 'kk'");
  CHECK(error.hint == "did you mean \"k\"?");
  CHECK(error.where.file == "--set est.kk=5");

  options.overrides = {"radius"};
  CHECK(onlyError(text, registry(), options).message == "an override must be NAME=VALUE or NODE.PARAM=VALUE");
  options.overrides = {"radius=[0.1"};
  CHECK_THAT(onlyError(text, registry(), options).message, Catch::StartsWith("the value is not valid YAML"));
}

// ---- all at once, files --------------------------------------------------------------

TEST_CASE("loader: independent mistakes are all reported at once, in file order", "[graph]") {
  const std::vector<Diagnostic> errors = loadErrors(yaml({
                                                        "pcflow: 1",
                                                        "nmae: typo",
                                                        "nodes:",
                                                        "  raw: { type: Sourse }",
                                                        "  e: { type: Estimate, in: { points: raw }, params: { kk: 4 } }",
                                                        "  f: { type: Estimate, in: { points: raw }, params: { k: 1 } }",
                                                    }),
                                                    registry());
  REQUIRE(errors.size() == 4);
  CHECK(errors[0].message == "unknown key 'nmae' in the pipeline");
  CHECK(errors[0].where.line == 2);
  CHECK(errors[1].message == "unknown node type 'Sourse'");
  CHECK(errors[1].where.line == 4);
  CHECK(errors[2].message == "node type Estimate has no parameter 'kk'");
  CHECK(errors[2].where.line == 5);
  CHECK(errors[3].message == "parameter 'k' of node 'f': value 1 is out of range");
  CHECK(errors[3].where.line == 6);
  // the exception's text is one line per error, each with file:line:column
  const std::string text = PipelineError(errors).what();
  CHECK(std::count(text.begin(), text.end(), '\n') == 3);
  CHECK_THAT(text, Catch::StartsWith("<string>:2:1: error: unknown key 'nmae' in the pipeline (hint: "));
}

TEST_CASE("loader: files are named in errors and name the pipeline", "[graph]") {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "pcflow_graph_loader_test";
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / "demo-pipeline.yaml";
  {
    std::ofstream out(file);
    out << yaml({"pcflow: 1", "nodes:", "  a: { type: Source, params: { n: 0 } }"});
  }
  try {
    loadPipelineFile(file, registry());
    FAIL("n: 0 loaded");
  } catch (const PipelineError& error) {
    REQUIRE(error.diagnostics().size() == 1);
    CHECK(error.diagnostics().front().where.text() == file.string() + ":3:35");
  }
  {
    std::ofstream out(file);
    out << yaml({"pcflow: 1", "nodes:", "  a: { type: Source }"});
  }
  const Pipeline pipeline = loadPipelineFile(file, registry());
  CHECK(pipeline.name == "demo-pipeline");
  CHECK_FALSE(pipeline.nameWritten);
  CHECK(pipeline.file == file);

  try {
    loadPipelineFile(folder / "missing.yaml", registry());
    FAIL("a missing file loaded");
  } catch (const PipelineError& error) {
    REQUIRE(error.diagnostics().size() == 1);
    CHECK(error.diagnostics().front().message == "cannot read the pipeline file");
  }
  std::filesystem::remove_all(folder);
}

// ---- files written and read ---------------------------------------------------

namespace {

// The 1-based column where `value` starts on `line`.
int columnOf(const std::string& line, const std::string& value) {
  return static_cast<int>(line.find(value)) + 1;
}

}  // namespace

TEST_CASE("loader: two nodes writing one file is an error naming both places", "[graph]") {
  // The same file spelled two ways: paths are compared absolute and normal.
  test::TempDir folder;
  const std::string file = (folder / "out.ply").string();
  const std::string sameFile = (folder.path() / "." / "out.ply").string();
  const std::string first = "  first: { type: WritePoints, in: { points: cloud }, params: { path: " + file + " } }";
  const std::string second = "  second: { type: WritePoints, in: { points: cloud }, params: { path: " + sameFile + " } }";
  const Diagnostic error = onlyError(
      yaml({"pcflow: 1", "nodes:", "  cloud: { type: Sample, params: { shape: sphere, n: 100 } }", first, second}),
      builtins());
  checkAt(error, 5, columnOf(second, sameFile));
  CHECK(error.message == "node 'second' writes '" + sameFile + "', which node 'first' also writes (<string>:4:" +
                             std::to_string(columnOf(first, file)) + ")");
  CHECK_THAT(error.hint, Catch::Contains("one would overwrite the other's output"));

  SECTION("distinct files are fine") {
    const std::string other = "  second: { type: WritePoints, in: { points: cloud }, params: { path: " +
                              (folder / "other.ply").string() + " } }";
    CHECK(loadErrors(yaml({"pcflow: 1", "nodes:", "  cloud: { type: Sample, params: { shape: sphere, n: 100 } }",
                           first, other}),
                     builtins())
              .empty());
  }
}

TEST_CASE("loader: reading a file another node writes, with no wires between them, is an error", "[graph]") {
  test::TempDir folder;
  const std::string file = (folder / "columns.txt").string();
  test::writeFile(file, "1\n");  // an input must exist when the pipeline loads
  const std::string save = "  save: { type: WritePoints, in: { points: cloud }, params: { path: " + file + ", format: xyz } }";
  const std::string attach =
      "  attach: { type: AttachColumns, in: { points: cloud }, params: { path: " + file + ", columns: [w] } }";
  const Diagnostic error = onlyError(
      yaml({"pcflow: 1", "nodes:", "  cloud: { type: Sample, params: { shape: sphere, n: 100 } }", save, attach}),
      builtins());
  checkAt(error, 5, columnOf(attach, file));
  CHECK(error.message == "node 'attach' reads '" + file + "', which node 'save' writes (<string>:4:" +
                             std::to_string(columnOf(save, file)) + "), but no wires lead from 'save' to it");
}

TEST_CASE("loader: a node writing the file its own input was read from is an error that says so", "[graph]") {
  test::TempDir folder;
  const std::string file = (folder / "scan.xyz").string();
  test::writeFile(file, "0 0 0\n1 0 0\n0 1 0\n");
  const std::string read = "  read: { type: ReadPoints, params: { path: " + file + " } }";
  const std::string save = "  save: { type: WritePoints, in: { points: read }, params: { path: " + file + ", format: xyz } }";
  const Diagnostic error = onlyError(yaml({"pcflow: 1", "nodes:", read, save}), builtins());
  checkAt(error, 4, columnOf(save, file));
  CHECK(error.message == "node 'save' writes '" + file + "', the file node 'read' reads (<string>:3:" +
                             std::to_string(columnOf(read, file)) + "): the output would replace its own input");
  CHECK(error.hint == "write the result to another file");
}

TEST_CASE("loader: the built-in nodes load a realistic pipeline", "[graph]") {
  const Pipeline pipeline = loadPipelineText(yaml({
                                                 "pcflow: 1",
                                                 "name: normals",
                                                 "params:",
                                                 "  k: { default: 12 }",
                                                 "nodes:",
                                                 "  truth: { type: Sample, params: { shape: torus, n: 500 } }",
                                                 "  noisy: { type: AddNoise, in: { points: truth }, params: { position_sigma: 0.001 } }",
                                                 "  nbrs: { type: KNN, in: { points: noisy }, params: { k: \"${k}\" } }",
                                                 "  pca: { type: PCAFrame, in: { points: noisy, neighbors: nbrs } }",
                                                 "  errors: { type: Compare, in: { estimate: pca.points, truth: truth } }",
                                             }),
                                             builtins());
  CHECK(pipeline.name == "normals");
  CHECK(pipeline.nameWritten);
  CHECK(std::get<std::int64_t>(pipeline.node("nbrs").params.at("k")) == 12);
  CHECK(std::get<Length>(pipeline.node("noisy").params.at("position_sigma")) == Length{0.001, LengthUnit::diagonal});
  CHECK(pipeline.sinkIds() == std::vector<std::string>{"errors"});
  // Sample's ground-truth columns flow through AddNoise and PCAFrame
  const auto& columns = pipeline.node("pca").outputColumns.at("points");
  REQUIRE(columns.has_value());
  for (const char* name : {"normal", "truth.kmin", "truth.normal", "outlier", "surface_variation", "frame_status"})
    CHECK(std::find(columns->begin(), columns->end(), name) != columns->end());
}
