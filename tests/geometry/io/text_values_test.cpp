// Text readers against values their declared type cannot hold: a uchar or int
// property in an ascii PLY or PCD file can be written as 300, -1, 2.5, nan
// or 3000000000. Since columns keep the file's type (u8, i32), storing such a
// value would be a float-to-integer conversion out of range (undefined
// behaviour: 300 came back as 44, nan as 0); it must be an error naming the
// line instead.
#include <catch2/catch.hpp>

#include <string>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/pcd.hpp"
#include "pcflow/geometry/io/ply.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::readWritten;
using pcflow::test::TempDir;

namespace {

std::string asciiPly(const std::string& type, const std::string& value) {
  return "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
         "property " + type + " label\nend_header\n0 0 0 7\n1 0 0 " + value + "\n";
}

std::string asciiPcd(const std::string& typeAndSize, const std::string& value) {
  const std::string type = typeAndSize.substr(0, 1), size = typeAndSize.substr(1);
  return "VERSION .7\nFIELDS x y z label\nSIZE 4 4 4 " + size + "\nTYPE F F F " + type +
         "\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0 0 0 7\n1 0 0 " + value + "\n";
}

}  // namespace

TEST_CASE("ascii PLY: an integer property's value that its type cannot hold is an error at its line", "[io]") {
  TempDir dir;
  for (const auto& [type, value] : {std::pair{"uchar", "300"}, {"uchar", "-1"}, {"uchar", "2.5"}, {"uchar", "nan"},
                                    {"int", "3000000000"}, {"int", "2.7"}, {"short", "inf"}}) {
    INFO(type << " " << value);
    const FormatError error = formatErrorOf([&] { readWritten(dir, "bad.ply", asciiPly(type, value), readPly); });
    CHECK_THAT(error.what(), Contains("bad.ply:10") && Contains("value") && Contains("label"));
  }
  // the largest values each type holds are read exactly
  CHECK(readWritten(dir, "max.ply", asciiPly("uchar", "255"), readPly).columns.at(0).values[1] == 255);
  CHECK(readWritten(dir, "max.ply", asciiPly("int", "-2147483648"), readPly).columns.at(0).values[1] ==
        -2147483648.0);
  // a float property rounds a decimal to the nearest float, as the file means
  CHECK(readWritten(dir, "float.ply", asciiPly("float", "0.1"), readPly).columns.at(0).values[1] == 0.1f);
}

TEST_CASE("ascii PCD: an integer field's value that its type cannot hold is an error at its line", "[io]") {
  TempDir dir;
  for (const auto& [type, value] : {std::pair{"U1", "300"}, {"U1", "-3"}, {"I4", "1e10"}, {"I2", "0.5"}}) {
    INFO(type << " " << value);
    const FormatError error = formatErrorOf([&] { readWritten(dir, "bad.pcd", asciiPcd(type, value), readPcd); });
    CHECK_THAT(error.what(), Contains("bad.pcd:11") && Contains("value") && Contains("label"));
  }
  CHECK(readWritten(dir, "ok.pcd", asciiPcd("U1", "255"), readPcd).columns.at(0).values[1] == 255);
}
