// readPcd on PCD files the tests write in all three DATA encodings (the real
// PCL files are read in read_points_test.cpp).
#include <catch2/catch.hpp>

#include <liblzf/lzf.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/pcd.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {

template <class T>
void putLittleEndian(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

constexpr std::size_t kPoints = 5;

// Point i of the test cloud. Every float is exact in binary and has a short
// decimal form, so the ascii, binary and compressed files hold the same
// values and each reads back exactly.
struct TestPoint {
  float x, y, z, nx, ny, nz;
  double intensity;
  std::uint32_t label;
  float rgb;  // the packed colour as PCL stores it: a float whose bytes are b g r a
  std::int16_t hist[3];
  std::int64_t stamp;
};

TestPoint testPoint(std::size_t i) {
  const float f = static_cast<float>(i);
  const bool odd = i % 2 == 1;
  return {f + 0.5f,
          -0.25f * f,
          1000 + f,
          odd ? 0.5f : 0.0f,
          odd ? 0.5f : 0.0f,
          odd ? 0.5f : 1.0f,
          0.1 * static_cast<double>(i),
          4000000000u - static_cast<std::uint32_t>(i),
          8388608.0f + f,  // bytes i, 0, 0, 0x4B: blue = i
          {static_cast<std::int16_t>(-static_cast<int>(i)), static_cast<std::int16_t>(i), 300},
          -(std::int64_t{1} << 40) - static_cast<std::int64_t>(i)};
}

std::string pcdHeader(const std::string& data, std::size_t points = kPoints) {
  return "# .PCD v0.7 - Point Cloud Data file format\n"
         "VERSION 0.7\n"
         "FIELDS x y z normal_x normal_y normal_z intensity label rgb _ hist stamp\n"
         "SIZE 4 4 4 4 4 4 8 4 4 1 2 8\n"
         "TYPE F F F F F F F U F U I I\n"
         "COUNT 1 1 1 1 1 1 1 1 1 4 3 1\n"
         "WIDTH " + std::to_string(points) + "\n"
         "HEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\n"
         "POINTS " + std::to_string(points) + "\n"
         "DATA " + data + "\n";
}

template <class T>
void appendText(std::string& out, T value) {
  char digits[32];
  const auto result = std::to_chars(digits, digits + sizeof digits, value);
  out.append(digits, result.ptr);
  out += ' ';
}

std::string asciiPcd() {
  std::string pcd = pcdHeader("ascii");
  for (std::size_t i = 0; i < kPoints; ++i) {
    const TestPoint p = testPoint(i);
    for (float v : {p.x, p.y, p.z, p.nx, p.ny, p.nz}) appendText(pcd, v);
    appendText(pcd, p.intensity);
    appendText(pcd, p.label);
    appendText(pcd, p.rgb);
    pcd += "0 0 0 0 ";  // the padding field, COUNT 4
    for (std::int16_t h : p.hist) appendText(pcd, h);
    appendText(pcd, p.stamp);
    pcd += "\n";
  }
  return pcd;
}

// One record as binary stores it (point-major); binary_compressed stores
// the same values field by field.
void appendField(std::string& out, const TestPoint& p, int field) {
  switch (field) {
    case 0: putLittleEndian(out, p.x); break;
    case 1: putLittleEndian(out, p.y); break;
    case 2: putLittleEndian(out, p.z); break;
    case 3: putLittleEndian(out, p.nx); break;
    case 4: putLittleEndian(out, p.ny); break;
    case 5: putLittleEndian(out, p.nz); break;
    case 6: putLittleEndian(out, p.intensity); break;
    case 7: putLittleEndian(out, p.label); break;
    case 8: putLittleEndian(out, p.rgb); break;
    case 9: out.append("\xAA\xBB\xCC\xDD", 4); break;  // padding bytes are never read
    case 10: for (std::int16_t h : p.hist) putLittleEndian(out, h); break;
    case 11: putLittleEndian(out, p.stamp); break;
  }
}
constexpr int kFields = 12;

std::string binaryRecords() {
  std::string records;
  for (std::size_t i = 0; i < kPoints; ++i)
    for (int field = 0; field < kFields; ++field) appendField(records, testPoint(i), field);
  return records;
}

std::string compressedPcd() {
  std::string fieldMajor;
  for (int field = 0; field < kFields; ++field)
    for (std::size_t i = 0; i < kPoints; ++i) appendField(fieldMajor, testPoint(i), field);
  // Room for incompressible input: LZF grows it by at most 1/32 + a few bytes.
  std::string compressed(fieldMajor.size() * 2 + 64, '\0');
  const unsigned int size =
      lzf_compress(fieldMajor.data(), static_cast<unsigned int>(fieldMajor.size()),
                    compressed.data(), static_cast<unsigned int>(compressed.size()));
  REQUIRE(size > 0);
  compressed.resize(size);
  std::string pcd = pcdHeader("binary_compressed");
  putLittleEndian(pcd, static_cast<std::uint32_t>(size));
  putLittleEndian(pcd, static_cast<std::uint32_t>(fieldMajor.size()));
  return pcd + compressed;
}

void checkTestCloud(const PointTable& table) {
  REQUIRE(table.positions.size() == kPoints);
  std::vector<std::string> names;
  for (const ColumnData& column : table.columns) names.push_back(column.name);
  // normal_x/_y/_z group into "normal"; `_` is padding; rgb stays one scalar.
  REQUIRE(names == std::vector<std::string>{"normal", "intensity", "label", "rgb", "hist", "stamp"});
  const ColumnData& normal = table.columns[0];
  const ColumnData& intensity = table.columns[1];
  const ColumnData& label = table.columns[2];
  const ColumnData& rgb = table.columns[3];
  const ColumnData& hist = table.columns[4];
  const ColumnData& stamp = table.columns[5];
  CHECK(normal.width == 3);
  // Each in the narrowest column type that holds the file's type exactly.
  CHECK(normal.type() == ColumnType::f32);
  CHECK(intensity.type() == ColumnType::f64);
  CHECK(label.type() == ColumnType::f64);  // U4: beyond i32
  CHECK(rgb.type() == ColumnType::f32);    // TYPE F: its raw float value
  CHECK(hist.width == 3);                  // COUNT 3
  CHECK(hist.type() == ColumnType::i32);   // I2
  CHECK(stamp.type() == ColumnType::f64);  // I8
  for (std::size_t i = 0; i < kPoints; ++i) {
    INFO("point " << i);
    const TestPoint p = testPoint(i);
    CHECK(table.positions[i] == Vec3(p.x, p.y, p.z));
    CHECK(normal.values[3 * i] == static_cast<double>(p.nx));
    CHECK(normal.values[3 * i + 1] == static_cast<double>(p.ny));
    CHECK(normal.values[3 * i + 2] == static_cast<double>(p.nz));
    CHECK(intensity.values[i] == p.intensity);
    CHECK(label.values[i] == static_cast<double>(p.label));
    CHECK(rgb.values[i] == static_cast<double>(p.rgb));
    for (std::size_t c = 0; c < 3; ++c) CHECK(hist.values[3 * i + c] == p.hist[c]);
    CHECK(stamp.values[i] == static_cast<double>(p.stamp));
  }
}

PointTable readPcdBytes(const TempDir& dir, const std::string& bytes) {
  const auto file = dir / "cloud.pcd";
  writeFile(file, bytes);
  return readPcd(file);
}

}  // namespace

TEST_CASE("readPcd reads the same cloud from ascii, binary and binary_compressed", "[io]") {
  TempDir dir;
  SECTION("ascii") { checkTestCloud(readPcdBytes(dir, asciiPcd())); }
  SECTION("binary (point-major records)") {
    checkTestCloud(readPcdBytes(dir, pcdHeader("binary") + binaryRecords()));
  }
  SECTION("binary_compressed (LZF, field-major)") { checkTestCloud(readPcdBytes(dir, compressedPcd())); }
}

TEST_CASE("readPcd accepts the old .5 header without VIEWPOINT and COUNT", "[io]") {
  TempDir dir;
  const PointTable table = readPcdBytes(dir,
                                        "# .PCD v.5 - Point Cloud Data file format\r\n"
                                        "VERSION .5\r\nFIELDS x y z\r\nSIZE 4 4 4\r\nTYPE F F F\r\n"
                                        "WIDTH 2\r\nHEIGHT 1\r\nPOINTS 2\r\nDATA ascii\r\n"
                                        "0.0054216 0.11349 0.040749\r\n"
                                        "-0.0017447 0.11425 0.041273\r\n");
  REQUIRE(table.positions.size() == 2);
  CHECK(table.positions[0] == Vec3(0.0054216, 0.11349, 0.040749));
  CHECK(table.positions[1] == Vec3(-0.0017447, 0.11425, 0.041273));
  CHECK(table.columns.empty());
}

TEST_CASE("readPcd reports truncated and corrupt data", "[io]") {
  TempDir dir;
  SECTION("binary records cut short") {
    const std::string records = binaryRecords();
    const std::size_t record = records.size() / kPoints;
    const std::string cut = pcdHeader("binary") + records.substr(0, 3 * record + record / 2);
    CHECK_THAT(formatErrorOf([&] { readPcdBytes(dir, cut); }).what(),
               Contains("expected 5 points, data ends after 3"));
  }
  SECTION("a compressed stream cut short") {
    std::string pcd = compressedPcd();
    pcd.resize(pcd.size() - 3);
    CHECK_THAT(formatErrorOf([&] { readPcdBytes(dir, pcd); }).what(), Contains("truncated"));
  }
  SECTION("an uncompressed size that does not match the header") {
    std::string pcd = pcdHeader("binary_compressed", 1);
    putLittleEndian<std::uint32_t>(pcd, 2);
    putLittleEndian<std::uint32_t>(pcd, 10);
    pcd += "\x01xy";
    CHECK_THAT(formatErrorOf([&] { readPcdBytes(dir, pcd); }).what(),
               Contains("uncompressed size 10 differs"));
  }
  SECTION("a corrupt LZF stream") {
    // 0x20 0x00 is a back reference one byte before the start of the output.
    const std::string records = binaryRecords();
    std::string pcd = pcdHeader("binary_compressed");
    putLittleEndian<std::uint32_t>(pcd, 2);
    putLittleEndian(pcd, static_cast<std::uint32_t>(records.size()));
    pcd += std::string("\x20\x00", 2);
    CHECK_THAT(formatErrorOf([&] { readPcdBytes(dir, pcd); }).what(),
               Contains("LZF decompression failed"));
  }
  SECTION("ascii with too few values on a line") {
    // 11 header lines; point 0 is line 12, point 1 line 13.
    std::string pcd = asciiPcd();
    const std::size_t secondLine = pcd.find('\n', pcd.find("DATA ascii\n") + 11) + 1;
    pcd.insert(secondLine, "1 2 3\n");
    const FormatError error = formatErrorOf([&] { readPcdBytes(dir, pcd); });
    CHECK(error.line() == 13);
    CHECK_THAT(error.what(), Contains("too few values"));
  }
  SECTION("ascii with more lines than POINTS") {
    const FormatError error = formatErrorOf([&] { readPcdBytes(dir, asciiPcd() + "1 2 3\n"); });
    CHECK(error.line() == 11 + kPoints + 1);
    CHECK_THAT(error.what(), Contains("data after the last point"));
  }
}

TEST_CASE("readPcd rejects malformed headers with their line", "[io]") {
  TempDir dir;
  auto header = [](const std::string& size, const std::string& type, const std::string& rest) {
    return "VERSION 0.7\nFIELDS x y z\nSIZE " + size + "\nTYPE " + type + "\nCOUNT 1 1 1\n" + rest;
  };
  SECTION("a float of size 2") {
    const FormatError error = formatErrorOf(
        [&] { readPcdBytes(dir, header("4 4 2", "F F F", "WIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n")); });
    CHECK(error.line() == 4);
    CHECK_THAT(error.what(), Contains("field 'z': TYPE F with SIZE 2 is not supported"));
  }
  SECTION("SIZE with the wrong number of entries") {
    const FormatError error = formatErrorOf(
        [&] { readPcdBytes(dir, header("4 4", "F F F", "WIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n")); });
    CHECK(error.line() == 3);
    CHECK_THAT(error.what(), Contains("SIZE lists 2 entries for 3 fields"));
  }
  SECTION("POINTS disagreeing with WIDTH x HEIGHT") {
    const FormatError error = formatErrorOf([&] {
      readPcdBytes(dir, header("4 4 4", "F F F", "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n"));
    });
    CHECK(error.line() == 8);
    CHECK_THAT(error.what(), Contains("POINTS 3 differs from WIDTH x HEIGHT = 2 x 2"));
  }
  SECTION("an unknown DATA encoding") {
    const FormatError error = formatErrorOf(
        [&] { readPcdBytes(dir, header("4 4 4", "F F F", "WIDTH 1\nPOINTS 1\nDATA zip\n")); });
    CHECK(error.line() == 8);
    CHECK_THAT(error.what(), Contains("unknown DATA type 'zip'"));
  }
  SECTION("not a PCD file") {
    CHECK_THAT(formatErrorOf([&] { readPcdBytes(dir, "ply\nformat ascii 1.0\n"); }).what(),
               Contains("not a PCD header line: 'ply'"));
  }
}

TEST_CASE("probePcdColumns reads the header only", "[io]") {
  // A compressed-data header followed by garbage: only a header-only probe succeeds.
  TempDir dir;
  const auto file = dir / "probe.pcd";
  writeFile(file, pcdHeader("binary_compressed", 1000000) + "garbage");
  CHECK(probePcdColumns(file) ==
        std::vector<std::string>{"normal", "intensity", "label", "rgb", "hist", "stamp"});
}
