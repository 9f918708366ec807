// pcflow render and pcflow view: files in, a PNG or a self-contained HTML
// page out; the Render node's parameters as options; clear errors; every
// file of ../shared/data.
#include <catch2/catch.hpp>

#include "pcflow/geometry/io/png.hpp"
#include "pcflow/geometry/io/write_points.hpp"
#include "support/cli.hpp"
#include "support/data.hpp"

using pcflow::test::runCli;

namespace {

// A sampled torus with its normals and a scalar column, as a PLY file.
void writeTorus(const std::filesystem::path& file) {
  pcflow::PointTable table;
  for (int i = 0; i < 2000; ++i) {
    const double u = 2 * 3.14159265358979 * (i % 50) / 50, v = 2 * 3.14159265358979 * (i / 50) / 40;
    table.positions.emplace_back((1 + 0.35 * std::cos(v)) * std::cos(u), (1 + 0.35 * std::cos(v)) * std::sin(u),
                                 0.35 * std::sin(v));
  }
  std::vector<double> height;
  for (const auto& p : table.positions) height.push_back(p.z());
  table.columns.push_back({.name = "height", .width = 1, .values = pcflow::ColumnValues(height)});
  pcflow::writePoints(table, file, pcflow::PointFormat::ply);
}

}  // namespace

TEST_CASE("pcflow render writes a PNG with the Render node's options", "[cli][render]") {
  pcflow::test::TempDir work;
  writeTorus(work / "torus.ply");
  const auto result = runCli({"render", (work / "torus.ply").string(), "--color", "height", "--colormap", "coolwarm",
                              "--size", "[300, 200]", "--view", "top", "--progress", "none"},
                             {.cwd = work.path()});
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  CHECK(result.out == "wrote torus.png\n");  // next to where it ran, named after the file
  const pcflow::RgbImage image = pcflow::readPng(work / "torus.png");
  CHECK(image.width == 300);
  CHECK(image.height == 200);
  const auto flags = runCli({"render", (work / "torus.ply").string(), "-o", (work / "b.png").string(), "--no-boundary",
                             "--splat", "3", "--set", "render.title=torus", "--progress", "none"});
  CHECK(flags.exitCode == 0);
  CHECK(std::filesystem::exists(work / "b.png"));
}

TEST_CASE("pcflow render reports bad options and files, and writes nothing", "[cli][render][bad_input]") {
  pcflow::test::TempDir work;
  writeTorus(work / "torus.ply");
  const auto view = runCli({"render", (work / "torus.ply").string(), "-o", (work / "x.png").string(), "--view", "diagonal"});
  CHECK(view.exitCode == 2);
  CHECK_THAT(view.err, Catch::Contains("view") && Catch::Contains("iso"));
  const auto column = runCli({"render", (work / "torus.ply").string(), "-o", (work / "x.png").string(), "--color", "heigth",
                              "--progress", "none"});
  CHECK(column.exitCode == 1);
  CHECK_THAT(column.err, Catch::Contains("heigth") && Catch::Contains("height"));
  const auto missing = runCli({"render", (work / "nope.ply").string(), "-o", (work / "x.png").string()});
  CHECK(missing.exitCode == 1);
  CHECK_THAT(missing.err, Catch::Contains("nope.ply"));
  CHECK(!std::filesystem::exists(work / "x.png"));
}

TEST_CASE("pcflow view writes one page with every file as a layer", "[cli][viewer]") {
  pcflow::test::TempDir work;
  writeTorus(work / "torus.ply");
  pcflow::test::writeFile(work / "tri.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const auto result = runCli({"view", (work / "torus.ply").string(), (work / "tri.off").string(), "-o",
                              (work / "view.html").string(), "--budget", "1000"});
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  // the torus keeps its share of 998, the triangle (share 2) its one triangle
  CHECK_THAT(result.out, Catch::Contains("2 layers, 1001 of 2003 points"));
  const std::string html = pcflow::test::readFile(work / "view.html");
  CHECK_THAT(html, Catch::Contains("showing 1,001 of 2,003 points"));
  CHECK_THAT(html, Catch::Contains("torus.ply") && Catch::Contains("tri.off") && Catch::Contains("height"));
  CHECK(html.find("<script src") == std::string::npos);  // nothing loaded from elsewhere
  const auto missing = runCli({"view", (work / "nope.ply").string(), "-o", (work / "v2.html").string()});
  CHECK(missing.exitCode == 1);
  CHECK(!std::filesystem::exists(work / "v2.html"));
}

TEST_CASE("pcflow render and view draw a mesh from a .normals file next to it, with those normals", "[cli][render][viewer]") {
  pcflow::test::TempDir work;
  std::string normals;
  for (int i = 0; i < 4; ++i) normals += "0 0 1\n";
  pcflow::test::writeFile(work / "quad.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  pcflow::test::writeFile(work / "quad.normals", normals);
  const auto render = runCli({"render", (work / "quad.normals").string(), "-o", (work / "quad.png").string(), "--color",
                              "normal", "--progress", "none"});
  INFO(render.err);
  CHECK(render.exitCode == 0);
  CHECK_THAT(render.err, Catch::Contains("normals attached from quad.normals"));
  const auto view = runCli({"view", (work / "quad.normals").string(), "-o", (work / "quad.html").string()});
  INFO(view.err);
  CHECK(view.exitCode == 0);
  CHECK_THAT(pcflow::test::readFile(work / "quad.html"), Catch::Contains("\"shownTriangles\":2"));
}

TEST_CASE("pcflow render and view work on every file of the shared data", "[cli][render][viewer]") {
  PCFLOW_REQUIRE_DATA(data);
  pcflow::test::TempDir work;
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data)) {
    // every file but the README: bun.conf draws its scans aligned, bunny100k.normals the points it belongs to
    if (entry.path().extension() == ".md") continue;
    INFO(entry.path());
    const std::string png = (work / (entry.path().filename().string() + ".png")).string();
    const auto render = runCli({"render", entry.path().string(), "-o", png, "--size", "[240, 180]", "--progress", "none"});
    INFO(render.err);
    CHECK(render.exitCode == 0);
    CHECK(pcflow::readPng(png).width == 240);
    const std::string html = (work / (entry.path().filename().string() + ".html")).string();
    CHECK(runCli({"view", entry.path().string(), "-o", html}).exitCode == 0);
    CHECK(std::filesystem::file_size(html) > 10'000);
    ++files;
  }
  CHECK(files >= 12);
}
