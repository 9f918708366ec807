// readXyz / writeXyz / readColumnsText on text files the tests write, so
// every expected value is the decimal the file holds (from_chars parses a
// decimal to the nearest double, the same one the literal in the test gives).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/xyz.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {

PointTable readXyzText(const TempDir& dir, const std::string& text, const ReadOptions& options = {}) {
  return test::readWritten(dir, "points.xyz", text, readXyz, options);
}

}  // namespace

TEST_CASE("readXyz skips comments and blank lines and accepts commas, tabs and CRLF", "[io]") {
  TempDir dir;
  const PointTable table = readXyzText(dir,
                                       "# exported by hand\r\n"
                                       "\r\n"
                                       "1, 2, 3\r\n"
                                       "4,5,6\r\n"
                                       "   \t\r\n"
                                       "  7\t8   -9.5e-3  \r\n"
                                       "# trailing comment\n"
                                       "+1 .5 -0\n");
  REQUIRE(table.positions.size() == 4);
  CHECK(table.positions[0] == Vec3(1, 2, 3));
  CHECK(table.positions[1] == Vec3(4, 5, 6));
  CHECK(table.positions[2] == Vec3(7, 8, -9.5e-3));
  CHECK(table.positions[3] == Vec3(1, 0.5, 0));
  CHECK(table.columns.empty());
  CHECK(table.warnings.empty());
}

TEST_CASE("readXyz reads 6 values per row as x y z nx ny nz", "[io]") {
  TempDir dir;
  const PointTable table = readXyzText(dir, "1 2 3 0 0 1\n4 5 6 0.6 0.8 0\n");
  REQUIRE(table.positions.size() == 2);
  CHECK(table.positions[1] == Vec3(4, 5, 6));
  REQUIRE(table.columns.size() == 1);
  CHECK(table.columns[0].name == "normal");
  CHECK(table.columns[0].width == 3);
  CHECK(table.columns[0].type() == ColumnType::f64);
  CHECK(table.columns[0].values.toDoubles() == std::vector<double>{0, 0, 1, 0.6, 0.8, 0});
}

TEST_CASE("readXyz reports a row whose value count differs from the first", "[io]") {
  TempDir dir;
  // Line 1 comment, lines 2-3 rows of 3, line 4 a row of 4.
  const FormatError error =
      formatErrorOf([&] { readXyzText(dir, "# c\n1 2 3\n4 5 6\n7 8 9 10\n1 2 3\n"); });
  CHECK(error.line() == 4);
  CHECK_THAT(error.what(), Contains("the row has 4 values, the first row (line 2) has 3"));
}

TEST_CASE("readXyz rejects unparsable numbers and unknown row widths", "[io]") {
  TempDir dir;
  SECTION("a bad number, with its line") {
    const FormatError error = formatErrorOf([&] { readXyzText(dir, "1 2 3\n4 five 6\n"); });
    CHECK(error.line() == 2);
    CHECK_THAT(error.what(), Contains("'five' is not a number"));
  }
  SECTION("5 values without a columns option") {
    const FormatError error = formatErrorOf([&] { readXyzText(dir, "1 2 3 4 5\n"); });
    CHECK(error.line() == 1);
    CHECK_THAT(error.what(), Contains("5 values per row"));
    CHECK_THAT(error.what(), Contains("'columns'"));
  }
}

TEST_CASE("readXyz names the values of a row with options.columns", "[io]") {
  TempDir dir;
  SECTION("extra scalar columns, in any order") {
    const PointTable table = readXyzText(dir, "0.5 1 2 3 0 1 0\n0.25 4 5 6 1 0 0\n",
                                         {.columns = {"intensity", "x", "y", "z", "nx", "ny", "nz"}});
    REQUIRE(table.positions.size() == 2);
    CHECK(table.positions[0] == Vec3(1, 2, 3));
    REQUIRE(table.columns.size() == 2);
    CHECK(table.columns[0].name == "intensity");
    CHECK(table.columns[0].values.toDoubles() == std::vector<double>{0.5, 0.25});
    CHECK(table.columns[1].name == "normal");
    CHECK(table.columns[1].values.toDoubles() == std::vector<double>{0, 1, 0, 1, 0, 0});
  }
  SECTION("x y z are required") {
    CHECK_THAT(formatErrorOf([&] {
                 readXyzText(dir, "0 0 1\n", {.columns = {"nx", "ny", "nz"}});
               }).what(),
               Contains("no 'x' field"));
  }
  SECTION("the rows must have as many values as there are names") {
    const FormatError error = formatErrorOf(
        [&] { readXyzText(dir, "1 2 3\n", {.columns = {"x", "y", "z", "intensity"}}); });
    CHECK(error.line() == 1);
    CHECK_THAT(error.what(), Contains("the 'columns' option names 4"));
  }
}

TEST_CASE("readXyz takes a single-count first row (.pts) as the point count", "[io]") {
  TempDir dir;
  SECTION("matching count: no warning") {
    const PointTable table = readXyzText(dir, "2\n1 2 3\n4 5 6\n");
    CHECK(table.positions.size() == 2);
    CHECK(table.warnings.empty());
  }
  SECTION("disagreeing count: a warning, the rows win") {
    const PointTable table = readXyzText(dir, "3\n1 2 3\n4 5 6\n");
    CHECK(table.positions.size() == 2);
    REQUIRE(table.warnings.size() == 1);
    CHECK_THAT(table.warnings[0], Contains("says 3 points, the file has 2"));
  }
}

TEST_CASE("readXyz of a file with no rows is an empty table", "[io]") {
  TempDir dir;
  const PointTable table = readXyzText(dir, "# nothing here\n\n");
  CHECK(table.positions.empty());
  CHECK(table.columns.empty());
}

TEST_CASE("writeXyz then readXyz gives positions and normals back exactly", "[io]") {
  // Doubles with no short decimal form: exact only if every digit needed is written.
  PointTable table;
  table.positions = {Vec3(0.1, 1.0 / 3.0, -1e-300), Vec3(std::numbers::pi, 1e300, 5e-324)};
  table.columns.push_back({"normal", 3, ColumnValues(std::vector<double>{1 / std::sqrt(3.0), 1 / std::sqrt(3.0),
                                                                       -1 / std::sqrt(3.0), 0, 0.6, 0.8})});
  table.columns.push_back({"curvature", 1, ColumnValues(std::vector<double>{1, 2})});  // XYZ has no place for it
  TempDir dir;
  const auto file = dir / "round.xyz";
  {
    std::ostringstream out;
    writeXyz(table.view(), out);
    writeFile(file, out.str());
  }
  const PointTable back = readXyz(file);
  REQUIRE(back.positions.size() == 2);
  CHECK(back.positions[0] == table.positions[0]);
  CHECK(back.positions[1] == table.positions[1]);
  REQUIRE(back.columns.size() == 1);
  CHECK(back.columns[0].name == "normal");
  CHECK(back.columns[0].values == table.columns[0].values);
}

TEST_CASE("readColumnsText reads rows aligned with another file's points", "[io]") {
  TempDir dir;
  const auto file = dir / "points.normals";
  SECTION("nx ny nz become the normal column") {
    writeFile(file, "0 0 1\r\n0.6 0.8 0\r\n");
    const std::vector<ColumnData> columns = readColumnsText(file, {"nx", "ny", "nz"});
    REQUIRE(columns.size() == 1);
    CHECK(columns[0].name == "normal");
    CHECK(columns[0].width == 3);
    CHECK(columns[0].values.toDoubles() == std::vector<double>{0, 0, 1, 0.6, 0.8, 0});
  }
  SECTION("x y z are plain columns here: there are no positions") {
    writeFile(file, "1 2 3 4\n");
    const std::vector<ColumnData> columns = readColumnsText(file, {"x", "y", "z", "w"});
    REQUIRE(columns.size() == 4);
    CHECK(columns[0].name == "x");
    CHECK(columns[3].values.toDoubles() == std::vector<double>{4});
  }
  SECTION("a row with another count is an error with its line") {
    writeFile(file, "0 0 1\n0 1\n");
    const FormatError error = formatErrorOf([&] { readColumnsText(file, {"nx", "ny", "nz"}); });
    CHECK(error.line() == 2);
  }
  SECTION("names that do not match the rows") {
    writeFile(file, "0 0 1\n");
    CHECK_THAT(formatErrorOf([&] { readColumnsText(file, {"a", "b"}); }).what(),
               Contains("2 column names were given"));
  }
}

TEST_CASE("probeXyzColumns looks at the first row or the columns option", "[io]") {
  TempDir dir;
  const auto file = dir / "probe.xyz";
  writeFile(file, "# header comment\n1 2 3 0 0 1\nthis line is never read\n");
  CHECK(probeXyzColumns(file) == std::vector<std::string>{"normal"});
  CHECK(probeXyzColumns(file, {.columns = {"x", "y", "z", "a", "b", "c"}}) ==
        std::vector<std::string>{"a", "b", "c"});
}
