// Triangle meshes: depth-buffered rasterization with flat or smooth Lambert
// shading, and optional wireframe and boundary edges drawn on top.
//
//   drawMesh(canvas, camera, {.positions = vertices, .faces = faces}, {.wireframe = true});
//
// Coverage follows the top-left rule on vertices snapped to 1/256 pixel, with
// exact integer edge functions: a pixel whose centre lies on an edge shared
// by two triangles belongs to exactly one of them, so a mesh leaves no cracks
// and paints no pixel twice. Depth is interpolated linearly (exact for an
// orthographic camera). The nearest face wins a pixel; at equal depth the
// lower face index does, whatever the thread count.
//
// Shading is two-sided Lambert with a headlight: colour × (ambient +
// (1 - ambient) |n·v|), v the view direction; n is the face normal (flat)
// or the vertex normals interpolated and normalised (smooth; computed by
// meshVertexNormals when not given).
//
// Edges are drawn after the faces, 1 pixel wide (boundary: boundaryWidth),
// over pixels where one of the edge's own faces is visible, or where the
// edge is no deeper than the depth buffer plus edgeDepthBias pixels' worth
// of depth (which lets it show along silhouettes and over the faces around
// its end points). Boundary edges are those with exactly one incident face.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "pcflow/geometry/render/camera.hpp"
#include "pcflow/geometry/render/image.hpp"
#include "pcflow/geometry/render/points.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

enum class MeshShading { flat, smooth };

// What to draw; borrowed for the duration of the call. vertexNormals and
// vertexColors are empty or have one entry per position, faceColors empty
// or one per face; vertex colours are interpolated, face colours win over
// them.
struct MeshData {
  Positions positions = {};
  std::span<const std::array<Index, 3>> faces = {};
  std::span<const Vec3> vertexNormals = {};
  std::span<const Rgb> vertexColors = {};
  std::span<const Rgb> faceColors = {};
};

struct MeshStyle {
  MeshShading shading = MeshShading::flat;
  Rgb color = kDefaultSurfaceColor;  // faces without colours
  double ambient = 0.25;             // the shade of a face seen edge-on
  bool wireframe = false;            // every edge, in wireColor
  Rgb wireColor = {40, 40, 40};
  bool boundary = true;              // edges with one incident face, in boundaryColor
  Rgb boundaryColor = {230, 0, 0};
  int boundaryWidth = 2;             // pixels, across the line
  double edgeDepthBias = 2;          // pixels' worth of depth (divided by camera.scale)
};

struct MeshDrawResult {
  std::size_t pixelsCovered = 0;     // pixels the faces won
  std::size_t facesSkipped = 0;      // a non-finite vertex, or one over 2^20 pixels off the image
  std::size_t boundaryEdges = 0;     // edges with one incident face
};

// Rasterizes the mesh into the canvas (depth-tested against what it holds).
// std::invalid_argument for a face index out of range, an attribute of the
// wrong length, ambient outside [0, 1], boundaryWidth < 1 or a negative bias.
MeshDrawResult drawMesh(Canvas& canvas, const Camera& camera, const MeshData& mesh,
                        const MeshStyle& style = {});

// The edges {a, b} (a < b) with exactly one incident face, sorted; faces
// with a repeated vertex contribute only their proper edges.
std::vector<std::array<Index, 2>> meshBoundaryEdges(std::span<const std::array<Index, 3>> faces);

// Area-weighted vertex normals: the sum of (p1 - p0) × (p2 - p0) over the
// incident faces, normalised (the right-hand rule orients them); zero for a
// vertex without a face of non-zero area.
std::vector<Vec3> meshVertexNormals(Positions positions, std::span<const std::array<Index, 3>> faces);

}  // namespace pcflow
