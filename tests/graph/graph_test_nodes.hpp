// Small node types for the graph/ tests: just enough schema to exercise the
// loader's rules (columns needed and added, pass-through outputs, several
// outputs, list inputs, sinks) without running any geometry.
#pragma once
#include <string>
#include <vector>

#include "pcflow/graph/diagnostics.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/registry.hpp"
#include "pcflow/graph/table.hpp"

namespace pcflow::graph_test {

inline void doNothing(NodeContext&) {}

// Source        -> points (no columns)
// NormalSource  -> points (+normal)
// Estimate      points -> points (+normal, passes its input's columns)
// Smooth        points -> points (passes its input's columns, adds none)
// Oriented      points needing `normal` -> points
// Neighborhood  points -> neighbors
// Split         points -> points + neighbors (two outputs)
// Merge         clouds (a list of wires) -> points
// Sink          points -> nothing; a required `label`
// Report        table  -> nothing
// MeshSource    -> mesh (no vertex columns)
// NormalMesh    -> mesh (+normal)
// SmoothMesh    mesh -> mesh (passes its input's vertex columns)
// ShadeMesh     mesh needing vertex `normal` -> nothing
inline Registry graphTestRegistry() {
  Registry registry;
  const TypeInfo& cloud = typeOf<PointCloud>();
  const TypeInfo& mesh = typeOf<Mesh>();
  const TypeInfo& neighbors = typeOf<Neighbors>();
  registry.add(NodeSpec("Source", "points without columns")
                   .category("sources")
                   .output("points", cloud)
                   .param(Param::integer("n").def(100).min(1).doc("point count"))
                   .param(Param::real("scale").def(1.0).above(0).doc("size of the shape"))
                   .param(Param::choice("shape", {"sphere", "torus", "plane"}).def("sphere"))
                   .param(Param::reals("center").size(3).def(std::vector<double>{0, 0, 0})),
               doNothing);
  registry.add(NodeSpec("NormalSource", "points with normals")
                   .category("sources")
                   .output("points", cloud, {.adds = {"normal"}}),
               doNothing);
  registry.add(NodeSpec("Estimate", "adds normals")
                   .category("frames")
                   .input("points", cloud)
                   .output("points", cloud, {.adds = {"normal"}})
                   .param(Param::length("radius").def("auto").above(0).allowAuto("the k-th neighbor's distance"))
                   .param(Param::integer("k").def(8).min(3).max(64))
                   .param(Param::boolean("robust").def(false)),
               doNothing);
  registry.add(NodeSpec("Smooth", "moves points, keeps columns")
                   .input("points", cloud)
                   .output("points", cloud)
                   .param(Param::integer("iterations").def(1).min(1)),
               doNothing);
  registry.add(NodeSpec("Oriented", "needs normals")
                   .input("points", cloud, {.needs = {"normal"}})
                   .output("points", cloud),
               doNothing);
  registry.add(NodeSpec("Neighborhood", "neighbor lists")
                   .category("neighborhoods")
                   .input("points", cloud)
                   .output("neighbors", neighbors)
                   .param(Param::integer("k").def(16).min(1)),
               doNothing);
  registry.add(NodeSpec("Split", "two outputs")
                   .input("points", cloud)
                   .output("points", cloud)
                   .output("neighbors", neighbors),
               doNothing);
  registry.add(NodeSpec("Merge", "a list input")
                   .input("clouds", cloud, {.multiple = true})
                   .output("points", cloud, {.passes = "clouds"}),
               doNothing);
  registry.add(NodeSpec("Sink", "writes nothing")
                   .category("sinks")
                   .input("points", cloud)
                   .param(Param::text("label").doc("what to call it")),
               doNothing);
  registry.add(NodeSpec("Report", "table sink")
                   .category("sinks")
                   .input("table", typeOf<Table>()),
               doNothing);
  registry.add(NodeSpec("MeshSource", "a mesh without vertex columns").category("sources").output("mesh", mesh),
               doNothing);
  registry.add(NodeSpec("NormalMesh", "a mesh with vertex normals")
                   .category("sources")
                   .output("mesh", mesh, {.adds = {"normal"}}),
               doNothing);
  registry.add(NodeSpec("SmoothMesh", "moves vertices, keeps columns").input("mesh", mesh).output("mesh", mesh),
               doNothing);
  registry.add(NodeSpec("ShadeMesh", "needs vertex normals")
                   .category("sinks")
                   .input("mesh", mesh, {.needs = {"normal"}}),
               doNothing);
  return registry;
}

// The diagnostics of a pipeline that must not load; fails the test when it loads.
inline std::vector<Diagnostic> loadErrors(const std::string& yaml, const Registry& registry,
                                          const LoadOptions& options = {}) {
  try {
    loadPipelineText(yaml, registry, options);
  } catch (const PipelineError& error) {
    return error.diagnostics();
  }
  return {};
}

}  // namespace pcflow::graph_test
