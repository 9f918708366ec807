// Helpers shared by the tests of geometry/render: a camera whose world x, y
// are pixel coordinates, and pixel counts of a canvas.
#pragma once
#include <cstddef>

#include "pcflow/geometry/render/camera.hpp"
#include "pcflow/geometry/render/image.hpp"

namespace pcflow::test {

// World (x, y, z) lands at pixel (x, y) with depth z: right = +x, up = -y,
// forward = +z (right-handed: right × forward = up), one pixel per unit.
inline Camera pixelCamera(int width, int height) {
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.right = Vec3::UnitX();
  camera.up = -Vec3::UnitY();
  camera.forward = Vec3::UnitZ();
  camera.scale = 1;
  return camera;
}

// Pixels a draw call has written depth to.
inline std::size_t coveredPixels(const Canvas& canvas) {
  std::size_t count = 0;
  for (float d : canvas.depth.depth) count += d != DepthBuffer::kEmpty ? 1 : 0;
  return count;
}

inline std::size_t pixelsOfColor(const RgbImage& image, Rgb color) {
  std::size_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += image.at(x, y) == color ? 1 : 0;
  return count;
}

}  // namespace pcflow::test
