// WriteMesh: ReadMesh -> WriteMesh -> ReadMesh gives the mesh back in every
// format, and the format follows the extension.
#include <catch2/catch.hpp>

#include "pcflow/graph/mesh.hpp"
#include "support/files.hpp"
#include "support/run_pipeline.hpp"

using namespace pcflow;

namespace {
const std::string kSource = PCFLOW_SOURCE_DIR;
}

TEST_CASE("ReadMesh -> WriteMesh -> ReadMesh gives back the vertices and faces", "[nodes]") {
  test::TempDir dir;
  const std::string input = kSource + "/docs/examples/data/wave-hole.off";
  for (const char* name : {"m.ply", "m.off", "m.obj", "ascii.ply"}) {
    INFO(name);
    const std::string file = (dir / name).string();
    const std::string format = std::string(name) == "ascii.ply" ? "ply_ascii" : "auto";
    const auto written = test::runPipeline("pcflow: 1\nnodes:\n  r: { type: ReadMesh, params: { path: \"" + input +
                                           "\" } }\n  w: { type: WriteMesh, in: { mesh: r }, params: { path: \"" +
                                           file + "\", format: " + format + " } }\n");
    const auto read = test::runPipeline("pcflow: 1\nnodes:\n  r: { type: ReadMesh, params: { path: \"" + file + "\" } }\n");
    const Mesh& original = written.output("r").as<Mesh>();
    const Mesh& back = read.output("r").as<Mesh>();
    CHECK(back.vertices() == original.vertices());
    CHECK(back.triangles() == original.triangles());
  }
  // .off chose OFF, not the PLY default
  CHECK(test::readFile(dir / "m.off").rfind("OFF", 0) == 0);
  CHECK(test::readFile(dir / "m.ply").find("binary_little_endian") != std::string::npos);
}
