// writePng / readPng: byte-exact round trips, identical files for identical
// images, the chunks written, the atomic write and its errors, and reading
// the PNG kinds the writer never makes (grey, palette, alpha, 16-bit).
#include <catch2/catch.hpp>

#include <png.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/png.hpp"
#include "pcflow/geometry/random.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::readFile;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {

// Pixels from a hash of (x, y, seed): noise that zlib cannot shrink much,
// and smooth ramps in the green channel that the Paeth filter predicts.
RgbImage testImage(int width, int height, std::uint64_t seed) {
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      Random random(seed, static_cast<std::uint64_t>(y * width + x));
      image.set(x, y, {static_cast<std::uint8_t>(random.next() % 256), static_cast<std::uint8_t>(x + 2 * y),
                       static_cast<std::uint8_t>(random.next() % 4 * 85)});
    }
  return image;
}

std::uint32_t bigEndian(const std::string& bytes, std::size_t at) {
  return (std::uint32_t{static_cast<std::uint8_t>(bytes[at])} << 24) |
         (std::uint32_t{static_cast<std::uint8_t>(bytes[at + 1])} << 16) |
         (std::uint32_t{static_cast<std::uint8_t>(bytes[at + 2])} << 8) |
         std::uint32_t{static_cast<std::uint8_t>(bytes[at + 3])};
}

// The chunk types of a PNG file, in order.
std::vector<std::string> chunkTypes(const std::string& bytes) {
  std::vector<std::string> types;
  std::size_t at = 8;  // after the signature
  while (at + 8 <= bytes.size()) {
    const std::uint32_t length = bigEndian(bytes, at);
    types.push_back(bytes.substr(at + 4, 4));
    at += 12 + length;  // length, type, data, CRC
  }
  CHECK(at == bytes.size());
  return types;
}

// A PNG of another kind, written with libpng's simplified API.
void writeOtherPng(const std::filesystem::path& file, int width, int height, png_uint_32 format,
                   const std::vector<std::uint8_t>& pixels, const std::vector<std::uint8_t>& colormap = {}) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  image.colormap_entries = static_cast<png_uint_32>(colormap.size() / PNG_IMAGE_SAMPLE_CHANNELS(format & ~PNG_FORMAT_FLAG_COLORMAP));
  REQUIRE(png_image_write_to_file(&image, file.c_str(), 0, pixels.data(), 0,
                                  colormap.empty() ? nullptr : colormap.data()));
}

}  // namespace

TEST_CASE("writePng then readPng gives the image back byte for byte", "[io][render]") {
  TempDir dir;
  for (const auto& [width, height] : {std::pair{1, 1}, std::pair{37, 23}, std::pair{256, 3}, std::pair{5, 300}}) {
    INFO(width << " x " << height);
    const RgbImage image = testImage(width, height, 11);
    const auto file = dir / ("image-" + std::to_string(width) + ".png");
    writePng(image, file);
    const RgbImage back = readPng(file);
    CHECK(back.width == width);
    CHECK(back.height == height);
    CHECK(back == image);
  }
}

TEST_CASE("the same image gives the same file bytes, another image other bytes", "[io][render]") {
  TempDir dir;
  const RgbImage image = testImage(64, 48, 3);
  writePng(image, dir / "a.png");
  writePng(RgbImage(image), dir / "b.png");
  const std::string a = readFile(dir / "a.png");
  CHECK(a.size() > 100);
  CHECK(a == readFile(dir / "b.png"));
  RgbImage changed = image;
  changed.set(63, 47, {1, 2, 3});
  writePng(changed, dir / "c.png");
  CHECK(readFile(dir / "c.png") != a);
}

TEST_CASE("writePng writes an 8-bit RGB PNG with IHDR, IDAT and IEND only", "[io][render]") {
  TempDir dir;
  writePng(testImage(300, 2, 5), dir / "out.png");
  const std::string bytes = readFile(dir / "out.png");
  REQUIRE(bytes.size() > 33);
  CHECK(bytes.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: width, height, bit depth 8, colour type 2 (RGB), compression 0,
  // filter 0, interlace 0.
  CHECK(bytes.substr(12, 4) == "IHDR");
  CHECK(bigEndian(bytes, 16) == 300);
  CHECK(bigEndian(bytes, 20) == 2);
  CHECK(bytes.substr(24, 5) == std::string("\x08\x02\x00\x00\x00", 5));
  std::vector<std::string> types = chunkTypes(bytes);
  REQUIRE(types.size() >= 3);
  CHECK(types.front() == "IHDR");
  CHECK(types.back() == "IEND");
  for (std::size_t k = 1; k + 1 < types.size(); ++k) CHECK(types[k] == "IDAT");
}

TEST_CASE("writePng into a missing folder throws FormatError and leaves no file", "[io][render]") {
  TempDir dir;
  const auto file = dir / "missing" / "out.png";
  const FormatError error = formatErrorOf([&] { writePng(testImage(4, 4, 1), file); });
  CHECK_THAT(error.what(), Contains("cannot write '" + file.string() + "'"));
  CHECK_FALSE(std::filesystem::exists(dir / "missing"));
  CHECK(dir.entries().empty());
}

TEST_CASE("writePng of an empty or inconsistent image throws and leaves no file", "[io][render]") {
  TempDir dir;
  const FormatError empty = formatErrorOf([&] { writePng(RgbImage(0, 5), dir / "empty.png"); });
  CHECK_THAT(empty.what(), Contains("cannot write"));
  CHECK_THAT(empty.what(), Contains("empty"));
  RgbImage broken(4, 4);
  broken.pixels.resize(10);
  formatErrorOf([&] { writePng(broken, dir / "broken.png"); });
  CHECK(dir.entries().empty());
}

TEST_CASE("writePng replaces an existing file whole", "[io][render]") {
  TempDir dir;
  const auto file = dir / "out.png";
  writeFile(file, "old content");
  const RgbImage image = testImage(10, 10, 2);
  writePng(image, file);
  CHECK(readPng(file) == image);
  CHECK(dir.entries() == std::vector<std::string>{"out.png"});
}

TEST_CASE("readPng reports missing, foreign and truncated files", "[io][render]") {
  TempDir dir;
  CHECK_THAT(formatErrorOf([&] { readPng(dir / "none.png"); }).what(), Contains("cannot open"));
  writeFile(dir / "text.png", "this is not a picture");
  CHECK_THAT(formatErrorOf([&] { readPng(dir / "text.png"); }).what(), Contains("not a PNG file"));
  writePng(testImage(50, 50, 4), dir / "whole.png");
  const std::string bytes = readFile(dir / "whole.png");
  writeFile(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  const FormatError cut = formatErrorOf([&] { readPng(dir / "cut.png"); });
  CHECK_THAT(cut.what(), Contains("cut.png"));
}

TEST_CASE("readPng converts grey, palette, 16-bit and alpha images to RGB on white", "[io][render]") {
  TempDir dir;
  // Grey: (v, v, v).
  writeOtherPng(dir / "grey.png", 3, 1, PNG_FORMAT_GRAY, {0, 100, 255});
  const RgbImage grey = readPng(dir / "grey.png");
  CHECK(grey.at(0, 0) == Rgb{0, 0, 0});
  CHECK(grey.at(1, 0) == Rgb{100, 100, 100});
  CHECK(grey.at(2, 0) == Rgb{255, 255, 255});

  // RGBA: opaque pixels as they are, a transparent one white.
  writeOtherPng(dir / "rgba.png", 2, 1, PNG_FORMAT_RGBA, {10, 20, 30, 255, 99, 99, 99, 0});
  const RgbImage rgba = readPng(dir / "rgba.png");
  CHECK(rgba.at(0, 0) == Rgb{10, 20, 30});
  CHECK(rgba.at(1, 0) == Rgb{255, 255, 255});

  // Palette: the entries' colours.
  writeOtherPng(dir / "palette.png", 3, 1, PNG_FORMAT_RGB_COLORMAP, {2, 0, 1}, {200, 0, 0, 0, 200, 0, 0, 0, 200});
  const RgbImage palette = readPng(dir / "palette.png");
  CHECK(palette.at(0, 0) == Rgb{0, 0, 200});
  CHECK(palette.at(1, 0) == Rgb{200, 0, 0});
  CHECK(palette.at(2, 0) == Rgb{0, 200, 0});

  // 16-bit linear grey (the simplified API writes gAMA 1): read back as
  // sRGB, linear 0 and 1 are 0 and 255, and linear 0.5 is sRGB 187.5;
  // libpng's reduced-precision 16-bit gamma tables give 186 here.
  const std::vector<std::uint16_t> linear = {0, 32768, 65535};
  std::vector<std::uint8_t> raw(linear.size() * 2);
  std::memcpy(raw.data(), linear.data(), raw.size());
  writeOtherPng(dir / "grey16.png", 3, 1, PNG_FORMAT_LINEAR_Y, raw);
  const RgbImage deep = readPng(dir / "grey16.png");
  CHECK(deep.at(0, 0) == Rgb{0, 0, 0});
  CHECK(std::abs(deep.at(1, 0).r - 187.5) <= 2.5);
  CHECK(deep.at(2, 0) == Rgb{255, 255, 255});
}
