#include "pcflow/geometry/render/annotate.hpp"

#include <algorithm>
#include <stdexcept>

namespace pcflow {

namespace {

int padOf(int scale) { return 3 * scale; }
int barWidthOf(int scale) { return 6 * scale; }
int tickOf(int scale) { return 2 * scale; }

std::string invalidText(std::size_t count) { return std::to_string(count) + " non-finite"; }

}  // namespace

int colorbarPanelWidth(const ColorbarOptions& options, int textScale) {
  if (textScale < 1) throw std::invalid_argument("colorbar: text scale must be at least 1");
  const int s = textScale;
  const int values = std::max(textWidth(formatValue(options.range.lo), s),
                              textWidth(formatValue(options.range.hi), s));
  int content = std::max(textWidth(options.label, s), barWidthOf(s) + tickOf(s) + padOf(s) + values);
  if (options.invalidCount > 0)
    content = std::max(content, textHeight(s) + padOf(s) + textWidth(invalidText(options.invalidCount), s));
  return content + 2 * padOf(s);
}

void drawColorbar(RgbImage& image, const PixelRect& panel, const ColorbarOptions& options,
                  const TextStyle& text) {
  if (text.scale < 1) throw std::invalid_argument("colorbar: text scale must be at least 1");
  const int s = text.scale;
  const int pad = padOf(s);
  const int lineHeight = textHeight(s);
  const int barHeight = std::max(2, panel.height * 3 / 5);
  const int barTop = panel.y + (panel.height - barHeight) / 2;
  const int barLeft = panel.x + pad;
  const int barWidth = barWidthOf(s);

  if (!options.label.empty()) drawText(image, barLeft, barTop - lineHeight - 2 * pad, options.label, text);

  // The gradient, row by row: the row's centre gives t.
  for (int row = 0; row < barHeight; ++row) {
    const double t = 1 - (row + 0.5) / barHeight;
    fillRect(image, {barLeft, barTop + row, barWidth, 1}, colormapColor(options.colormap, t));
  }
  // Frame and ticks at both ends.
  fillRect(image, {barLeft - 1, barTop - 1, barWidth + 2, 1}, text.color);
  fillRect(image, {barLeft - 1, barTop + barHeight, barWidth + 2, 1}, text.color);
  fillRect(image, {barLeft - 1, barTop - 1, 1, barHeight + 2}, text.color);
  fillRect(image, {barLeft + barWidth, barTop - 1, 1, barHeight + 2}, text.color);
  const int tickLeft = barLeft + barWidth + 1;
  fillRect(image, {tickLeft, barTop - 1, tickOf(s), 1}, text.color);
  fillRect(image, {tickLeft, barTop + barHeight, tickOf(s), 1}, text.color);

  const int valueLeft = tickLeft + tickOf(s) + pad;
  drawText(image, valueLeft, barTop - 1 - lineHeight / 2, formatValue(options.range.hi), text);
  drawText(image, valueLeft, barTop + barHeight - lineHeight / 2, formatValue(options.range.lo), text);

  if (options.invalidCount > 0) {
    const int top = barTop + barHeight + 2 * pad + lineHeight / 2;
    fillRect(image, {barLeft, top, lineHeight, lineHeight}, options.invalidColor);
    drawText(image, barLeft + lineHeight + pad, top, invalidText(options.invalidCount), text);
  }
}

int titleBandHeight(int textScale) { return textHeight(textScale) + 2 * padOf(textScale); }

void drawTitle(RgbImage& image, const PixelRect& band, std::string_view title, const TextStyle& text) {
  const int width = textWidth(title, text.scale);
  const int left = width <= band.width - 2 * padOf(text.scale) ? band.x + (band.width - width) / 2
                                                               : band.x + padOf(text.scale);
  drawText(image, left, band.y + padOf(text.scale), title, text);
}

}  // namespace pcflow
