#include "pcflow/geometry/render/render.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pcflow {

namespace {

void include(BoundingBox& box, Positions positions) {
  const BoundingBox layer = boundingBox(positions);
  if (layer.empty()) return;
  box.min = box.min.cwiseMin(layer.min);
  box.max = box.max.cwiseMax(layer.max);
}

}  // namespace

FrameLayout frameLayout(const RenderOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > kMaxImageSide ||
      options.height > kMaxImageSide)
    throw std::invalid_argument("render: image size " + std::to_string(options.width) + " x " +
                                std::to_string(options.height) + " is outside 1.." +
                                std::to_string(kMaxImageSide));
  if (options.textScale < 0) throw std::invalid_argument("render: textScale must be >= 0");
  FrameLayout layout;
  layout.textScale = options.textScale > 0 ? options.textScale : std::max(1, options.height / 384);
  layout.content = {0, 0, options.width, options.height};
  if (!options.title.empty()) {
    const int band = std::min(titleBandHeight(layout.textScale), options.height / 2);
    layout.title = {0, 0, options.width, band};
    layout.content.y = band;
    layout.content.height -= band;
  }
  if (options.colorbar) {
    const int panel = std::min(colorbarPanelWidth(*options.colorbar, layout.textScale), options.width / 2);
    layout.colorbar = {options.width - panel, layout.content.y, panel, layout.content.height};
    layout.content.width -= panel;
  }
  return layout;
}

Camera sceneCamera(const Scene& scene, const RenderOptions& options) {
  BoundingBox box;
  for (const MeshLayer& layer : scene.meshes) include(box, layer.data.positions);
  for (const PointLayer& layer : scene.points) include(box, layer.data.positions);
  return fitCamera(box, {.width = options.width,
                         .height = options.height,
                         .view = options.view,
                         .margin = options.margin,
                         .viewport = frameLayout(options).content});
}

RgbImage renderScene(const Scene& scene, const RenderOptions& options) {
  const FrameLayout layout = frameLayout(options);
  const Camera camera = sceneCamera(scene, options);
  Canvas canvas(options.width, options.height, options.background);
  for (const MeshLayer& layer : scene.meshes) drawMesh(canvas, camera, layer.data, layer.style);
  for (const PointLayer& layer : scene.points) drawPoints(canvas, camera, layer.data, layer.style);
  const TextStyle text{.scale = layout.textScale, .color = options.textColor};
  if (!options.title.empty()) drawTitle(canvas.color, layout.title, options.title, text);
  if (options.colorbar) drawColorbar(canvas.color, layout.colorbar, *options.colorbar, text);
  return std::move(canvas.color);
}

}  // namespace pcflow
