// Splat rendering of geometry/render/points.hpp: the pixels a splat covers,
// the depth test and its tie rule, and the three shadings (lambert on a
// sphere, flat colours, eye-dome lighting on planes and slopes of known angle).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "geometry/render/render_test_util.hpp"
#include "pcflow/geometry/render/points.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;
using pcflow::test::coveredPixels;
using pcflow::test::pixelCamera;

namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{200, 0, 0};
constexpr Rgb kBlue{0, 0, 200};

// The documented footprint: pixel centres within the radius, and the pixel
// that contains the point.
std::set<std::pair<int, int>> expectedFootprint(double x, double y, double radius, int width, int height) {
  std::set<std::pair<int, int>> pixels;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double dx = i + 0.5 - x, dy = j + 0.5 - y;
      if (dx * dx + dy * dy <= radius * radius) pixels.insert({i, j});
    }
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
  if (i >= 0 && j >= 0 && i < width && j < height) pixels.insert({i, j});
  return pixels;
}

std::set<std::pair<int, int>> drawnPixels(const Canvas& canvas) {
  std::set<std::pair<int, int>> pixels;
  for (int y = 0; y < canvas.height(); ++y)
    for (int x = 0; x < canvas.width(); ++x)
      if (canvas.depth.at(x, y) != DepthBuffer::kEmpty) pixels.insert({x, y});
  return pixels;
}

}  // namespace

TEST_CASE("a splat covers the pixel centres within its radius and the pixel it is in", "[render]") {
  const int width = 40, height = 30;
  // Positions exact in float (the rasterizer projects to float) and radii
  // with centres exactly on the circle (x = 20.5, r = 3: offsets (3, 0)).
  struct Case {
    double x, y, radius;
  };
  for (const Case& c : {Case{20.5, 15.5, 3}, Case{20.25, 14.625, 3.3}, Case{7.125, 9.875, 1.5},
                        Case{11.75, 3.5, 0.2}, Case{30.0, 20.0, 0.5}, Case{0.25, 29.75, 4.2},
                        Case{-2.0, 12.0, 3.5}, Case{39.9375, 0.0625, 2}}) {
    INFO("point (" << c.x << ", " << c.y << "), radius " << c.radius);
    Canvas canvas(width, height, kWhite);
    const std::vector<Vec3> positions = {{c.x, c.y, 1}};
    const PointDrawResult result =
        drawPoints(canvas, pixelCamera(width, height), {.positions = positions}, {.radiusPixels = c.radius});
    const auto expected = expectedFootprint(c.x, c.y, c.radius, width, height);
    CHECK(drawnPixels(canvas) == expected);
    CHECK(result.pixelsDrawn == expected.size());
    CHECK(result.radiusPixels == c.radius);
  }
  // Far from the border the count is about π r² (within the perimeter).
  Canvas canvas(width, height, kWhite);
  const std::vector<Vec3> one = {{20.25, 14.625, 0}};
  const PointDrawResult big = drawPoints(canvas, pixelCamera(width, height), {.positions = one}, {.radiusPixels = 6});
  CHECK(std::abs(static_cast<double>(big.pixelsDrawn) - M_PI * 36) <= 2 * M_PI * 6);
}

TEST_CASE("a point smaller than a pixel still paints the pixel it is in", "[render]") {
  Canvas canvas(10, 10, kWhite);
  const std::vector<Vec3> positions = {{3.9, 6.1, 0}};
  const std::vector<Rgb> colors = {kRed};
  const PointDrawResult result = drawPoints(canvas, pixelCamera(10, 10), {.positions = positions, .colors = colors},
                                            {.radiusPixels = 0.01});
  CHECK(result.pixelsDrawn == 1);
  CHECK(canvas.color.at(3, 6) == kRed);
  CHECK(canvas.depth.at(3, 6) == 0);
}

TEST_CASE("the nearest splat wins, and a depth tie goes to the lower index", "[render]") {
  const Camera camera = pixelCamera(20, 20);
  const std::vector<Rgb> colors = {kRed, kBlue};
  for (const double redDepth : {1.0, 3.0}) {
    const std::vector<Vec3> positions = {{10, 10, redDepth}, {10.5, 10.25, 2}};
    Canvas canvas(20, 20, kWhite);
    drawPoints(canvas, camera, {.positions = positions, .colors = colors}, {.radiusPixels = 3});
    const Rgb nearer = redDepth < 2 ? kRed : kBlue;
    CHECK(canvas.color.at(10, 10) == nearer);
    CHECK(canvas.depth.at(10, 10) == static_cast<float>(std::min(redDepth, 2.0)));
  }
  // Equal depths: index 0 wins wherever both splats reach, whichever it is.
  const std::vector<Vec3> same = {{10, 10, 2}, {10.5, 10.25, 2}};
  Canvas first(20, 20, kWhite);
  drawPoints(first, camera, {.positions = same, .colors = colors}, {.radiusPixels = 3});
  CHECK(first.color.at(10, 10) == kRed);
  const std::vector<Rgb> swapped = {kBlue, kRed};
  Canvas second(20, 20, kWhite);
  drawPoints(second, camera, {.positions = same, .colors = swapped}, {.radiusPixels = 3});
  CHECK(second.color.at(10, 10) == kBlue);
}

TEST_CASE("points depth-test against what the canvas already holds", "[render]") {
  const Camera camera = pixelCamera(10, 10);
  const std::vector<Rgb> colors = {kRed};
  for (const auto& [depth, drawn] : {std::pair{1.0, false}, std::pair{0.0, true}, std::pair{-1.0, true}}) {
    Canvas canvas(10, 10, kWhite);
    std::fill(canvas.depth.depth.begin(), canvas.depth.depth.end(), 0.0f);  // an earlier layer at depth 0
    const std::vector<Vec3> positions = {{5, 5, depth}};
    const PointDrawResult result =
        drawPoints(canvas, camera, {.positions = positions, .colors = colors}, {.radiusPixels = 1});
    INFO("point at depth " << depth);
    CHECK((canvas.color.at(5, 5) == kRed) == drawn);
    CHECK((result.pixelsDrawn > 0) == drawn);
    CHECK(canvas.depth.at(5, 5) == static_cast<float>(std::min(depth, 0.0)));
  }
}

TEST_CASE("drawPoints leaves the background and counts drawn and skipped points", "[render]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vec3> positions = {{5, 5, 0}, {nan, 1, 1}, {15, 5, std::numeric_limits<double>::infinity()},
                                       {-100, 5, 0}, {5, 1e9, 0}};
  Canvas canvas(20, 10, kWhite);
  const std::vector<Rgb> colors(positions.size(), kRed);
  const PointDrawResult result =
      drawPoints(canvas, pixelCamera(20, 10), {.positions = positions, .colors = colors}, {.radiusPixels = 1});
  CHECK(result.pointsSkipped == 2);
  CHECK(result.shading == PointShading::flat);
  CHECK(result.pixelsDrawn == coveredPixels(canvas));
  CHECK(result.pixelsDrawn == expectedFootprint(5, 5, 1, 20, 10).size());
  CHECK(pcflow::test::pixelsOfColor(canvas.color, kRed) == result.pixelsDrawn);
  CHECK(pcflow::test::pixelsOfColor(canvas.color, kWhite) == 200 - result.pixelsDrawn);
}

TEST_CASE("a lambert-shaded sphere of points is brightest at the centre", "[render]") {
  // Front view of the unit sphere fitted into 320 × 320 with margin 0.05:
  // 144 pixels per unit. At projected radius ρ (in sphere radii) the surface
  // has |n·v| = sqrt(1 - ρ²), so the shade is 205 (0.25 + 0.75 sqrt(1 - ρ²)).
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 100000, .seed = 3});
  const Camera camera = fitCamera(sphere.positions, {.width = 320, .height = 320, .view = ViewDirection::front()});
  REQUIRE(camera.scale == Approx(144).epsilon(1e-3));
  Canvas canvas(320, 320, kWhite);
  // Each pixel is compared with the shade of its own point (fillGaps would
  // lend it a neighbour's; the far side shades the same, |n.v| being even).
  const PointDrawResult result = drawPoints(canvas, camera, {.positions = sphere.positions, .normals = sphere.normal},
                                            {.radiusPixels = 2, .fillGaps = false});
  CHECK(result.shading == PointShading::lambert);
  // The winner of a pixel is a point within 2 pixels of its centre, so its ρ
  // is off by at most 2/144; for ρ <= 0.7 the slope of sqrt(1 - ρ²) is at
  // most 0.98: 205 · 0.75 · 0.98 · 2/144 = 2.1, plus rounding.
  double centreSum = 0, rimSum = 0;
  int centreCount = 0, rimCount = 0;
  for (int y = 0; y < 320; ++y)
    for (int x = 0; x < 320; ++x) {
      const double rho = std::hypot(x + 0.5 - 160, y + 0.5 - 160) / camera.scale;
      const double shade = 0.25 + 0.75 * std::sqrt(std::max(0.0, 1 - rho * rho));
      const Rgb c = canvas.color.at(x, y);
      if (rho <= 0.7) {
        INFO("pixel (" << x << ", " << y << "), rho " << rho);
        REQUIRE(c.r == c.g);
        REQUIRE(std::abs(c.r - 205 * shade) <= 2.6);
      }
      if (rho <= 0.2) centreSum += c.r, ++centreCount;
      if (rho >= 0.9 && rho <= 0.97) rimSum += c.r, ++rimCount;
      if (rho > 1.02) REQUIRE(c == kWhite);  // outside the disk (the splat radius is 2/144)
    }
  REQUIRE(centreCount > 0);
  REQUIRE(rimCount > 0);
  CHECK(centreSum / centreCount > 200);
  CHECK(rimSum / rimCount < 0.65 * centreSum / centreCount);
}

TEST_CASE("lambert shading is two-sided and uses the ambient term", "[render]") {
  // Normals at 60° to the view: |n·v| = 0.5, shade ambient + (1 - ambient) / 2.
  const std::vector<Vec3> positions = {{2, 2, 0}, {6, 2, 0}, {10, 2, 0}};
  const std::vector<Vec3> normals = {{std::sqrt(0.75), 0, 0.5}, {0, std::sqrt(0.75), -0.5}, {0, 0, 3}};
  const std::vector<Rgb> colors = {{100, 200, 40}, {100, 200, 40}, {100, 200, 40}};
  Canvas canvas(14, 5, kWhite);
  drawPoints(canvas, pixelCamera(14, 5), {.positions = positions, .normals = normals, .colors = colors},
             {.radiusPixels = 1, .ambient = 0.2});
  // 0.2 + 0.8 · 0.5 = 0.6: (60, 120, 24); a non-unit normal is normalised.
  CHECK(canvas.color.at(2, 2) == Rgb{60, 120, 24});
  CHECK(canvas.color.at(6, 2) == Rgb{60, 120, 24});
  CHECK(canvas.color.at(10, 2) == Rgb{100, 200, 40});
}

TEST_CASE("automatic shading picks lambert, flat or edl from the columns", "[render]") {
  const std::vector<Vec3> positions = {{2, 2, 0}};
  const std::vector<Vec3> normals = {{0, 0, 1}};
  const std::vector<Rgb> colors = {kRed};
  const Camera camera = pixelCamera(5, 5);
  Canvas canvas(5, 5, kWhite);
  CHECK(drawPoints(canvas, camera, {.positions = positions, .normals = normals}).shading == PointShading::lambert);
  CHECK(drawPoints(canvas, camera, {.positions = positions, .normals = normals, .colors = colors}).shading ==
        PointShading::lambert);
  CHECK(drawPoints(canvas, camera, {.positions = positions, .colors = colors}).shading == PointShading::flat);
  CHECK(drawPoints(canvas, camera, {.positions = positions}).shading == PointShading::edl);
  CHECK(drawPoints(canvas, camera, {.positions = positions, .colors = colors}, {.shading = PointShading::edl})
            .shading == PointShading::edl);
  // No colours: the style's colour; a single splat on background is not darkened by EDL.
  Canvas grey(5, 5, kWhite);
  drawPoints(grey, camera, {.positions = positions}, {.radiusPixels = 1});
  CHECK(grey.color.at(2, 2) == kDefaultSurfaceColor);
}

TEST_CASE("eye-dome lighting leaves a plane facing the camera unshaded", "[render]") {
  std::vector<Vec3> positions;
  for (double y = 5; y <= 25; y += 0.5)
    for (double x = 5; x <= 35; x += 0.5) positions.push_back({x, y, 3});
  Canvas canvas(40, 30, kWhite);
  Camera camera = pixelCamera(40, 30);
  camera.nearDepth = 3;
  drawPoints(canvas, camera, {.positions = positions}, {.radiusPixels = 1});
  // Every drawn pixel, the border of the patch included (background never darkens).
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x)
      if (canvas.depth.at(x, y) != DepthBuffer::kEmpty) REQUIRE(canvas.color.at(x, y) == kDefaultSurfaceColor);
  CHECK(coveredPixels(canvas) > 500);
}

TEST_CASE("eye-dome lighting shades a 45 degree slope by about exp(-0.375 strength)", "[render]") {
  // Depth = x on a fine grid: each pixel's depth is that of the nearest
  // point within the splat radius, so neighbours R pixels apart along x
  // differ by R in depth. The three on the near side darken: with the
  // virtual eye H / scale = 64 in front of the pixel's depth,
  // ω = 3 log(64 / (64 - R)) / 8 ≈ 3 R / (8 · 64) and shade = exp(-s (64 / R) ω)
  // ≈ exp(-0.375 s) (exactly exp(-0.378) for R = 1, exp(-0.381) for R = 2).
  std::vector<Vec3> positions;
  for (double y = 4; y <= 60; y += 0.25)
    for (double x = 4; x <= 60; x += 0.25) positions.push_back({x, y, x});
  for (const int radius : {1, 2}) {
    for (const double strength : {1.0, 2.0}) {
      INFO("edlRadius " << radius << ", strength " << strength);
      Camera camera = pixelCamera(64, 64);
      Canvas canvas(64, 64, kWhite);
      // The pixel (30, 30) has depth 30.5 - 1.5 = 29: place the eye 64 in front of it.
      camera.nearDepth = 29;
      drawPoints(canvas, camera, {.positions = positions},
                 {.radiusPixels = 1.5, .edlStrength = strength, .edlRadius = radius});
      REQUIRE(canvas.depth.at(30, 30) == 29.0f);
      const double expected = 205 * std::exp(-0.375 * strength);
      CHECK(std::abs(canvas.color.at(30, 30).r - expected) <= 0.02 * expected);
    }
  }
}

TEST_CASE("eye-dome lighting darkens the far side of a depth step only", "[render]") {
  std::vector<Vec3> positions;
  for (double y = 2; y <= 28; y += 0.5)
    for (double x = 2; x <= 38; x += 0.5) positions.push_back({x, y, x < 20 ? 0.0 : 10.0});
  Camera camera = pixelCamera(40, 30);
  for (const double strength : {0.0, 1.0}) {
    Canvas canvas(40, 30, kWhite);
    drawPoints(canvas, camera, {.positions = positions}, {.radiusPixels = 0.5, .edlStrength = strength});
    // Columns 0..19 hold depth 0 (x < 20), 20.. depth 10.
    CHECK(canvas.color.at(19, 15) == kDefaultSurfaceColor);  // near side: nothing is nearer
    CHECK(canvas.color.at(30, 15) == kDefaultSurfaceColor);  // far from the step
    if (strength == 0) {
      CHECK(canvas.color.at(20, 15) == kDefaultSurfaceColor);
    } else {
      CHECK(canvas.color.at(20, 15).r < 150);
    }
  }
}

TEST_CASE("a world radius is converted with the camera scale and capped at 256 pixels", "[render]") {
  const std::vector<Vec3> positions = {{0, 0, 0}};
  Camera camera = fitCamera(BoundingBox{Vec3::Constant(-1), Vec3::Constant(1)},
                            {.width = 100, .height = 100, .view = ViewDirection::front()});
  Canvas canvas(100, 100, kWhite);
  CHECK(drawPoints(canvas, camera, {.positions = positions}, {.worldRadius = 0.1}).radiusPixels ==
        Approx(0.1 * camera.scale));
  CHECK(drawPoints(canvas, camera, {.positions = positions}, {.radiusPixels = 1000}).radiusPixels == 256);
}

TEST_CASE("drawPoints rejects bad radii, columns and shading parameters", "[render]") {
  const std::vector<Vec3> positions = {{1, 1, 0}, {2, 2, 0}};
  const std::vector<Vec3> oneNormal = {{0, 0, 1}};
  const std::vector<Rgb> threeColors(3, kRed);
  const Camera camera = pixelCamera(5, 5);
  Canvas canvas(5, 5, kWhite);
  CHECK_THROWS_AS(drawPoints(canvas, camera, {.positions = positions, .normals = oneNormal}), std::invalid_argument);
  CHECK_THROWS_AS(drawPoints(canvas, camera, {.positions = positions, .colors = threeColors}), std::invalid_argument);
  CHECK_THROWS_AS(drawPoints(canvas, camera, {.positions = positions}, {.radiusPixels = 0}), std::invalid_argument);
  CHECK_THROWS_AS(drawPoints(canvas, camera, {.positions = positions},
                             {.radiusPixels = std::numeric_limits<double>::infinity()}),
                  std::invalid_argument);
  CHECK_THROWS_AS(drawPoints(canvas, camera, {.positions = positions}, {.shading = PointShading::lambert}),
                  std::invalid_argument);
  CHECK_THROWS_AS(drawPoints(canvas, camera, {.positions = positions}, {.ambient = 1.5}), std::invalid_argument);
  CHECK_THROWS_AS(drawPoints(canvas, camera, {.positions = positions}, {.edlStrength = -1}), std::invalid_argument);
  CHECK_THROWS_AS(drawPoints(canvas, camera, {.positions = positions}, {.edlRadius = 0}), std::invalid_argument);
  // Nothing was drawn by the rejected calls.
  CHECK(coveredPixels(canvas) == 0);
}

TEST_CASE("fillGaps hides a far surface seen through a gap between near splats, and keeps silhouettes", "[render]") {
  // A near plane (depth 0, blue) of points every 2 pixels with radius 1.2
  // over a far plane (depth 50, red) that covers the image. One near point is
  // missing: without fillGaps the far plane shows through its gap.
  const int width = 60, height = 40;
  auto draw = [&](bool fill, int nearColumns) {
    std::vector<Vec3> positions;
    std::vector<Rgb> colors;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        positions.emplace_back(x + 0.5, y + 0.5, 50);
        colors.push_back(kRed);
      }
    for (int y = 1; y < height; y += 2)
      for (int x = 1; x < nearColumns; x += 2) {
        if (x == 29 && y == 19) continue;  // the gap
        positions.emplace_back(x, y, 0);
        colors.push_back(kBlue);
      }
    Canvas canvas(width, height, kWhite);
    drawPoints(canvas, pixelCamera(width, height), {.positions = positions, .colors = colors},
               {.radiusPixels = 1.2, .fillGaps = fill});
    return canvas;
  };
  auto redInside = [](const Canvas& canvas, int columns) {
    std::size_t count = 0;
    for (int y = 2; y < canvas.height() - 2; ++y)
      for (int x = 2; x < columns - 2; ++x) count += canvas.color.at(x, y) == kRed ? 1 : 0;
    return count;
  };
  CHECK(redInside(draw(false, width), width) > 0);
  CHECK(redInside(draw(true, width), width) == 0);
  // The near plane over the left half only: its right edge is a silhouette
  // over the far plane, and filling moves it by no pixel.
  CHECK(drawnPixels(draw(true, 30)) == drawnPixels(draw(false, 30)));
  CHECK(test::pixelsOfColor(draw(true, 30).color, kRed) == test::pixelsOfColor(draw(false, 30).color, kRed));
}
