// The pictures the software renderer draws into: an 8-bit RGB image and a
// depth buffer of the same size, row-major with the top row first (the
// order of PNG rows), pixel (x, y) covering [x, x+1) × [y, y+1) with its
// centre at (x + 0.5, y + 0.5).
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace pcflow {

// Neither side of an image may exceed this: the rasterizer works in fixed
// point with 8 sub-pixel bits in 64-bit integers, which this keeps exact.
inline constexpr int kMaxImageSide = 16384;

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// An axis-aligned block of pixels: columns [x, x + width), rows [y, y + height).
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // 3 * width * height bytes: R, G, B per pixel

  RgbImage() = default;
  // std::invalid_argument unless 0 <= width, height <= kMaxImageSide.
  RgbImage(int width, int height, Rgb fill = {});

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  // The pixel's number in row-major order, y * width + x.
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
  Rgb at(int x, int y) const {
    const std::uint8_t* p = pixels.data() + 3 * index(x, y);
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Rgb color) {
    std::uint8_t* p = pixels.data() + 3 * index(x, y);
    p[0] = color.r;
    p[1] = color.g;
    p[2] = color.b;
  }
  friend bool operator==(const RgbImage&, const RgbImage&) = default;
};

// Fills the part of `rect` that lies inside the image.
void fillRect(RgbImage& image, const PixelRect& rect, Rgb color);

// One depth per pixel, in the camera's depth units (larger is farther);
// +infinity where nothing has been drawn.
struct DepthBuffer {
  static constexpr float kEmpty = std::numeric_limits<float>::infinity();

  int width = 0;
  int height = 0;
  std::vector<float> depth;

  DepthBuffer() = default;
  // std::invalid_argument unless 0 <= width, height <= kMaxImageSide.
  DepthBuffer(int width, int height);

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
  float at(int x, int y) const { return depth[index(x, y)]; }
};

// What draw calls render into: colour and depth together. Successive draw
// calls (drawMesh, drawPoints) depth-test against what is already there.
struct Canvas {
  RgbImage color;
  DepthBuffer depth;

  Canvas() = default;
  Canvas(int width, int height, Rgb background);
  int width() const { return color.width; }
  int height() const { return color.height; }
};

}  // namespace pcflow
