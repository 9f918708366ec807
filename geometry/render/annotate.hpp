// Labels drawn over a rendered image: a vertical colorbar and a title line,
// in the bitmap font of font.hpp.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

#include "pcflow/geometry/render/colormap.hpp"
#include "pcflow/geometry/render/font.hpp"
#include "pcflow/geometry/render/image.hpp"

namespace pcflow {

struct ColorbarOptions {
  Colormap colormap = Colormap::viridis;
  ValueRange range = {};            // lo at the bottom, hi at the top
  std::string label = {};           // the column name, above the bar
  std::size_t invalidCount = 0;     // > 0: a swatch of invalidColor with "N non-finite" below
  Rgb invalidColor = kInvalidValueColor;
};

// The colorbar panel, top to bottom, inside its rectangle (pad = 3 scale):
//   label                                  (left-aligned)
//   ┌──┐─ hi                               (formatValue, %.3g)
//   │  │     the gradient, t = 1 at the top, 0 at the bottom,
//   └──┘─ lo                               6 scale wide, 60% of the panel high
//   ■ N non-finite                         (only when invalidCount > 0)
// with a 1-pixel frame and ticks in the text colour.
// The width a panel needs for these texts at this text scale.
int colorbarPanelWidth(const ColorbarOptions& options, int textScale);
void drawColorbar(RgbImage& image, const PixelRect& panel, const ColorbarOptions& options,
                  const TextStyle& text);

// The height of a title band at this text scale: the text and a pad above
// and below.
int titleBandHeight(int textScale);
// The title centred horizontally in the band (left-aligned when too wide).
void drawTitle(RgbImage& image, const PixelRect& band, std::string_view title, const TextStyle& text);

}  // namespace pcflow
