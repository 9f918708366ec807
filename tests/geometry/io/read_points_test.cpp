// readPoints / probeColumns: dispatch, the shared finite-coordinate check,
// and every real file in ../shared/data (counts from its README, first
// points copied from the files' text).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/xyz.hpp"
#include "support/data.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {

struct Box {
  Vec3 min, max;
};

Box boundingBox(const PointTable& table) {
  Box box{Vec3::Constant(std::numeric_limits<double>::infinity()),
          Vec3::Constant(-std::numeric_limits<double>::infinity())};
  for (const Vec3& p : table.positions) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

std::vector<std::string> columnNames(const PointTable& table) {
  std::vector<std::string> names;
  for (const ColumnData& column : table.columns) names.push_back(column.name);
  return names;
}

// The largest | |n| - 1 | over a width-3 column. Components printed with 6
// significant digits are off by at most 5e-7 each, so a unit normal's norm
// is off by at most sqrt(3) * 5e-7 < 1e-6.
double worstUnitError(const ColumnData& normal) {
  double worst = 0;
  for (std::size_t i = 0; i + 2 < normal.values.size(); i += 3) {
    const Vec3 n(normal.values[i], normal.values[i + 1], normal.values[i + 2]);
    worst = std::max(worst, std::abs(n.norm() - 1));
  }
  return worst;
}

}  // namespace

TEST_CASE("readPoints reads every real file with the README's point counts", "[io]") {
  PCFLOW_REQUIRE_DATA(dir);
  struct Expected {
    const char* file;
    std::size_t points;
    Vec3 first;  // the first vertex as the file's text has it (ascii files)
    std::vector<std::string> columns;
  };
  // Ascii files: from_chars reads "-0.06325" as the double nearest to it,
  // which is what the literal below is, so the comparison is exact.
  const std::vector<Expected> files{
      {"bun000.ply", 40256, Vec3(-0.06325, 0.0359793, 0.0420873), {}},
      {"bun045.ply", 40097, Vec3(-0.0075, 0.0342091, 0.0703997), {}},
      {"bun_zipper_res3.ply", 1889, Vec3(-0.0369122, 0.127512, 0.00276757), {"confidence", "intensity"}},
      {"bun_zipper_res4.ply", 453, Vec3(-0.0312216, 0.126304, 0.00514924), {"confidence", "intensity"}},
      {"bunny.pcd", 397, Vec3(0.0054216, 0.11349, 0.040749), {}},
      {"fandisk.off", 6475, Vec3(0.1696, 0.04095, -0.0471), {}},
      {"kitten.xyz", 5210, Vec3(-0.0721898, -0.159749, -0.108444), {"normal"}},
      {"bunny100k.xyz", 100000, Vec3(-1.055621, -0.008077, 0.508772), {}},
      {"lamppost.pcd", 1771, Vec3(-10, 0, 0), {}},
  };
  for (const Expected& expected : files) {
    INFO(expected.file);
    const PointTable table = readPoints(dir / expected.file);
    CHECK(table.positions.size() == expected.points);
    REQUIRE_FALSE(table.positions.empty());
    CHECK(table.positions[0] == expected.first);
    CHECK(columnNames(table) == expected.columns);
    CHECK(table.warnings.empty());
    // The header-only probe promises what the full read delivers.
    CHECK(probeColumns(dir / expected.file) == expected.columns);
  }
}

TEST_CASE("the real scans have the extents their README describes", "[io]") {
  PCFLOW_REQUIRE_DATA(dir);
  SECTION("fandisk.off fills its normalised box") {
    // The README rounds the box to [-0.46, 0.46] x [-0.26, 0.26] x [-0.5, 0.5];
    // the extreme coordinates in the file's text are +-0.4603, +-0.25555, +-0.5.
    const Box box = boundingBox(readPoints(dir / "fandisk.off"));
    CHECK(box.min == Vec3(-0.4603, -0.25555, -0.5));
    CHECK(box.max == Vec3(0.4603, 0.25555, 0.5));
  }
  SECTION("bun000.ply is the bunny seen from the front, about 0.15 m across") {
    // Extremes of the text: x -0.09475..0.061, y 0.0357363..0.18794.
    const Box box = boundingBox(readPoints(dir / "bun000.ply"));
    CHECK(box.min.x() == -0.09475);
    CHECK(box.max.y() == 0.18794);
  }
  SECTION("bunny100k.xyz is the rescaled bunny") {
    const Box box = boundingBox(readPoints(dir / "bunny100k.xyz"));
    CHECK(box.min == Vec3(-1.893508, -0.338422, -1.236789));
    CHECK(box.max == Vec3(1.220129, 2.745177, 1.175665));
  }
  SECTION("lamppost.pcd is a 1.4 x 1.0 x 5.9 m object") {
    const Vec3 size = [&] {
      const Box box = boundingBox(readPoints(dir / "lamppost.pcd"));
      return Vec3(box.max - box.min);
    }();
    CHECK(size.x() == Approx(1.40625).margin(1e-6));  // -11.171875 .. -9.765625, exact in float
    CHECK(size.y() == Approx(0.96875).margin(1e-6));  // -0.375 .. 0.59375
    CHECK(size.z() == Approx(5.915).margin(1e-3));
  }
  SECTION("room_scan1.pcd (binary_compressed) is a 29 x 14 x 3 m room") {
    const PointTable table = readPoints(dir / "room_scan1.pcd");
    REQUIRE(table.positions.size() == 112586);
    CHECK(table.columns.empty());
    // The first point, decoded independently of pcflow (a Python LZF decoder
    // over the same bytes): floats, so compared in float.
    CHECK(static_cast<float>(table.positions[0].x()) == 0.10718189924955368f);
    CHECK(static_cast<float>(table.positions[0].y()) == 0.0529458187520504f);
    CHECK(static_cast<float>(table.positions[0].z()) == 1.6857659816741943f);
    // A point-major misreading of the field-major data would mix x, y and z
    // and give neither the first point nor these extents.
    const Box box = boundingBox(table);
    const Vec3 size = box.max - box.min;
    CHECK(size.x() == Approx(29.25).margin(0.01));
    CHECK(size.y() == Approx(14.47).margin(0.01));
    CHECK(size.z() == Approx(3.06).margin(0.01));
  }
}

TEST_CASE("the real files' extra columns hold what their headers say", "[io]") {
  PCFLOW_REQUIRE_DATA(dir);
  SECTION("bun_zipper_res3 confidence and intensity") {
    const PointTable table = readPoints(dir / "bun_zipper_res3.ply");
    const ColumnData* confidence = table.find("confidence");
    const ColumnData* intensity = table.find("intensity");
    REQUIRE(confidence);
    REQUIRE(intensity);
    CHECK(confidence->type() == ColumnType::f32);  // property float: kept as a float
    CHECK(confidence->values.size() == 1889);
    CHECK(confidence->values[0] == static_cast<double>(0.850855f));  // the first vertex line's 4th and 5th values
    CHECK(intensity->values[0] == 0.5);
  }
  SECTION("kitten.xyz carries unit normals") {
    const PointTable table = readPoints(dir / "kitten.xyz");
    const ColumnData* normal = table.find("normal");
    REQUIRE(normal);
    CHECK(normal->width == 3);
    CHECK(normal->values[0] == 0.340472);
    CHECK(worstUnitError(*normal) < 1e-6);  // 6 printed digits, see worstUnitError
  }
  SECTION("bunny100k.normals gives one unit normal per point of bunny100k.xyz") {
    const std::vector<ColumnData> columns = readColumnsText(dir / "bunny100k.normals", {"nx", "ny", "nz"});
    REQUIRE(columns.size() == 1);
    CHECK(columns[0].name == "normal");
    CHECK(columns[0].values.size() == 3 * 100000);
    CHECK(columns[0].values[0] == 0.925563);
    CHECK(worstUnitError(columns[0]) < 1e-6);
  }
}

TEST_CASE("readPoints dispatches on the extension, ignoring case", "[io]") {
  TempDir dir;
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n1 2 3\n";
  const std::string pcd = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
  const std::vector<std::pair<std::string, std::string>> files{
      {"a.PLY", ply},         {"b.Xyz", "1 2 3\n"},          {"c.TXT", "1,2,3\n"},
      {"d.pts", "1\n1 2 3\n"}, {"e.PCD", pcd},               {"f.Off", "OFF\n1 0 0\n1 2 3\n"},
      {"g.OBJ", "v 1 2 3\n"},
  };
  for (const auto& [name, text] : files) {
    INFO(name);
    writeFile(dir / name, text);
    const PointTable table = readPoints(dir / name);
    REQUIRE(table.positions.size() == 1);
    CHECK(table.positions[0] == Vec3(1, 2, 3));
  }
}

TEST_CASE("readPoints reports unknown extensions and unreadable files", "[io]") {
  TempDir dir;
  SECTION("an unknown extension lists the supported ones") {
    writeFile(dir / "cloud.las", "LASF");
    CHECK_THAT(formatErrorOf([&] { readPoints(dir / "cloud.las"); }).what(),
               Contains("unknown point file extension '.las' (supported: .ply .xyz .txt .pts .pcd .off .obj .conf)"));
  }
  SECTION("no extension") {
    writeFile(dir / "cloud", "1 2 3\n");
    CHECK_THAT(formatErrorOf([&] { readPoints(dir / "cloud"); }).what(), Contains("no file extension"));
  }
  SECTION("a missing file") {
    const auto missing = dir / "x.ply";
    const FormatError error = formatErrorOf([&] { readPoints(missing); });
    CHECK(error.file() == missing.string());
    CHECK_THAT(error.what(), Contains("cannot open '" + missing.string() + "': No such file or directory"));
  }
  SECTION("a folder") {
    std::filesystem::create_directory(dir / "folder.xyz");
    CHECK_THAT(formatErrorOf([&] { readPoints(dir / "folder.xyz"); }).what(), Contains("Is a directory"));
  }
  SECTION("a columns option on a format with a header") {
    writeFile(dir / "a.off", "OFF\n1 0 0\n1 2 3\n");
    CHECK_THAT(formatErrorOf([&] { readPoints(dir / "a.off", {.columns = {"x", "y", "z"}}); }).what(),
               Contains("applies only to text point files"));
  }
}

TEST_CASE("non-finite coordinates are an error unless dropInvalid drops them", "[io]") {
  TempDir dir;
  // Points 1 and 3 are invalid; the normal of each point is (i, 0, 0) so
  // the surviving rows show which points were kept.
  const auto xyz = dir / "nan.xyz";
  writeFile(xyz, "0 0 0 0 0 0\nnan 1 1 1 0 0\n2 2 2 2 0 0\n3 inf 3 3 0 0\n4 4 4 4 0 0\n");
  SECTION("an error naming the first invalid point and the option") {
    const FormatError error = formatErrorOf([&] { readPoints(xyz); });
    CHECK_THAT(error.what(), Contains("2 points have non-finite coordinates, the first is point 1"));
    CHECK_THAT(error.what(), Contains("drop_invalid: true"));
  }
  SECTION("dropInvalid removes them from positions and columns, with a warning") {
    const PointTable table = readPoints(xyz, {.dropInvalid = true});
    REQUIRE(table.positions.size() == 3);
    CHECK(table.positions[0] == Vec3(0, 0, 0));
    CHECK(table.positions[1] == Vec3(2, 2, 2));
    CHECK(table.positions[2] == Vec3(4, 4, 4));
    REQUIRE(table.columns.size() == 1);
    CHECK(table.columns[0].values.toDoubles() == std::vector<double>{0, 0, 0, 2, 0, 0, 4, 0, 0});
    REQUIRE(table.warnings.size() == 1);
    CHECK(table.warnings[0] == "dropped 2 points with non-finite coordinates");
  }
  SECTION("the same check runs for binary formats") {
    // A binary PLY whose second vertex has a NaN y.
    std::string ply =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\n"
        "property double y\nproperty double z\nend_header\n";
    for (double v : {1.0, 2.0, 3.0, 4.0, std::numeric_limits<double>::quiet_NaN(), 6.0}) {
      char bytes[8];
      std::memcpy(bytes, &v, 8);
      ply.append(bytes, 8);
    }
    writeFile(dir / "nan.ply", ply);
    CHECK_THAT(formatErrorOf([&] { readPoints(dir / "nan.ply"); }).what(),
               Contains("1 point has non-finite coordinates, the first is point 1"));
    const PointTable table = readPoints(dir / "nan.ply", {.dropInvalid = true});
    REQUIRE(table.positions.size() == 1);
    CHECK(table.warnings == std::vector<std::string>{"dropped 1 point with non-finite coordinates"});
  }
}

TEST_CASE("an empty cloud is not an error at this layer", "[io]") {
  TempDir dir;
  writeFile(dir / "empty.xyz", "");
  writeFile(dir / "empty.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nPOINTS 0\nDATA binary\n");
  CHECK(readPoints(dir / "empty.xyz").positions.empty());
  CHECK(readPoints(dir / "empty.pcd").positions.empty());
}

TEST_CASE("TextScanner splits lines at LF, CRLF and a lone CR", "[io][bad_input]") {
  // issue 14, W1: an XYZ file with CR-only line endings read as 1 point
  auto lines = [](std::string_view text) {
    std::vector<std::string> out;
    TextScanner scanner(text, "test");
    while (scanner.nextLine()) out.emplace_back(scanner.line());
    return out;
  };
  const std::vector<std::string> expected = {"1 2 3", "4 5 6", "7 8 9"};
  CHECK(lines("1 2 3\n4 5 6\n7 8 9\n") == expected);
  CHECK(lines("1 2 3\r\n4 5 6\r\n7 8 9\r\n") == expected);
  CHECK(lines("1 2 3\r4 5 6\r7 8 9\r") == expected);
  CHECK(lines("1 2 3\r4 5 6\n7 8 9") == expected);  // mixed
  CHECK(lines("1 2 3  \r\n\r\n") == std::vector<std::string>{"1 2 3", ""});
}
