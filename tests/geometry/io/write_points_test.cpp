// writePoints: every format reads back through readPoints, and a failed
// write leaves no file behind.
#include <catch2/catch.hpp>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/write_points.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::readFile;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {

PointTable sampleTable() {
  PointTable table;
  table.positions = {Vec3(0.1, 0.2, 0.3), Vec3(-1.0 / 3.0, 1e-9, 7e8)};
  table.columns.push_back({"normal", 3, ColumnValues(std::vector<double>{0, 0, 1, 0.6, 0.8, 0})});
  table.columns.push_back({"label", 1, ColumnValues(std::vector<std::int32_t>{3, -4})});
  return table;
}

}  // namespace

TEST_CASE("writePoints writes each format so that readPoints gives it back", "[io]") {
  TempDir dir;
  const PointTable table = sampleTable();
  struct Case {
    const char* name;
    PointFormat format;
    std::size_t columns;  // XYZ keeps only the normals
  };
  for (const Case& c : {Case{"out.ply", PointFormat::ply, 2}, Case{"ascii.ply", PointFormat::ply_ascii, 2},
                        Case{"out.xyz", PointFormat::xyz, 1}}) {
    INFO(c.name);
    writePoints(table, dir / c.name, c.format);
    const PointTable back = readPoints(dir / c.name);
    REQUIRE(back.positions.size() == 2);
    CHECK(back.positions[1] == table.positions[1]);
    REQUIRE(back.columns.size() == c.columns);
    CHECK(back.columns[0].values.toDoubles() == table.columns[0].values.toDoubles());
    if (c.columns == 2) {
      CHECK(back.columns[1].type() == ColumnType::i32);
      CHECK(back.columns[1].values == table.columns[1].values);
    }
  }
  CHECK(dir.entries().size() == 3);  // no temp files left
}

TEST_CASE("a table the writer rejects leaves the older file and no temp file", "[io]") {
  TempDir dir;
  const auto file = dir / "out.ply";
  writeFile(file, "previous run");
  PointTable table = sampleTable();
  table.columns[1].values.resize(1);  // one label short
  const FormatError error = formatErrorOf([&] { writePoints(table, file); });
  CHECK(error.file() == file.string());
  CHECK_THAT(error.what(), Contains("column 'label' has 1 rows for 2 points"));
  CHECK(readFile(file) == "previous run");
  CHECK(dir.entries() == std::vector<std::string>{"out.ply"});
}
