// Point clouds as splats: every point a filled disk of a radius in pixels,
// depth-tested, one colour per point.
//
//   Canvas canvas(camera.width, camera.height, {255, 255, 255});
//   drawPoints(canvas, camera, {.positions = cloud.positions});   // grey, eye-dome lit
//
// A splat covers the pixels whose centres lie within the radius of the
// projected point, and always the pixel that contains it (so points smaller
// than a pixel do not vanish). Its depth is the point's, constant over the
// disk. The nearest splat wins a pixel; at equal depth the lower point index
// does, so the picture does not depend on the order or the thread count.
// With PointStyle::fillGaps (the default) a pixel may then take a
// neighbouring pixel's point, where a far surface showed through a gap
// between near splats: see there.
//
// Shading (PointShading::automatic picks the first that applies):
//   lambert  points with normals: colour × (ambient + (1 - ambient) |n·v|),
//            v the view direction (a headlight; two-sided, so unoriented
//            normals shade the same)
//   flat     points with colours and no normals: the colours as they are
//   edl      points with neither: eye-dome lighting (Boucheny 2009), a
//            screen-space shading from the depth buffer alone. For each pixel p
//            and its 8 neighbours q at (±R, 0), (0, ±R), (±R, ±R),
//              ω(p) = Σ_q max(0, log z(p) - log z(q)) / 8,
//              shade = exp(-strength · (H / R) · ω(p)),
//            where z is the distance from a virtual eye placed one view height
//            (H / scale world units, H the image height) in front of the nearest
//            depth of the fitted box — an orthographic view has no eye, and the
//            log needs a positive distance. H / R makes the shade of a slope
//            independent of image size and radius: a 45° slope gets about
//            exp(-0.375 strength). Neighbours outside the image or on empty
//            background count as infinitely far (they never darken p). What
//            earlier calls drew (a mesh) takes part through the depth buffer.
// Any mode can be asked for explicitly (edl also shades coloured points).
#pragma once
#include <cstddef>
#include <span>

#include "pcflow/geometry/render/camera.hpp"
#include "pcflow/geometry/render/image.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

enum class PointShading { automatic, flat, lambert, edl };

// Light grey: bright enough that shading reads on a white background.
inline constexpr Rgb kDefaultSurfaceColor{205, 205, 205};

// What to draw; borrowed for the duration of the call. normals and colors
// are empty or have one entry per position.
struct PointData {
  Positions positions = {};
  std::span<const Vec3> normals = {};
  std::span<const Rgb> colors = {};
};

struct PointStyle {
  double radiusPixels = 1.5;       // splat radius in pixels
  // > 0: the radius in world units instead, converted with camera.scale.
  double worldRadius = 0;
  PointShading shading = PointShading::automatic;
  Rgb color = kDefaultSurfaceColor;  // points without colours
  double ambient = 0.25;           // lambert: the shade of a point seen edge-on
  double edlStrength = 1;          // edl: the exponent's factor (0 = no shading)
  int edlRadius = 1;               // edl: R, the neighbours' distance in pixels
  // Gaps between the splats of a surface let points of a surface behind show
  // through as specks of its colour. With fillGaps, a pixel won by a point
  // (or left empty) that at least 6 of its 8 neighbours at D = ceil(radius)
  // pixels (along rows, columns and diagonals) see more than 2 D pixels'
  // worth of depth nearer takes the nearest of those neighbours' points. A
  // silhouette has near neighbours on one side only, so it does not grow.
  // A second pass at D = ceil(2 radius) closes gaps up to twice as wide.
  bool fillGaps = true;
};

struct PointDrawResult {
  double radiusPixels = 0;         // the radius used
  std::size_t pixelsDrawn = 0;     // pixels the points won
  std::size_t pointsSkipped = 0;   // non-finite positions (not drawn)
  PointShading shading = PointShading::flat;  // the mode used (never automatic)
};

// Rasterizes the points into the canvas (depth-tested against what it holds)
// and shades the pixels they win; the camera maps them (its width and height
// should be the canvas's). Radii are capped at 256 pixels.
// std::invalid_argument for a radius that is not positive and finite, a
// normals or colors column of the wrong length, lambert without normals,
// ambient outside [0, 1], a negative edlStrength or edlRadius < 1.
PointDrawResult drawPoints(Canvas& canvas, const Camera& camera, const PointData& points,
                           const PointStyle& style = {});

}  // namespace pcflow
