// renderScene and its layout (geometry/render/render.hpp), the colorbar and
// title of annotate.hpp, and determinism: the same scene gives the same
// pixels at 1 and 2 TBB threads.
#include <catch2/catch.hpp>

#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "geometry/render/render_test_util.hpp"
#include "pcflow/geometry/render/render.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;
using pcflow::test::pixelsOfColor;

namespace {

constexpr Rgb kWhite{255, 255, 255};

std::size_t pixelsOfColorIn(const RgbImage& image, const PixelRect& rect, Rgb color) {
  std::size_t count = 0;
  for (int y = rect.y; y < rect.y + rect.height; ++y)
    for (int x = rect.x; x < rect.x + rect.width; ++x) count += image.at(x, y) == color ? 1 : 0;
  return count;
}


}  // namespace

TEST_CASE("frameLayout gives the title band the top and the colorbar the right", "[render]") {
  const FrameLayout plain = frameLayout({.width = 800, .height = 600});
  CHECK(plain.content == PixelRect{0, 0, 800, 600});
  CHECK(plain.title.empty());
  CHECK(plain.colorbar.empty());
  CHECK(plain.textScale == 1);  // max(1, 600 / 384)
  CHECK(frameLayout({.height = 768}).textScale == 2);
  CHECK(frameLayout({.height = 768, .textScale = 3}).textScale == 3);

  const ColorbarOptions colorbar{.range = {-1, 2}, .label = "mean_curvature"};
  const FrameLayout full = frameLayout({.width = 1024, .height = 768, .title = "torus", .colorbar = colorbar});
  const int band = titleBandHeight(2);
  const int panel = colorbarPanelWidth(colorbar, 2);
  CHECK(band == 14 + 12);
  CHECK(full.title == PixelRect{0, 0, 1024, band});
  CHECK(full.colorbar == PixelRect{1024 - panel, band, panel, 768 - band});
  CHECK(full.content == PixelRect{0, band, 1024 - panel, 768 - band});

  CHECK_THROWS_AS(frameLayout({.width = 0}), std::invalid_argument);
  CHECK_THROWS_AS(frameLayout({.height = kMaxImageSide + 1}), std::invalid_argument);
  CHECK_THROWS_AS(frameLayout({.textScale = -1}), std::invalid_argument);
}

TEST_CASE("sceneCamera fits every layer into the content rectangle", "[render]") {
  const std::vector<Vec3> cloud = {{0, 0, 0}, {1, 1, 1}};
  const std::vector<Vec3> mesh = {{-3, 0, 0}, {0, 2, 0}, {0, 0, 0.5}};
  const Scene scene{.meshes = {{.data = {.positions = mesh}}}, .points = {{.data = {.positions = cloud}}}};
  const RenderOptions options{.width = 640, .height = 480, .title = "t", .colorbar = ColorbarOptions{}};
  const Camera camera = sceneCamera(scene, options);
  const PixelRect content = frameLayout(options).content;
  const double margin = 0.05 * std::min(content.width, content.height);
  for (const std::vector<Vec3>* layer : {&cloud, &mesh})
    for (const Vec3& p : *layer) {
      const Vec3 q = camera.project(p);
      CHECK(q.x() >= content.x + margin - 1e-9);
      CHECK(q.x() <= content.x + content.width - margin + 1e-9);
      CHECK(q.y() >= content.y + margin - 1e-9);
      CHECK(q.y() <= content.y + content.height - margin + 1e-9);
    }
  // The box of both layers, [-3, 1] × [0, 2] × [0, 1], is what is fitted.
  const Camera boxCamera = fitCamera(BoundingBox{Vec3(-3, 0, 0), Vec3(1, 2, 1)},
                                     {.width = 640, .height = 480, .viewport = content});
  CHECK(camera.scale == Approx(boxCamera.scale).epsilon(1e-12));
}

TEST_CASE("renderScene of nothing is the background", "[render]") {
  const RgbImage image = renderScene({}, {.width = 64, .height = 32, .background = {1, 2, 3}});
  CHECK(image.width == 64);
  CHECK(image.height == 32);
  CHECK(pixelsOfColor(image, {1, 2, 3}) == 64 * 32);
}

TEST_CASE("renderScene draws the points inside the content, grey when uncoloured", "[render]") {
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = 20000, .seed = 2});
  const RenderOptions options{.width = 320, .height = 240};
  const RgbImage image = renderScene({.points = {{.data = {.positions = torus.positions}}}}, options);
  // EDL only darkens: every drawn pixel is a shade of the default grey.
  std::size_t drawn = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      if (c == kWhite) continue;
      ++drawn;
      REQUIRE(c.r == c.g);
      REQUIRE(c.g == c.b);
      REQUIRE(c.r <= kDefaultSurfaceColor.r);
    }
  CHECK(drawn > 320 * 240 / 10);
  // Nothing in the margin: 0.05 · 240 = 12 pixels, less the splat radius.
  for (int x = 0; x < 320; ++x) {
    CHECK(image.at(x, 0) == kWhite);
    CHECK(image.at(x, 9) == kWhite);
    CHECK(image.at(x, 230) == kWhite);
  }
}

TEST_CASE("renderScene draws the colorbar with its label and the title", "[render]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 5000, .seed = 1});
  std::vector<double> height(sphere.positions.size());
  for (std::size_t i = 0; i < height.size(); ++i) height[i] = sphere.positions[i].z();
  const Colorized c = colorize(height, {.colormap = Colormap::viridis});
  const Rgb textColor{20, 20, 20};
  const RenderOptions options{.width = 480,
                              .height = 384,
                              .title = "sphere height",
                              .colorbar = ColorbarOptions{.colormap = Colormap::viridis, .range = c.range,
                                                          .label = "height"},
                              .textColor = textColor};
  const RgbImage image = renderScene({.points = {{.data = {.positions = sphere.positions, .colors = c.colors}}}}, options);
  const FrameLayout layout = frameLayout(options);
  REQUIRE(layout.textScale == 1);
  CHECK(pixelsOfColorIn(image, layout.title, textColor) > 50);
  // The panel holds text (label, hi, lo, frame) and the gradient's end colours.
  CHECK(pixelsOfColorIn(image, layout.colorbar, textColor) > 100);
  // Its rows sample t at their centres: 1 - 0.5 / barHeight at the top.
  const int barHeight = layout.colorbar.height * 3 / 5;
  CHECK(pixelsOfColorIn(image, layout.colorbar, colormapColor(Colormap::viridis, 1 - 0.5 / barHeight)) >= 6);
  CHECK(pixelsOfColorIn(image, layout.colorbar, colormapColor(Colormap::viridis, 0.5 / barHeight)) >= 6);
  // The points are drawn in their colours inside the content only.
  CHECK(pixelsOfColorIn(image, layout.content, c.colors[0]) > 0);
}

TEST_CASE("drawColorbar lays out label, gradient, values and the non-finite swatch", "[render]") {
  const Rgb ink{0, 0, 0};
  const ColorbarOptions options{.colormap = Colormap::gray, .range = {-0.5, 2}, .label = "k1", .invalidCount = 7};
  const int width = colorbarPanelWidth(options, 1);
  // The widest text is "7 non-finite": swatch 7 + pad 3 + 12 glyphs (71), plus 2 pads.
  CHECK(width == 7 + 3 + 71 + 6);
  RgbImage image(width, 200, kWhite);
  drawColorbar(image, {0, 0, width, 200}, options, {.scale = 1, .color = ink});
  // Bar: 60% of 200 = 120 rows from y = 40, 6 wide from x = 3; gray goes
  // from white at the top to black at the bottom.
  const int barTop = 40, barLeft = 3;
  CHECK(image.at(barLeft, barTop) == colormapColor(Colormap::gray, 1 - 0.5 / 120));
  CHECK(image.at(barLeft + 5, barTop + 119) == colormapColor(Colormap::gray, 0.5 / 120));
  CHECK(image.at(barLeft, barTop + 60) == colormapColor(Colormap::gray, 1 - 60.5 / 120));
  // The frame around it.
  CHECK(image.at(barLeft - 1, barTop + 50) == ink);
  CHECK(image.at(barLeft + 6, barTop + 50) == ink);
  CHECK(image.at(barLeft + 2, barTop - 1) == ink);
  CHECK(image.at(barLeft + 2, barTop + 120) == ink);
  // The label above the bar: ink in rows [barTop - 7 - 6, barTop - 6).
  CHECK(pixelsOfColorIn(image, {0, barTop - 13, width, 7}, ink) > 10);
  // The swatch of the invalid colour, below the bar.
  CHECK(pixelsOfColorIn(image, {0, barTop + 121, width, 200 - barTop - 121}, kInvalidValueColor) == 49);
  // Without non-finite values there is no swatch.
  RgbImage clean(width, 200, kWhite);
  drawColorbar(clean, {0, 0, width, 200}, {.colormap = Colormap::gray, .range = {-0.5, 2}, .label = "k1"},
               {.scale = 1, .color = ink});
  CHECK(pixelsOfColorIn(clean, {0, barTop + 121, width, 200 - barTop - 121}, kInvalidValueColor) == 0);
  // And every text lies inside the panel: no ink in the last column.
  for (int y = 0; y < 200; ++y) CHECK(image.at(width - 1, y) == kWhite);
}

TEST_CASE("drawTitle centres the title in its band", "[render]") {
  const Rgb ink{0, 0, 0};
  RgbImage image(200, 20, kWhite);
  drawTitle(image, {0, 0, 200, titleBandHeight(1)}, "HH", {.color = ink});
  int minX = 200, maxX = -1;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 200; ++x)
      if (image.at(x, y) == ink) minX = std::min(minX, x), maxX = std::max(maxX, x);
  // "HH" is 11 pixels wide, ink in its first and last column: from (200 - 11) / 2 = 94.
  CHECK(minX == 94);
  CHECK(maxX == 94 + 10);
}

TEST_CASE("renderScene gives the same pixels at 1 and 2 threads", "[render]") {
  // A mesh, EDL points, lambert points and coloured points, with a colorbar:
  // every code path that runs in parallel.
  const GridMesh mesh = torusGridMesh(60, 24);
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 30000, .seed = 5, .radius = 0.6});
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = 30000, .seed = 6});
  std::vector<Vec3> shifted = torus.positions;
  for (Vec3& p : shifted) p += Vec3(0.5, 0.3, 0.2);
  const Colorized c = colorize(torus.meanCurvature, {.colormap = Colormap::coolwarm, .symmetric = true});
  const Scene scene{
      .meshes = {{.data = {.positions = mesh.positions, .faces = mesh.faces},
                  .style = {.shading = MeshShading::smooth, .wireframe = true}}},
      .points = {{.data = {.positions = sphere.positions}},
                 {.data = {.positions = sphere.positions, .normals = sphere.normal}, .style = {.radiusPixels = 2.5}},
                 {.data = {.positions = shifted, .colors = c.colors}}}};
  const RenderOptions options{.width = 400, .height = 300, .title = "determinism",
                              .colorbar = ColorbarOptions{.colormap = Colormap::coolwarm, .range = c.range}};
  RgbImage single, dual;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    single = renderScene(scene, options);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    dual = renderScene(scene, options);
  }
  CHECK(single.width == 400);
  CHECK(single == dual);
  // Not trivially so: the picture has content.
  CHECK(pixelsOfColor(single, kWhite) < 400 * 300 * 9 / 10);
}
