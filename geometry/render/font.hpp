// A small bitmap font for labels: pcflow's own 5×7 glyphs for printable
// ASCII (32–126) in a 6×8 cell (one blank column to the right, one blank row
// below), drawn at integer scale factors. Lower-case letters with descenders
// (g j p q y) are raised to fit the 7 rows, as on 5×7 LCD fonts.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "pcflow/geometry/render/image.hpp"

namespace pcflow {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;     // cell width: glyph + one blank column
inline constexpr int kGlyphLineHeight = 8;  // cell height: glyph + one blank row

// The glyph's rows, top first; bit 4 (0x10) is the leftmost column. Bytes
// outside 32–126 (control characters, UTF-8 sequences) get the glyph of '?'.
const std::array<std::uint8_t, kGlyphHeight>& glyphRows(char c);

struct TextStyle {
  int scale = 1;          // each glyph pixel becomes scale × scale image pixels
  Rgb color = {0, 0, 0};
};

// The ink box of a line of text: (kGlyphAdvance n - 1) scale wide (no trailing
// blank column) and kGlyphHeight scale high; 0 wide for empty text.
int textWidth(std::string_view text, int scale = 1);
int textHeight(int scale = 1);

// Draws one line with the top-left corner of its first glyph at (x, y);
// pixels outside the image are skipped. Only ink pixels are written (the
// background shows through). std::invalid_argument for scale < 1.
void drawText(RgbImage& image, int x, int y, std::string_view text, const TextStyle& style = {});

// A value as a label: printf's %.3g in the C locale ("0.0123", "1.5e+03",
// "-2", "nan", "inf"), locale-independent.
std::string formatValue(double value);

}  // namespace pcflow
