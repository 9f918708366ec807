// readOff / readObjVertices on small files the tests write (fandisk.off is
// read in read_points_test.cpp).
#include <catch2/catch.hpp>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/off.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {

PointTable readOffText(const TempDir& dir, const std::string& text) { return test::readWritten(dir, "mesh.off", text, readOff); }

PointTable readObjText(const TempDir& dir, const std::string& text) {
  return test::readWritten(dir, "mesh.obj", text, readObjVertices);
}

}  // namespace

TEST_CASE("readOff reads the vertices and ignores the faces", "[io]") {
  TempDir dir;
  SECTION("counts on their own line, comments and blank lines") {
    const PointTable table = readOffText(dir,
                                         "OFF\n"
                                         "# a tetrahedron\n"
                                         "4 4 6\n"
                                         "\n"
                                         "0 0 0\n"
                                         "1 0 0  # a trailing comment\n"
                                         "0 1 0\r\n"
                                         "0 0 1.5\n"
                                         "3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n");
    REQUIRE(table.positions.size() == 4);
    CHECK(table.positions[1] == Vec3(1, 0, 0));
    CHECK(table.positions[3] == Vec3(0, 0, 1.5));
    CHECK(table.columns.empty());
  }
  SECTION("counts on the OFF line") {
    const PointTable table = readOffText(dir, "OFF 2 0 0\n-1 -2 -3\n4 5 6\n");
    REQUIRE(table.positions.size() == 2);
    CHECK(table.positions[0] == Vec3(-1, -2, -3));
  }
}

TEST_CASE("readOff reads NOFF normals and COFF colours", "[io]") {
  TempDir dir;
  SECTION("NOFF") {
    const PointTable table = readOffText(dir, "NOFF\n2 0 0\n1 2 3 0 0 1\n4 5 6 0.6 0.8 0\n");
    REQUIRE(table.positions.size() == 2);
    CHECK(table.positions[1] == Vec3(4, 5, 6));
    REQUIRE(table.columns.size() == 1);
    CHECK(table.columns[0].name == "normal");
    CHECK(table.columns[0].values.toDoubles() == std::vector<double>{0, 0, 1, 0.6, 0.8, 0});
  }
  SECTION("COFF with r g b a") {
    const PointTable table = readOffText(dir, "COFF\n2 1 0\n1 2 3 255 0 0 128\n4 5 6 0 255 0 255\n3 0 1 1\n");
    REQUIRE(table.columns.size() == 2);
    CHECK(table.columns[0].name == "color");
    CHECK(table.columns[0].values.toDoubles() == std::vector<double>{255, 0, 0, 0, 255, 0});
    CHECK(table.columns[1].name == "alpha");
    CHECK(table.columns[1].values.toDoubles() == std::vector<double>{128, 255});
  }
}

TEST_CASE("readOff rejects files that disagree with their header", "[io]") {
  TempDir dir;
  SECTION("fewer vertex lines than the count") {
    CHECK_THAT(formatErrorOf([&] { readOffText(dir, "OFF\n3 0 0\n0 0 0\n1 1 1\n"); }).what(),
               Contains("expected 3 vertices, the file ends after 2"));
  }
  SECTION("a vertex line with a wrong number of values") {
    const FormatError error = formatErrorOf([&] { readOffText(dir, "NOFF\n2 0 0\n0 0 0 0 0 1\n1 1 1\n"); });
    CHECK(error.line() == 4);
    CHECK_THAT(error.what(), Contains("vertex line has 3 values, expected 6"));
  }
  SECTION("not an OFF file") {
    const FormatError error = formatErrorOf([&] { readOffText(dir, "ply\nformat ascii 1.0\n"); });
    CHECK(error.line() == 1);
    CHECK_THAT(error.what(), Contains("not an OFF file"));
  }
}

TEST_CASE("readObjVertices reads v lines and pairs vn only when the counts match", "[io]") {
  TempDir dir;
  SECTION("as many vn as v: normals") {
    const PointTable table = readObjText(dir,
                                         "# exported\nmtllib a.mtl\no cube\n"
                                         "v 1 2 3\nv 4 5 6 1.0\n"
                                         "vt 0.5 0.5\n"
                                         "vn 0 0 1\nvn 0 1 0\n"
                                         "f 1//1 2//2 1//1\n");
    REQUIRE(table.positions.size() == 2);
    CHECK(table.positions[0] == Vec3(1, 2, 3));
    CHECK(table.positions[1] == Vec3(4, 5, 6));  // the w of "v x y z w" is not a coordinate
    REQUIRE(table.columns.size() == 1);
    CHECK(table.columns[0].name == "normal");
    CHECK(table.columns[0].values.toDoubles() == std::vector<double>{0, 0, 1, 0, 1, 0});
    CHECK(table.warnings.empty());
  }
  SECTION("another number of vn: no normals, a warning") {
    const PointTable table = readObjText(dir, "v 1 2 3\nv 4 5 6\nv 7 8 9\nvn 0 0 1\nf 1//1 2//1 3//1\n");
    CHECK(table.positions.size() == 3);
    CHECK(table.columns.empty());
    REQUIRE(table.warnings.size() == 1);
    CHECK_THAT(table.warnings[0], Contains("ignored 1 vn normals"));
  }
  SECTION("vertex colours") {
    const PointTable table = readObjText(dir, "v 1 2 3 0.5 0.25 1\nv 4 5 6 0 0 0\n");
    REQUIRE(table.columns.size() == 1);
    CHECK(table.columns[0].name == "color");
    CHECK(table.columns[0].values.toDoubles() == std::vector<double>{0.5, 0.25, 1, 0, 0, 0});
  }
  SECTION("a v line with two values") {
    const FormatError error = formatErrorOf([&] { readObjText(dir, "v 1 2 3\nv 1 2\n"); });
    CHECK(error.line() == 2);
  }
}

TEST_CASE("probeOffColumns and probeObjColumns read the first lines only", "[io]") {
  TempDir dir;
  const auto off = dir / "probe.off";
  writeFile(off, "NOFF\n1000000 0 0\n");  // the vertices are missing: a full read would fail
  CHECK(probeOffColumns(off) == std::vector<std::string>{"normal"});
  const auto obj = dir / "probe.obj";
  writeFile(obj, "v 1 2 3\nvn 0 0 1\n");
  CHECK(probeObjColumns(obj) == std::vector<std::string>{"normal"});
}
