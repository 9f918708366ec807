// `pcflow view`: clouds and meshes as one self-contained HTML page with a
// small WebGL viewer (runtime/viewer/: the page, its script and style, built
// into the library). Plain data in, HTML text out; nothing is read or written
// here.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// One per-point attribute, `width` doubles per point, point-major
// (values[i * width + c]), as in ColumnData. In the viewer's "colour by" list,
// width 1 is a scalar (colormap); width 3 named "color"/"colour"/"rgb" is a
// colour (0..1, or 0..255 when any value exceeds 1); any other width 3 is a
// direction (normal map); other widths become one scalar per component,
// "NAME[0]", "NAME[1]", ...
struct ViewerColumn {
  std::string name = {};
  int width = 1;
  std::vector<double> values = {};
};

// One cloud or mesh the user can toggle ("bunny.ply", or "raw" / "denoised").
struct ViewerLayer {
  std::string name = {};
  std::vector<Vec3> positions = {};                      // must be finite to be drawn
  std::vector<std::array<Index, 3>> triangles = {};   // empty: a point cloud
  std::vector<ViewerColumn> columns = {};
};

struct ViewerOptions {
  // Points embedded in all, shared across layers in proportion to their sizes
  // (a mesh counts the vertices it embeds). The page shows "showing 2,000,000 of
  // 10,000,000 points".
  std::size_t pointBudget = 2'000'000;
  std::string title = {};  // empty: the layer names
  char upAxis = 'z';       // 'x', 'y' or 'z': the "up" of the orbit camera
  std::string colorBy = {};  // the column shown first ("colour by"); empty or unknown: none
};

// The whole page: the viewer's script and style inline, the data as base64
// Float32 arrays in a JSON block, nothing loaded from elsewhere. Byte for byte
// the same for the same input.
//
// Positions are embedded relative to the bounding-box centre of all layers,
// divided by its half diagonal, both computed in double, so that clouds far
// from the origin (UTM offsets of 10^6) keep their float precision. Scalar
// columns are embedded relative to the middle of their range, for the same
// reason. A cloud over its share of the budget keeps strideSample(n, share)
// of its points; a mesh over its share keeps a strideSample of its
// triangles, as many as keep the vertices they use within the share (at
// least one triangle).
//
// The page reports its outcome in <div id="pcflow-status" data-state=...>:
// "ready" once the first frame is drawn, "error" (with the message, also shown
// in the page) on any exception or when WebGL is unavailable. The query
// `?webgl=0` makes it behave as if WebGL were unavailable; `?color=NAME`
// overrides options.colorBy.
//
// Throws std::invalid_argument for a triangle index outside its layer, a
// column whose size is not width * positions, a width below 1, or an upAxis
// other than x, y, z.
// *shownPoints, when given, receives the number of points embedded.
std::string viewerHtml(const std::vector<ViewerLayer>& layers, const ViewerOptions& options = {},
                       std::size_t* shownPoints = nullptr);

// A point file's table as a layer: its positions and every column.
ViewerLayer viewerLayer(std::string name, const PointTable& table);

// `keep` indices out of [0, count), increasing and spread over the whole
// range: one from each of `keep` consecutive equal strides, at an offset
// within the stride given by a hash of the stride number (so that a scan's
// regular structure cannot alias with the stride). All of them when keep >=
// count. Deterministic.
std::vector<std::size_t> strideSample(std::size_t count, std::size_t keep);

}  // namespace pcflow
