// The 5×7 bitmap font of geometry/render/font.hpp: the glyph table, the ink
// box of a line, drawing at integer scales with clipping, and value labels
// against printf's %.3g.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/render/font.hpp"

using namespace pcflow;

namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{10, 20, 30};

int inkCount(char c) {
  int count = 0;
  for (std::uint8_t row : glyphRows(c)) count += std::popcount(row);
  return count;
}

struct InkBox {
  int minX = 1 << 30, minY = 1 << 30, maxX = -1, maxY = -1;
  int pixels = 0;
};

InkBox inkBox(const RgbImage& image, Rgb ink) {
  InkBox box;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      if (c == kWhite) continue;
      CHECK(c == ink);  // only ink is written
      ++box.pixels;
      box.minX = std::min(box.minX, x);
      box.maxX = std::max(box.maxX, x);
      box.minY = std::min(box.minY, y);
      box.maxY = std::max(box.maxY, y);
    }
  return box;
}

}  // namespace

TEST_CASE("every printable glyph fits 5 columns, has ink and differs from the others", "[render]") {
  CHECK(inkCount(' ') == 0);
  for (int c = 33; c <= 126; ++c) {
    INFO("character " << c << " '" << static_cast<char>(c) << "'");
    CHECK(inkCount(static_cast<char>(c)) > 0);
    for (std::uint8_t row : glyphRows(static_cast<char>(c))) CHECK(row < 0x20);
    for (int other = 33; other < c; ++other)
      CHECK(glyphRows(static_cast<char>(other)) != glyphRows(static_cast<char>(c)));
  }
  // The table is in ASCII order: 'H' is two bars and a crossbar, '~' the last entry.
  const std::array<std::uint8_t, kGlyphHeight> h = {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11};
  CHECK(glyphRows('H') == h);
  CHECK(glyphRows('-')[3] == 0x1F);
}

TEST_CASE("bytes outside printable ASCII get the glyph of '?'", "[render]") {
  CHECK(glyphRows('\n') == glyphRows('?'));
  CHECK(glyphRows('\x7f') == glyphRows('?'));
  CHECK(glyphRows(static_cast<char>(0xC3)) == glyphRows('?'));  // a UTF-8 lead byte
  CHECK(glyphRows('A') != glyphRows('?'));
}

TEST_CASE("textWidth and textHeight give the ink box without the trailing blank", "[render]") {
  CHECK(textWidth("") == 0);
  CHECK(textWidth("a") == 5);
  CHECK(textWidth("abc") == 17);
  CHECK(textWidth("abc", 2) == 34);
  CHECK(textHeight() == 7);
  CHECK(textHeight(3) == 21);
}

TEST_CASE("drawText writes the glyph's ink at its scale, top-left at (x, y)", "[render]") {
  // "HH": both glyphs touch all 7 rows and columns 0 and 4, so the ink box is
  // exactly textWidth × textHeight; each glyph has 7 + 7 + 3 = 17 ink pixels.
  RgbImage image(40, 30, kWhite);
  drawText(image, 3, 5, "HH", {.scale = 2, .color = kInk});
  const InkBox box = inkBox(image, kInk);
  CHECK(box.minX == 3);
  CHECK(box.minY == 5);
  CHECK(box.maxX - box.minX + 1 == textWidth("HH", 2));
  CHECK(box.maxY - box.minY + 1 == textHeight(2));
  CHECK(box.pixels == 2 * 17 * 4);
  // The gap between the glyphs: glyph column 4 ends at x = 3 + 10 - 1, the
  // next starts at 3 + 12.
  CHECK(image.at(13, 5) == kWhite);
  CHECK(image.at(14, 5) == kWhite);
  CHECK(image.at(15, 5) == kInk);
}

TEST_CASE("drawText clips at the image border and rejects scale 0", "[render]") {
  RgbImage image(8, 6, kWhite);
  drawText(image, -3, -2, "H", {.color = kInk});
  // Columns 0..4 of the glyph land on x = -3..1: glyph column 4 (x = 1) and
  // glyph rows 2..6 (y = 0..4): 5 pixels of the right bar, and the crossbar
  // row 3 (y = 1) adds x = 0.
  const InkBox box = inkBox(image, kInk);
  CHECK(box.pixels == 5 + 1);
  CHECK(box.maxX == 1);
  CHECK(box.maxY == 4);
  drawText(image, 100, 100, "far away", {.color = kInk});
  drawText(image, -1000, 0, "far left", {.color = kInk});
  CHECK(inkBox(image, kInk).pixels == 6);
  CHECK_THROWS_AS(drawText(image, 0, 0, "x", {.scale = 0}), std::invalid_argument);
}

TEST_CASE("formatValue is printf's %.3g", "[render]") {
  for (double v : {0.0, 1.0, -2.0, 0.5, 0.0123, 1500.0, 1234.5, 99.95, 100.0, 1e-5, -3.14159, 6.02e23,
                   123456.0, 0.000999, 999.5}) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "%.3g", v);
    INFO(v);
    CHECK(formatValue(v) == expected);
  }
  CHECK(formatValue(0.0123) == "0.0123");
  CHECK(formatValue(1500) == "1.5e+03");
  CHECK(formatValue(std::numeric_limits<double>::quiet_NaN()) == "nan");
  CHECK(formatValue(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(formatValue(-std::numeric_limits<double>::infinity()) == "-inf");
}
