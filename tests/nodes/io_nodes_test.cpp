// ReadPoints, WritePoints, WriteTable, AttachColumns and Input as nodes.
#include <catch2/catch.hpp>

#include "pcflow/graph/point_cloud.hpp"
#include "support/cli.hpp"
#include "support/data.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

TEST_CASE("WritePoints then ReadPoints gives back every column exactly", "[nodes]") {
  test::TempDir dir;
  for (const char* format : {"ply", "ply_ascii"}) {
    INFO(format);
    const std::string file = (dir / (std::string(format) + ".ply")).string();
    const auto written = test::runPipeline(std::string("pcflow: 1\nnodes:\n  s: { type: Sample, params: { shape: torus, n: 300 } }\n"
                                                       "  w: { type: WritePoints, in: { points: s }, params: { path: ") +
                                           file + ", format: " + format + " } }\n");
    CHECK(written.record("w").outcome == NodeOutcome::uncached);
    const auto read = test::runPipeline("pcflow: 1\nnodes:\n  r: { type: ReadPoints, params: { path: " + file + " } }\n");
    CHECK(read.output("r").digest() == written.output("s").digest());
  }
}

TEST_CASE("ReadPoints knows a file's columns before it runs", "[nodes]") {
  test::TempDir dir;
  test::writeFile(dir / "n.xyz", "0 0 0 0 0 1\n1 0 0 0 0 1\n");
  const Pipeline pipeline = loadPipelineText("pcflow: 1\nnodes:\n  r: { type: ReadPoints, params: { path: " + (dir / "n.xyz").string() + " } }\n",
                                             test::testRegistry());
  CHECK(pipeline.node("r").outputColumns.at("points") == std::vector<std::string>{"normal"});
}

TEST_CASE("ReadPoints reads a Scanalyze .conf as one cloud with a scan column", "[nodes]") {
  test::TempDir dir;
  // one point per scan; b's pose turns it a (written) quarter turn about z,
  // applied inverted: (1, 0, 0) -> (0, -1, 0), then shifts it by (0, 0, 5)
  test::writeFile(dir / "a.xyz", "1 0 0\n");
  test::writeFile(dir / "b.xyz", "1 0 0\n");
  test::writeFile(dir / "model.conf", "bmesh a.xyz 0 0 0 0 0 0 1\nbmesh gone.xyz 0 0 0 0 0 0 1\n"
                                      "bmesh b.xyz 0 0 5 0 0 0.70710678 0.70710678\n");
  const std::string yaml = "pcflow: 1\nnodes:\n  r: { type: ReadPoints, params: { path: " + (dir / "model.conf").string() + " } }\n";
  const Pipeline pipeline = loadPipelineText(yaml, test::testRegistry());
  CHECK(pipeline.node("r").outputColumns.at("points") == std::vector<std::string>{"scan"});
  const auto result = test::runPipeline(yaml);
  const auto& cloud = result.output("r").as<PointCloud>();
  REQUIRE(cloud.size() == 2);
  CHECK(cloud.positions()[0] == Vec3(1, 0, 0));
  CHECK((cloud.positions()[1] - Vec3(0, -1, 5)).norm() < 1e-12);
  const auto scan = cloud.column("scan").as<std::int32_t>();
  CHECK(std::vector<std::int32_t>(scan.begin(), scan.end()) == std::vector<std::int32_t>{0, 1});
  REQUIRE(result.record("r").warnings.size() == 1);
  CHECK_THAT(result.record("r").warnings[0], Catch::Contains("gone.xyz"));
}

TEST_CASE("ReadPoints refuses a .conf none of whose scans exists before it runs", "[nodes]") {
  test::TempDir dir;
  test::writeFile(dir / "gone.conf", "bmesh a.xyz 0 0 0 0 0 0 1\n");
  try {
    loadPipelineText("pcflow: 1\nnodes:\n  r: { type: ReadPoints, params: { path: " + (dir / "gone.conf").string() + " } }\n",
                     test::testRegistry());
    FAIL("the pipeline loaded");
  } catch (const PipelineError& error) {
    CHECK_THAT(error.what(), Catch::Contains("none of the scans it lists exists"));
  }
}

TEST_CASE("ReadPoints reads the shared bunny with its point count", "[nodes]") {
  PCFLOW_REQUIRE_DATA(data);
  const auto result = test::runPipeline("pcflow: 1\nnodes:\n  r: { type: ReadPoints, params: { path: " + (data / "bunny100k.xyz").string() +
                                        " } }\n  t: { type: AttachColumns, in: { points: r }, params: { path: " +
                                        (data / "bunny100k.normals").string() + ", columns: [nx, ny, nz] } }\n");
  const auto& cloud = result.output("t").as<PointCloud>();
  CHECK(cloud.size() == 100000);
  CHECK(cloud.vectors("normal")[0].norm() == Approx(1).margin(1e-5));
}

TEST_CASE("AttachColumns refuses a file with another row count", "[nodes]") {
  test::TempDir dir;
  test::writeFile(dir / "n.txt", "0 0 1\n0 0 1\n");
  CHECK_THAT(test::runError("pcflow: 1\nnodes:\n  l: { type: Line, params: { n: 3 } }\n  a: { type: AttachColumns, in: { points: l }, params: { path: " +
                            (dir / "n.txt").string() + ", columns: [nx, ny, nz] } }\n"),
             Catch::Contains("has 2 rows; the cloud has 3 points"));
}

TEST_CASE("WriteTable writes markdown, csv or json by extension", "[nodes]") {
  test::TempDir dir;
  std::string yaml = "pcflow: 1\nnodes:\n  s: { type: Sample, params: { n: 200 } }\n  c: { type: Compare, in: { estimate: s, truth: s }, params: { columns: [normal] } }\n";
  for (const char* ext : {"md", "csv", "json"})
    yaml += std::string("  w") + ext + ": { type: WriteTable, in: { table: c }, params: { path: " + (dir / "sub" / (std::string("t.") + ext)).string() + " } }\n";
  test::runPipeline(yaml);
  CHECK_THAT(test::readFile(dir / "sub/t.md"), Catch::StartsWith("| column | metric        | value | evaluated"));
  CHECK_THAT(test::readFile(dir / "sub/t.csv"), Catch::StartsWith("column,metric,value,evaluated,undefined,skipped\nnormal,rms_angle_deg,0,200,0,0"));
  CHECK_THAT(test::readFile(dir / "sub/t.json"), Catch::Contains("\"column\": \"normal\""));
}
