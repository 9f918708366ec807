// Render: points and/or a mesh drawn by the software renderer
// (geometry/render/) into a PNG.
#include <unordered_map>

#include "pcflow/geometry/io/png.hpp"
#include "pcflow/geometry/render/attribute_colors.hpp"
#include "pcflow/geometry/render/render.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/output_file.hpp"

namespace pcflow::nodes {

static NodeSpec renderSpec() {
  const ViewDirection iso = ViewDirection::iso(), front = ViewDirection::front(), side = ViewDirection::side(),
                      top = ViewDirection::top();
  return NodeSpec("Render", "Draw points and/or a mesh into a PNG (software renderer, no display needed)")
      .category("sinks")
      .version(1)
      .input("points", typeOf<PointCloud>(), {.optional = true, .doc = "drawn as splats; its columns can colour"})
      .input("mesh", typeOf<Mesh>(), {.optional = true, .doc = "drawn as shaded triangles"})
      .requireAnyInput({"points", "mesh"})
      .param(Param::outputPath("path").doc("the PNG to write; its folder is created"))
      .param(Param::text("color").def("none").doc(
          "a column of `points` (or `NAME[i]`, one component of it): a scalar through `colormap` with a colorbar; `normal` (any other 3-vector) as a "
          "normal map, flipped toward the viewer (PCA normals have no sign); `color`/`rgb` as is; ground truth by its "
          "own name (`truth.kmax`), never in place of a missing estimate. none: grey, shaded by the normals when there are some"))
      .param(Param::choice("colormap", {"viridis", "coolwarm", "gray"}).def("viridis").doc("for scalar colours"))
      .param(Param::reals("range").size(2).preset("auto", {}).def("auto").doc(
          "[lo, hi] of the colormap; auto: the 1st to 99th percentile of the finite values"))
      .param(Param::reals("view").size(2)
                 .preset("iso", {iso.azimuth, iso.elevation})
                 .preset("front", {front.azimuth, front.elevation})
                 .preset("side", {side.azimuth, side.elevation})
                 .preset("top", {top.azimuth, top.elevation})
                 .def("iso")
                 .doc("iso | front | side | top, or [azimuth, elevation] in degrees (z up; front looks along +y)"))
      .param(Param::integers("size").size(2).min(16).max(8192).def(std::vector<std::int64_t>{1024, 768}).doc("[width, height] in pixels"))
      .param(Param::length("splat", LengthUnit::pixels)
                 .above(0)
                 .allowAuto("2 point spacings (estimated on at most 100k points)")
                 .def("auto")
                 .doc("the diameter of a point's disk: pixels (a plain number), `N spacing`, or a length in N diagonal"))
      .param(Param::choice("shading", {"smooth", "flat"}).def("smooth").doc(
          "meshes: per-vertex normals (the mesh's vertex column `normal` when it has one, else area-weighted face "
          "normals) or per-face normals"))
      .param(Param::boolean("wireframe").def(false).doc("meshes: draw every edge"))
      .param(Param::boolean("boundary").def(true).doc("meshes: draw the edges of holes and borders in red"))
      .param(Param::boolean("draw_points").def(true).doc(
          "with a mesh wired too: false draws the mesh alone, coloured from `points` through its origin mapping"))
      .param(Param::text("title").def("").doc("a line of text above the picture; empty: none"))
      .doc("At least one of `points` and `mesh` must be wired. The camera is orthographic and fitted to "
           "everything drawn. Points with normals are lit by a headlight (two-sided, so unoriented normals "
           "shade the same); points without normals or colours get eye-dome lighting. The same inputs give the "
           "same PNG bytes at any thread count.");
}

namespace {

ColorizeOptions colorizeOptions(NodeContext& context) {
  ColorizeOptions options{.colormap = parseColormap(context.text("colormap"))};
  const std::vector<double>& range = context.reals("range");
  if (range.size() == 2) options.range = ValueRange{range[0], range[1]};
  return options;
}

// The splat radius: pixels as given, or a world radius for the cloud.
void setSplatRadius(NodeContext& context, const PointCloud& cloud, PointStyle& style) {
  const Length splat = context.length("splat");
  if (splat.unit == LengthUnit::pixels) {
    style.radiusPixels = splat.value / 2;
    return;
  }
  try {
    const double diameter = resolveLength(context, "splat", cloud, [&] {
      return 2 * estimateSpacing(cloud.positions(), {.maxPoints = 100'000});
    });
    if (diameter > 0) style.worldRadius = diameter / 2;
    else context.warn("splat: the length is 0 for this cloud; drew " + std::to_string(2 * style.radiusPixels) + "-pixel disks");
  } catch (const std::invalid_argument& e) {  // too few distinct points for a spacing
    if (splat.unit != LengthUnit::automatic) throw;
    style.radiusPixels = 2;
    context.warn(std::string("splat: auto drew 4-pixel disks: ") + e.what());
  }
}

// A `color` naming a column the points lack while their ground truth has it
// (Sample's `truth.kmax` for `kmax`): the truth is drawn only when asked for
// by its own name, so a picture labelled `kmax` is always an estimate.
void refuseTruthInPlaceOfEstimate(const PointCloud& cloud, const std::string& colorColumn) {
  const std::size_t open = colorColumn.rfind('[');
  const std::string column =
      open != std::string::npos && colorColumn.back() == ']' ? colorColumn.substr(0, open) : colorColumn;
  if (cloud.has(colorColumn) || cloud.has(column) || !cloud.has("truth." + column)) return;
  throw std::invalid_argument("color: the points have no column '" + column + "', only its ground truth 'truth." +
                              column + "' (exact values, not an estimate); write `color: truth." + colorColumn +
                              "` to draw the truth");
}

// `NAME[i]`: component i of a vector column, as a scalar; nullopt when the
// name has no such form or the cloud has a column of that very name.
std::optional<std::vector<double>> columnComponent(const PointCloud& cloud, const std::string& name) {
  const std::size_t open = name.rfind('[');
  if (open == std::string::npos || name.back() != ']' || cloud.has(name)) return std::nullopt;
  const Column* column = cloud.find(name.substr(0, open));
  const std::string digits = name.substr(open + 1, name.size() - open - 2);
  if (!column || digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const int component = std::stoi(digits);
  if (component >= column->width())
    throw std::invalid_argument("color: column '" + column->name() + "' has " + std::to_string(column->width()) +
                                " components, so '" + name + "' is not one");
  std::vector<double> values(cloud.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = column->at(i, component);
  return values;
}

// The mesh vertices' colours from the cloud's: through origin, or one to
// one when the mesh has as many vertices as the cloud has points.
std::vector<Rgb> meshVertexColors(const Mesh& mesh, const std::vector<Rgb>& pointColors) {
  std::vector<Rgb> colors(mesh.vertexCount());
  const auto origin = mesh.origin();
  if (origin.empty() && mesh.vertexCount() != pointColors.size())
    throw std::invalid_argument("color: the mesh has " + std::to_string(mesh.vertexCount()) +
                                " vertices and no origin mapping onto the " + std::to_string(pointColors.size()) +
                                " points; wire the points its vertices come from");
  for (std::size_t v = 0; v < colors.size(); ++v) {
    const std::size_t point = origin.empty() ? v : static_cast<std::size_t>(origin[v]);
    if (point >= pointColors.size())
      throw std::invalid_argument("color: mesh vertex " + std::to_string(v) + " comes from point " +
                                  std::to_string(point) + ", beyond the " + std::to_string(pointColors.size()) +
                                  " points wired");
    colors[v] = pointColors[point];
  }
  return colors;
}

// Faces on one vertex per origin index: the copies Mesh::fromArrays made of
// non-manifold vertices are drawn as the vertex they copy, so their edges are
// not taken for holes and smooth shading averages across them.
std::vector<std::array<Index, 3>> facesOnOriginalVertices(const Mesh& mesh) {
  std::vector<std::array<Index, 3>> faces = mesh.triangles();
  const auto origin = mesh.origin();
  if (origin.empty()) return faces;
  std::unordered_map<std::int32_t, Index> first;  // origin index -> its first vertex
  std::vector<Index> canonical(origin.size());
  for (std::size_t v = 0; v < origin.size(); ++v)
    canonical[v] = first.try_emplace(origin[v], static_cast<Index>(v)).first->second;
  for (auto& face : faces)
    for (Index& v : face) v = canonical[v];
  return faces;
}

}  // namespace

static void runRender(NodeContext& context) {
  const PointCloud* cloud = context.has("points") ? &context.in<PointCloud>("points") : nullptr;
  const Mesh* mesh = context.has("mesh") ? &context.in<Mesh>("mesh") : nullptr;
  const std::vector<std::int64_t>& size = context.integers("size");
  const std::vector<double>& view = context.reals("view");
  RenderOptions options{.width = static_cast<int>(size[0]),
                        .height = static_cast<int>(size[1]),
                        .view = {view[0], view[1]},
                        .title = context.text("title")};

  const std::string& colorColumn = context.text("color");
  std::optional<AttributeColors> colors;
  if (colorColumn != "none") {
    if (!cloud) throw std::invalid_argument("color: '" + colorColumn + "' names a column of `points`, which is not wired");
    const Vec3 towardsViewer = -viewBasis(options.view).forward;
    refuseTruthInPlaceOfEstimate(*cloud, colorColumn);
    if (const auto component = columnComponent(*cloud, colorColumn))
      colors = attributeColors(colorColumn, 1, *component, colorizeOptions(context));
    else {
      const Column& column = cloud->column(colorColumn);
      colors = attributeColors(colorColumn, column.width(), column.values(), colorizeOptions(context), towardsViewer);
    }
    options.colorbar = colors->colorbar;
  }

  Scene scene;
  std::vector<Vec3> vertices;
  std::vector<std::array<Index, 3>> triangles;
  std::vector<Rgb> vertexColors;
  if (mesh) {
    vertices = mesh->vertices();
    triangles = facesOnOriginalVertices(*mesh);
    if (colors && !context.boolean("draw_points")) vertexColors = meshVertexColors(*mesh, colors->colors);
    const Column* normals = mesh->findVertexColumn("normal");
    const std::span<const Vec3> vertexNormals =
        normals && normals->width() == 3 ? normals->vec3() : std::span<const Vec3>();
    scene.meshes.push_back({.data = {.positions = vertices,
                                     .faces = triangles,
                                     .vertexNormals = vertexNormals,
                                     .vertexColors = vertexColors},
                            .style = {.shading = context.text("shading") == "flat" ? MeshShading::flat : MeshShading::smooth,
                                      .wireframe = context.boolean("wireframe"),
                                      .boundary = context.boolean("boundary")}});
  }
  if (cloud && (!mesh || context.boolean("draw_points"))) {
    PointLayer layer{.data = {.positions = cloud->positions()}};
    // a normal map or given colours are shown as they are, unshaded
    const bool shaded = !colors || colors->coloring == AttributeColoring::colormap;
    if (shaded && cloud->has("normal") && cloud->column("normal").width() == 3) layer.data.normals = cloud->vectors("normal");
    if (colors) layer.data.colors = colors->colors;
    if (!shaded) layer.style.shading = PointShading::flat;
    if (!cloud->empty()) setSplatRadius(context, *cloud, layer.style);
    scene.points.push_back(layer);
  }
  context.throwIfCancelled();
  const RgbImage image = renderScene(scene, options);
  context.throwIfCancelled();
  const std::filesystem::path path = context.text("path");
  createOutputFolder(path);
  context.wrote(writePng(image, path));
}

void addRender(Registry& registry) { registry.add(renderSpec(), runRender); }

}  // namespace pcflow::nodes
