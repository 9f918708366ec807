// One call from data to picture: meshes and point clouds through a camera
// fitted to all of them, with an optional title and colorbar. What a
// `Render` node or `pcflow render` needs; the pieces (fitCamera, drawMesh,
// drawPoints, drawColorbar, drawTitle) stay available for other layouts.
//
//   Colorized c = colorize(curvature, {.colormap = Colormap::coolwarm, .symmetric = true});
//   RgbImage image = renderScene({.points = {{.data = {.positions = xyz, .colors = c.colors}}}},
//                                {.title = "torus", .colorbar = ColorbarOptions{
//                                    .colormap = Colormap::coolwarm, .range = c.range,
//                                    .label = "mean_curvature", .invalidCount = c.invalidCount}});
//   writePng(image, "torus.png");
//
// Layout: the title band across the top, the colorbar panel at the right,
// the scene fitted into what is left (with the margin). Meshes are drawn
// before points, each list in order; a later layer depth-tests against the
// earlier ones.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "pcflow/geometry/render/annotate.hpp"
#include "pcflow/geometry/render/camera.hpp"
#include "pcflow/geometry/render/image.hpp"
#include "pcflow/geometry/render/mesh.hpp"
#include "pcflow/geometry/render/points.hpp"

namespace pcflow {

struct PointLayer {
  PointData data = {};
  PointStyle style = {};
};

struct MeshLayer {
  MeshData data = {};
  MeshStyle style = {};
};

// Borrows the layers' data for the duration of the render call.
struct Scene {
  std::vector<MeshLayer> meshes = {};
  std::vector<PointLayer> points = {};
};

struct RenderOptions {
  int width = 1024;
  int height = 768;
  ViewDirection view = {};                  // iso
  double margin = 0.05;                     // see CameraOptions
  Rgb background = {255, 255, 255};
  std::string title = {};                   // empty: no title band
  std::optional<ColorbarOptions> colorbar = {};
  int textScale = 0;                        // 0: max(1, height / 384)
  Rgb textColor = {20, 20, 20};
};

struct FrameLayout {
  PixelRect content;    // where the scene is fitted
  PixelRect title;      // empty without a title
  PixelRect colorbar;   // empty without a colorbar
  int textScale = 1;
};

// std::invalid_argument for an image size outside 1..kMaxImageSide or a
// negative textScale.
FrameLayout frameLayout(const RenderOptions& options);

// The camera renderScene uses: fitted to the bounding box of every layer's
// positions (non-finite ones skipped) within frameLayout(options).content.
Camera sceneCamera(const Scene& scene, const RenderOptions& options);

RgbImage renderScene(const Scene& scene, const RenderOptions& options = {});

}  // namespace pcflow
