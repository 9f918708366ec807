#include "pcflow/geometry/render/image.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pcflow {

namespace {

std::size_t checkedPixelCount(int width, int height) {
  if (width < 0 || height < 0 || width > kMaxImageSide || height > kMaxImageSide)
    throw std::invalid_argument("image size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is outside 0.." +
                                std::to_string(kMaxImageSide));
  return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

}  // namespace

RgbImage::RgbImage(int width_, int height_, Rgb fill)
    : width(width_), height(height_), pixels(3 * checkedPixelCount(width_, height_)) {
  for (std::size_t i = 0; i < pixels.size(); i += 3) {
    pixels[i] = fill.r;
    pixels[i + 1] = fill.g;
    pixels[i + 2] = fill.b;
  }
}

void fillRect(RgbImage& image, const PixelRect& rect, Rgb color) {
  const int x0 = std::max(rect.x, 0);
  const int y0 = std::max(rect.y, 0);
  const int x1 = std::min(rect.x + std::max(rect.width, 0), image.width);
  const int y1 = std::min(rect.y + std::max(rect.height, 0), image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) image.set(x, y, color);
}

DepthBuffer::DepthBuffer(int width_, int height_)
    : width(width_), height(height_), depth(checkedPixelCount(width_, height_), kEmpty) {}

Canvas::Canvas(int width, int height, Rgb background)
    : color(width, height, background), depth(width, height) {}

}  // namespace pcflow
