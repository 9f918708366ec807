// readPly / writePly on files the tests write byte by byte, so every
// expected value is known exactly (the real scans are read in
// read_points_test.cpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/ply.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {

// Appends the bytes of `value` in the requested byte order.
template <class T>
void put(std::string& out, T value, bool bigEndian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (bigEndian != (std::endian::native == std::endian::big)) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

const ColumnData& column(const PointTable& table, const std::string& name) {
  const ColumnData* found = table.find(name);
  REQUIRE(found != nullptr);
  return *found;
}

// A binary PLY with every scalar type name, a list property inside the
// vertex element, and list elements both before (face) and after
// (range_grid) the vertex element: the vertex data is only found if both
// lists are walked with the right count and item sizes.
std::string binaryPly(bool bigEndian) {
  std::string ply = std::string("ply\nformat ") +
                    (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\n"
                    "comment every scalar type\n"
                    "element face 2\n"
                    "property list uchar int vertex_indices\n"
                    "element vertex 2\n"
                    "property float x\nproperty double y\nproperty float64 z\n"
                    "property char c8\nproperty uchar u8\nproperty short s16\nproperty ushort u16\n"
                    "property int s32\nproperty uint u32\nproperty float32 f32\n"
                    "property list uint8 float vlist\n"
                    "property int8 a8\nproperty uint8 b8\nproperty int16 a16\nproperty uint16 b16\n"
                    "property int32 a32\nproperty uint32 b32\n"
                    "element range_grid 3\n"
                    "property list uchar int vertex_indices\n"
                    "end_header\n";
  // face 0: 3 indices, face 1: 4 indices (of the 2 vertices)
  put<std::uint8_t>(ply, 3, bigEndian);
  for (std::int32_t i : {0, 1, 1}) put(ply, i, bigEndian);
  put<std::uint8_t>(ply, 4, bigEndian);
  for (std::int32_t i : {1, 0, 1, 0}) put(ply, i, bigEndian);
  // vertex 0
  put(ply, 1.5f, bigEndian);
  put(ply, 0.1, bigEndian);
  put(ply, -2.25, bigEndian);
  put<std::int8_t>(ply, -5, bigEndian);
  put<std::uint8_t>(ply, 200, bigEndian);
  put<std::int16_t>(ply, -30000, bigEndian);
  put<std::uint16_t>(ply, 60000, bigEndian);
  put<std::int32_t>(ply, -2000000000, bigEndian);
  put<std::uint32_t>(ply, 4000000000u, bigEndian);
  put(ply, 0.25f, bigEndian);
  put<std::uint8_t>(ply, 2, bigEndian);
  put(ply, 9.5f, bigEndian);
  put(ply, 8.5f, bigEndian);
  put<std::int8_t>(ply, -128, bigEndian);
  put<std::uint8_t>(ply, 255, bigEndian);
  put<std::int16_t>(ply, -32768, bigEndian);
  put<std::uint16_t>(ply, 65535, bigEndian);
  put<std::int32_t>(ply, std::numeric_limits<std::int32_t>::min(), bigEndian);
  put<std::uint32_t>(ply, std::numeric_limits<std::uint32_t>::max(), bigEndian);
  // vertex 1, with an empty list
  put(ply, -3.0f, bigEndian);
  put(ply, 1e-300, bigEndian);
  put(ply, 7.0, bigEndian);
  put<std::int8_t>(ply, 1, bigEndian);
  put<std::uint8_t>(ply, 2, bigEndian);
  put<std::int16_t>(ply, 3, bigEndian);
  put<std::uint16_t>(ply, 4, bigEndian);
  put<std::int32_t>(ply, 5, bigEndian);
  put<std::uint32_t>(ply, 6, bigEndian);
  put(ply, -0.5f, bigEndian);
  put<std::uint8_t>(ply, 0, bigEndian);  // empty vlist
  put<std::int8_t>(ply, 7, bigEndian);
  put<std::uint8_t>(ply, 8, bigEndian);
  put<std::int16_t>(ply, 9, bigEndian);
  put<std::uint16_t>(ply, 10, bigEndian);
  put<std::int32_t>(ply, 11, bigEndian);
  put<std::uint32_t>(ply, 12, bigEndian);
  // range_grid: [7], [], [1 2]
  put<std::uint8_t>(ply, 1, bigEndian);
  put<std::int32_t>(ply, 7, bigEndian);
  put<std::uint8_t>(ply, 0, bigEndian);
  put<std::uint8_t>(ply, 2, bigEndian);
  put<std::int32_t>(ply, 1, bigEndian);
  put<std::int32_t>(ply, 2, bigEndian);
  return ply;
}

void checkBinaryPly(const PointTable& table) {
  REQUIRE(table.positions.size() == 2);
  // Floats that are exact in binary (1.5, -3, 0.25) come back exactly; the
  // doubles (0.1, 1e-300) too, since nothing is narrowed on the way.
  CHECK(table.positions[0] == Vec3(1.5, 0.1, -2.25));
  CHECK(table.positions[1] == Vec3(-3.0, 1e-300, 7.0));
  const std::vector<std::string> names{"c8", "u8", "s16", "u16", "s32", "u32", "f32",
                                       "a8", "b8", "a16", "b16", "a32", "b32"};
  REQUIRE(table.columns.size() == names.size());
  for (std::size_t c = 0; c < names.size(); ++c) {
    CHECK(table.columns[c].name == names[c]);
    CHECK(table.columns[c].width == 1);
  }
  // Each file type in the narrowest column type that holds it exactly:
  // uchar -> u8; char, short, ushort, int -> i32; float -> f32; uint -> f64.
  using enum ColumnType;
  const std::vector<ColumnType> types{i32, u8, i32, i32, i32, f64, f32, i32, u8, i32, i32, i32, f64};
  for (std::size_t c = 0; c < names.size(); ++c) {
    INFO("column " << names[c]);
    CHECK(table.columns[c].type() == types[c]);
  }
  const std::vector<double> first{-5, 200, -30000, 60000, -2000000000, 4000000000.0, 0.25,
                                  -128, 255, -32768, 65535, -2147483648.0, 4294967295.0};
  const std::vector<double> second{1, 2, 3, 4, 5, 6, -0.5, 7, 8, 9, 10, 11, 12};
  for (std::size_t c = 0; c < names.size(); ++c) {
    INFO("column " << names[c]);
    CHECK(table.columns[c].values.toDoubles() == std::vector<double>{first[c], second[c]});
  }
  REQUIRE(table.warnings.size() == 1);
  CHECK_THAT(table.warnings[0], Contains("vlist"));
}

PointTable readPlyText(const TempDir& dir, const std::string& text) { return test::readWritten(dir, "test.ply", text, readPly); }

}  // namespace

TEST_CASE("readPly reads binary little- and big-endian PLY of every scalar type", "[io]") {
  TempDir dir;
  for (const bool bigEndian : {false, true}) {
    INFO((bigEndian ? "big endian" : "little endian"));
    const auto file = dir / (bigEndian ? "be.ply" : "le.ply");
    writeFile(file, binaryPly(bigEndian));
    checkBinaryPly(readPly(file));
  }
}

TEST_CASE("readPly reads ascii PLY with list elements around the vertex element", "[io]") {
  // face before and range_grid after the vertices, a list inside each
  // vertex, obj_info and comment lines, trailing blanks: each vertex value is
  // only in the right place if every list was parsed by its count.
  TempDir dir;
  const PointTable table = readPlyText(dir,
                                       "ply\n"
                                       "format ascii 1.0\n"
                                       "comment made by hand\n"
                                       "obj_info num_cols 2\n"
                                       "element face 2\n"
                                       "property list uchar int vertex_indices\n"
                                       "element vertex 3\n"
                                       "property float x\nproperty float y\nproperty float z\n"
                                       "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                       "property float confidence\n"
                                       "property list uchar float vlist\n"
                                       "element range_grid 2\n"
                                       "property list uchar int vertex_indices\n"
                                       "end_header\n"
                                       "3 0 1 2\n"
                                       "4 0 1 2 0 \n"
                                       "1 2 3 255 128 0 0.5 2 7 8 \n"
                                       "4 5 6 0 0 0 0.25 0\n"
                                       "-7 8.5 9 1 2 3 1 1 4\n"
                                       "1 7\n"
                                       "0\n");
  REQUIRE(table.positions.size() == 3);
  CHECK(table.positions[0] == Vec3(1, 2, 3));
  CHECK(table.positions[1] == Vec3(4, 5, 6));
  CHECK(table.positions[2] == Vec3(-7, 8.5, 9));
  REQUIRE(table.columns.size() == 2);
  const ColumnData& color = column(table, "color");  // red green blue -> color
  CHECK(color.width == 3);
  CHECK(color.type() == ColumnType::u8);
  CHECK(color.values.toDoubles() == std::vector<double>{255, 128, 0, 0, 0, 0, 1, 2, 3});
  const ColumnData& confidence = column(table, "confidence");
  CHECK(confidence.type() == ColumnType::f32);
  CHECK(confidence.values.toDoubles() == std::vector<double>{0.5, 0.25, 1});
  REQUIRE(table.warnings.size() == 1);
  CHECK_THAT(table.warnings[0], Contains("list property 'vlist'"));
}

TEST_CASE("readPly groups normals and NAME_x/_y/_z triplets into width-3 columns", "[io]") {
  TempDir dir;
  const PointTable table = readPlyText(dir,
                                       "ply\nformat ascii 1.0\nelement vertex 1\n"
                                       "property float nx\nproperty float x\nproperty float ny\n"
                                       "property float y\nproperty float nz\nproperty float z\n"
                                       "property float origin_x\nproperty float origin_y\n"
                                       "property float origin_z\nproperty int label\n"
                                       "property float lonely_x\n"
                                       "end_header\n"
                                       "0.5 1 0.25 2 0.125 3 10 20 30 7 99\n");
  REQUIRE(table.positions.size() == 1);
  CHECK(table.positions[0] == Vec3(1, 2, 3));
  REQUIRE(table.columns.size() == 4);
  CHECK(table.columns[0].name == "normal");  // ordered by the first field of each column
  CHECK(table.columns[0].values.toDoubles() == std::vector<double>{0.5, 0.25, 0.125});
  CHECK(table.columns[1].name == "origin");
  CHECK(table.columns[1].values.toDoubles() == std::vector<double>{10, 20, 30});
  CHECK(table.columns[2].name == "label");
  CHECK(table.columns[2].type() == ColumnType::i32);
  CHECK(table.columns[3].name == "lonely_x");  // no _y/_z partner: stays a scalar
  CHECK(table.columns[3].width == 1);
}

TEST_CASE("readPly copes with CRLF line endings and trailing blanks", "[io]") {
  TempDir dir;
  SECTION("ascii") {
    const PointTable table = readPlyText(dir,
                                         "ply\r\nformat ascii 1.0 \r\nobj_info is_mesh 0\r\n"
                                         "element vertex 2\r\nproperty float x\r\n"
                                         "property float y\r\nproperty float z  \r\n"
                                         "end_header\r\n"
                                         "-0.06325 0.0359793 0.0420873 \r\n"
                                         "1 2 3\t\r\n");
    REQUIRE(table.positions.size() == 2);
    CHECK(table.positions[0] == Vec3(-0.06325, 0.0359793, 0.0420873));
    CHECK(table.positions[1] == Vec3(1, 2, 3));
  }
  SECTION("binary data after a CRLF header") {
    // The data starts right after end_header's LF; the CR before it is part
    // of the header line, not of the data.
    std::string ply =
        "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 1\r\n"
        "property double x\r\nproperty double y\r\nproperty double z\r\nend_header\r\n";
    for (double v : {13.0, 10.0, -1.0}) put(ply, v, false);  // 13 = '\r' as a first byte
    const PointTable table = readPlyText(dir, ply);
    REQUIRE(table.positions.size() == 1);
    CHECK(table.positions[0] == Vec3(13, 10, -1));
    CHECK(table.warnings.empty());
  }
}

TEST_CASE("readPly of a vertex element with no vertices is an empty table", "[io]") {
  TempDir dir;
  const PointTable table =
      readPlyText(dir, "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                       "property float y\nproperty float z\nproperty float w\nend_header\n");
  CHECK(table.positions.empty());
  REQUIRE(table.columns.size() == 1);
  CHECK(table.columns[0].values.empty());
}

namespace {

PointTable roundTripTable() {
  PointTable table;
  // Doubles with no short decimal form, extremes and a subnormal: the
  // ascii writer must print enough digits for each to read back exactly.
  table.positions = {Vec3(0.1, 1.0 / 3.0, -1e-300), Vec3(1e300, 123456789.123456789, std::numbers::pi),
                     Vec3(5e-324, -0.0, 2.0 / 3.0), Vec3(-1.5, 1e-7, 6.02214076e23)};
  table.columns.push_back({"normal", 3, ColumnValues(std::vector<double>{0, 0, 1, 1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0,
                                                                       -1, 0, 0, 0.6, 0.8, 0})});
  table.columns.push_back({"color", 3, ColumnValues(std::vector<std::uint8_t>{255, 0, 12, 1, 2, 3, 4, 5, 6, 7, 8, 9})});
  table.columns.push_back({"label", 1, ColumnValues(std::vector<std::int32_t>{-2147483647 - 1, 2147483647, 0, -1})});
  table.columns.push_back({"curvature", 1, ColumnValues(std::vector<double>{0.1, -0.2, 1e-12, 3})});
  table.columns.push_back({"origin", 3, ColumnValues(std::vector<std::int32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11})});
  // f32 values with no short decimal form: the ascii writer prints a float's
  // shortest form, which reads back as the same float.
  table.columns.push_back({"uv", 2, ColumnValues(std::vector<float>{0.5f, 0.1f, 1.0f / 7, 2.0f / 7, 0, 1, 1, 3e-39f})});
  table.columns.push_back({"hist", 4, ColumnValues(std::vector<std::int32_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16})});
  return table;
}

void checkSameTable(const PointTable& actual, const PointTable& expected) {
  REQUIRE(actual.positions.size() == expected.positions.size());
  for (std::size_t i = 0; i < expected.positions.size(); ++i) {
    INFO("point " << i);
    CHECK(actual.positions[i] == expected.positions[i]);
  }
  REQUIRE(actual.columns.size() == expected.columns.size());
  for (std::size_t c = 0; c < expected.columns.size(); ++c) {
    INFO("column " << expected.columns[c].name);
    CHECK(actual.columns[c].name == expected.columns[c].name);
    CHECK(actual.columns[c].width == expected.columns[c].width);
    CHECK(actual.columns[c].type() == expected.columns[c].type());
    CHECK(actual.columns[c].values == expected.columns[c].values);
  }
}

}  // namespace

TEST_CASE("writePly then readPly gives the table back exactly", "[io]") {
  TempDir dir;
  const PointTable table = roundTripTable();
  for (const PlyEncoding encoding : {PlyEncoding::binary_little_endian, PlyEncoding::ascii}) {
    const bool ascii = encoding == PlyEncoding::ascii;
    INFO((ascii ? "ascii" : "binary"));
    const auto file = dir / (ascii ? "ascii.ply" : "binary.ply");
    {
      std::ofstream out(file, std::ios::binary);
      writePly(table.view(), out, encoding);
    }
    const std::string text = pcflow::test::readFile(file);
    CHECK_THAT(text, Contains(ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n"));
    CHECK_THAT(text, Contains("comment written by pcflow\nelement vertex 4\n"
                              "property double x\nproperty double y\nproperty double z\n"
                              "property double nx\nproperty double ny\nproperty double nz\n"
                              "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                              "property int label\nproperty double curvature\n"
                              "property int origin_x\nproperty int origin_y\nproperty int origin_z\n"
                              "property float uv_0\nproperty float uv_1\n"
                              "property int hist_0\n"));
    const PointTable back = readPly(file);
    checkSameTable(back, table);
    CHECK(back.warnings.empty());
  }
}

TEST_CASE("writePly rejects tables it cannot represent", "[io]") {
  std::ostringstream out;
  PointTable table;
  table.positions = {Vec3(0, 0, 0), Vec3(1, 1, 1)};
  SECTION("a column of the wrong size") {
    table.columns.push_back({"w", 1, ColumnValues(std::vector<double>{1.0})});
    CHECK_THAT(formatErrorOf([&] { writePly(table.view(), out); }).what(), Contains("column 'w' has 1 rows"));
  }
  SECTION("a column whose property would collide with another") {
    table.columns.push_back({"x", 1, ColumnValues(std::vector<double>{1.0, 2.0})});
    CHECK_THAT(formatErrorOf([&] { writePly(table.view(), out); }).what(), Contains("property 'x'"));
  }
  SECTION("a name with a blank") {
    table.columns.push_back({"two words", 1, ColumnValues(std::vector<double>{1.0, 2.0})});
    CHECK_THAT(formatErrorOf([&] { writePly(table.view(), out); }).what(), Contains("'two words'"));
  }
}

TEST_CASE("readPly reports truncated binary data with the counts", "[io]") {
  TempDir dir;
  SECTION("in the vertex element") {
    std::string ply =
        "ply\nformat binary_little_endian 1.0\nelement vertex 40\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n";
    for (int i = 0; i < 40 * 3; ++i) put(ply, static_cast<float>(i), false);
    // Cut 17 whole vertices (12 bytes each) and 5 bytes into the 18th.
    const std::size_t header = ply.find("end_header\n") + 11;
    ply.resize(header + 17 * 12 + 5);
    const FormatError error = formatErrorOf([&] { readPlyText(dir, ply); });
    CHECK_THAT(error.what(), Contains("expected 40 vertices, data ends after 17"));
  }
  SECTION("in a list element before the vertices") {
    std::string ply =
        "ply\nformat binary_big_endian 1.0\nelement face 2\nproperty list uchar int idx\n"
        "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    put<std::uint8_t>(ply, 3, true);
    for (std::int32_t i : {0, 1, 2}) put(ply, i, true);
    put<std::uint8_t>(ply, 200, true);  // says 200 indices, none follow
    CHECK_THAT(formatErrorOf([&] { readPlyText(dir, ply); }).what(),
               Contains("expected 2 'face' elements, data ends after 1"));
  }
}

TEST_CASE("readPly rejects ascii data that disagrees with the element counts", "[io]") {
  TempDir dir;
  const std::string header = "ply\nformat ascii 1.0\nelement vertex COUNT\nproperty float x\n"
                             "property float y\nproperty float z\nend_header\n";
  auto withCount = [&](int count) {
    std::string text = header;
    text.replace(text.find("COUNT"), 5, std::to_string(count));
    return text;
  };
  SECTION("fewer lines than declared") {
    CHECK_THAT(formatErrorOf([&] { readPlyText(dir, withCount(4) + "1 2 3\n4 5 6\n7 8 9\n"); }).what(),
               Contains("expected 4 vertices, data ends after 3"));
  }
  SECTION("more lines than declared") {
    // Lines 1-7 are the header, 8-9 the two declared vertices: line 10 is extra.
    const FormatError error =
        formatErrorOf([&] { readPlyText(dir, withCount(2) + "1 2 3\n4 5 6\n7 8 9\n"); });
    CHECK(error.line() == 10);
    CHECK_THAT(error.what(), Contains("data after the last element"));
  }
  SECTION("too few values on a line") {
    const FormatError error = formatErrorOf([&] { readPlyText(dir, withCount(2) + "1 2 3\n4 5\n"); });
    CHECK(error.line() == 9);
    CHECK_THAT(error.what(), Contains("too few values for element 'vertex'"));
  }
  SECTION("too many values on a line") {
    const FormatError error = formatErrorOf([&] { readPlyText(dir, withCount(1) + "1 2 3 4\n"); });
    CHECK(error.line() == 8);
    CHECK_THAT(error.what(), Contains("more values than element 'vertex' declares"));
  }
  SECTION("a list shorter than its count") {
    const FormatError error = formatErrorOf([&] {
      readPlyText(dir, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar int idx\nend_header\n"
                       "1 2 3\n3 0 1\n");
    });
    CHECK(error.line() == 11);
    CHECK_THAT(error.what(), Contains("too few values for element 'face'"));
  }
  SECTION("an unparsable number") {
    const FormatError error = formatErrorOf([&] { readPlyText(dir, withCount(2) + "1 2 3\n4 5x 6\n"); });
    CHECK(error.line() == 9);
    CHECK_THAT(error.what(), Contains("'5x' is not a number"));
  }
}

TEST_CASE("readPly header errors name the header line", "[io]") {
  TempDir dir;
  SECTION("an unknown property type lists the valid ones") {
    const FormatError error = formatErrorOf([&] {
      readPlyText(dir, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                       "property flt y\nproperty float z\nend_header\n1 2 3\n");
    });
    CHECK(error.line() == 5);
    CHECK_THAT(error.what(), Contains("unknown property type 'flt'"));
    CHECK_THAT(error.what(), Contains("char uchar short ushort int uint float double int8"));
  }
  SECTION("not a PLY file") {
    const FormatError error = formatErrorOf([&] { readPlyText(dir, "OFF\n3 1 0\n"); });
    CHECK(error.line() == 1);
    CHECK_THAT(error.what(), Contains("not a PLY file"));
  }
  SECTION("an unknown format") {
    const FormatError error = formatErrorOf(
        [&] { readPlyText(dir, "ply\nformat binary_middle_endian 1.0\nend_header\n"); });
    CHECK(error.line() == 2);
    CHECK_THAT(error.what(), Contains("unknown format 'binary_middle_endian'"));
  }
  SECTION("a vertex element without z") {
    const FormatError error = formatErrorOf([&] {
      readPlyText(dir, "ply\nformat ascii 1.0\ncomment c\nelement vertex 1\nproperty float x\n"
                       "property float y\nproperty float intensity\nend_header\n1 2 3\n");
    });
    CHECK(error.line() == 4);  // the element's line
    CHECK_THAT(error.what(), Contains("no 'z' field"));
    CHECK_THAT(error.what(), Contains("found: x y intensity"));
  }
  SECTION("no end_header") {
    CHECK_THAT(formatErrorOf([&] {
                 readPlyText(dir, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
               }).what(),
               Contains("no 'end_header'"));
  }
  SECTION("no vertex element") {
    CHECK_THAT(formatErrorOf([&] {
                 readPlyText(dir, "ply\nformat ascii 1.0\nelement face 0\n"
                                  "property list uchar int idx\nend_header\n");
               }).what(),
               Contains("no 'vertex' element"));
  }
}

TEST_CASE("probePlyColumns reads the header only", "[io]") {
  // The data after end_header is garbage: a probe that looked at it would fail.
  TempDir dir;
  const auto file = dir / "probe.ply";
  writeFile(file, "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\n"
                  "property float x\nproperty float y\nproperty float z\nproperty float nx\n"
                  "property float ny\nproperty float nz\nproperty uchar quality\n"
                  "property list uchar int idx\nend_header\ngarbage");
  CHECK(probePlyColumns(file) == std::vector<std::string>{"normal", "quality"});
}

TEST_CASE("readPly reads a header of 80,000 properties in linear time", "[io][bad_input]") {
  // issue 14, H4: duplicate checks by pairwise search made this quadratic (80,000: over 60 s)
  const TempDir dir;
  constexpr int kProperties = 80000;
  std::string text = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  for (int p = 0; p < kProperties; ++p) text += "property float p" + std::to_string(p) + "\n";
  text += "end_header\n";
  for (int row = 0; row < 2; ++row) {
    text += "1 2 3";
    for (int p = 0; p < kProperties; ++p) text += " " + std::to_string(p % 7);
    text += "\n";
  }
  const PointTable table = readPlyText(dir, text);
  REQUIRE(table.columns.size() == std::size_t(kProperties));
  CHECK(column(table, "p79999").values.toDoubles() == std::vector<double>{79999 % 7, 79999 % 7});
  // a name twice is still refused
  CHECK_THROWS_WITH(readPlyText(dir, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                     "property float z\nproperty float q\nproperty float q\nend_header\n1 2 3 4 5\n"),
                    Contains("declared twice"));
}
