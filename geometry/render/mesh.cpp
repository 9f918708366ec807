#include "pcflow/geometry/render/mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/render/visibility.hpp"

namespace pcflow {

namespace {

using render_detail::kNoPrimitive;
using Face = std::array<Index, 3>;

// Vertices are snapped to 1/256 pixel. Coordinates are limited to 2^20
// pixels (2^28 in fixed point), so that edge functions, products of two
// differences, stay below 2^58 and are exact in 64-bit integers.
constexpr std::int64_t kSubpixel = 256;
constexpr double kMaxCoordinate = 1 << 20;

struct ScreenVertex {
  std::int64_t x = 0;  // fixed point, 1/256 pixel
  std::int64_t y = 0;
  double depth = 0;
  bool valid = false;
};

struct ScreenFace {
  Face v{};                // oriented so that area2 > 0
  std::int64_t area2 = 0;  // twice the signed area in fixed point; 0: not drawn
  int firstColumn = 0, lastColumn = -1, firstRow = 0, lastRow = -1;  // candidate pixels, clipped
};

struct Point2 {
  std::int64_t x = 0, y = 0;
};

// (b - a) × (p - a): positive inside a triangle of positive area2.
std::int64_t edgeFunction(const ScreenVertex& a, const ScreenVertex& b, Point2 p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Top-left rule for triangles of positive area2 in y-down pixel coordinates:
// a top edge is horizontal and runs towards +x, a left edge runs upwards.
// Each shared edge is traversed in opposite directions by its two faces, so
// exactly one of them owns the pixel centres on it.
bool isTopLeft(const ScreenVertex& a, const ScreenVertex& b) {
  const std::int64_t dx = b.x - a.x;
  const std::int64_t dy = b.y - a.y;
  return dy < 0 || (dy == 0 && dx > 0);
}

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}
std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return -floorDiv(-a, b); }

// Pixels i whose centre 256 i + 128 lies in [low, high] (fixed point).
std::pair<std::int64_t, std::int64_t> centresWithin(std::int64_t low, std::int64_t high) {
  return {ceilDiv(low - kSubpixel / 2, kSubpixel), floorDiv(high - kSubpixel / 2, kSubpixel)};
}

Rgb scaled(Rgb color, double factor) {
  auto channel = [factor](std::uint8_t c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c * factor, 0.0, 255.0)));
  };
  return {channel(color.r), channel(color.g), channel(color.b)};
}

Rgb blend3(const Rgb& a, const Rgb& b, const Rgb& c, double wa, double wb, double wc) {
  auto channel = [&](std::uint8_t x, std::uint8_t y, std::uint8_t z) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(wa * x + wb * y + wc * z, 0.0, 255.0)));
  };
  return {channel(a.r, b.r, c.r), channel(a.g, b.g, c.g), channel(a.b, b.b, c.b)};
}

// The part [t0, t1] of the segment a + t (b - a), t in [0, 1], within
// `margin` pixels of the image (Liang–Barsky); false when no part is. Long
// edges of a mesh seen close up are walked only where they can be seen.
bool clipToImage(const Vec3& a, const Vec3& b, int width, int height, double margin, double& t0, double& t1) {
  const double start[2] = {a.x(), a.y()};
  const double delta[2] = {b.x() - a.x(), b.y() - a.y()};
  const double high[2] = {width + margin, height + margin};
  for (int axis = 0; axis < 2; ++axis) {
    if (delta[axis] == 0) {
      if (start[axis] < -margin || start[axis] > high[axis]) return false;
      continue;
    }
    double enter = (-margin - start[axis]) / delta[axis];
    double leave = (high[axis] - start[axis]) / delta[axis];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
  }
  return t0 <= t1;
}

struct Edge {
  Index a = 0, b = 0;  // a < b
  Index face0 = 0;
  Index face1 = kNoPrimitive;  // a second incident face, if any
  Index faceCount = 0;
};

// Every edge once, sorted by (a, b), with its incident faces.
std::vector<Edge> collectEdges(std::span<const Face> faces) {
  std::vector<std::tuple<Index, Index, Index>> halfEdges;
  halfEdges.reserve(3 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Index u = faces[f][static_cast<std::size_t>(k)];
      const Index w = faces[f][static_cast<std::size_t>((k + 1) % 3)];
      if (u != w) halfEdges.emplace_back(std::min(u, w), std::max(u, w), static_cast<Index>(f));
    }
  std::sort(halfEdges.begin(), halfEdges.end());
  std::vector<Edge> edges;
  for (const auto& [a, b, face] : halfEdges) {
    if (edges.empty() || edges.back().a != a || edges.back().b != b) {
      edges.push_back({a, b, face, kNoPrimitive, 1});
    } else {
      Edge& edge = edges.back();
      // The same face twice (a face like {a, b, a}) is one incidence.
      if (edge.face0 == face || edge.face1 == face) continue;
      if (edge.face1 == kNoPrimitive) edge.face1 = face;
      ++edge.faceCount;
    }
  }
  return edges;
}

void validate(const MeshData& mesh, const MeshStyle& style) {
  const std::size_t n = mesh.positions.size();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (Index v : mesh.faces[f])
      if (v >= n)
        throw std::invalid_argument("drawMesh: face " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(v) + " of " + std::to_string(n));
  auto checkLength = [](std::size_t size, std::size_t expected, const char* what) {
    if (size != 0 && size != expected)
      throw std::invalid_argument(std::string("drawMesh: ") + std::to_string(size) + " " + what +
                                  " for " + std::to_string(expected));
  };
  checkLength(mesh.vertexNormals.size(), n, "vertex normals");
  checkLength(mesh.vertexColors.size(), n, "vertex colours");
  checkLength(mesh.faceColors.size(), mesh.faces.size(), "face colours");
  if (!(style.ambient >= 0 && style.ambient <= 1))
    throw std::invalid_argument("drawMesh: ambient must lie in [0, 1]");
  if (style.boundaryWidth < 1) throw std::invalid_argument("drawMesh: boundaryWidth must be >= 1");
  if (!(style.edgeDepthBias >= 0)) throw std::invalid_argument("drawMesh: edgeDepthBias must be >= 0");
}

}  // namespace

std::vector<std::array<Index, 2>> meshBoundaryEdges(std::span<const std::array<Index, 3>> faces) {
  std::vector<std::array<Index, 2>> boundary;
  for (const Edge& edge : collectEdges(faces))
    if (edge.faceCount == 1) boundary.push_back({edge.a, edge.b});
  return boundary;
}

std::vector<Vec3> meshVertexNormals(Positions positions, std::span<const std::array<Index, 3>> faces) {
  std::vector<Vec3> normals(positions.size(), Vec3::Zero());
  for (const Face& face : faces) {
    if (face[0] >= positions.size() || face[1] >= positions.size() || face[2] >= positions.size())
      throw std::invalid_argument("meshVertexNormals: a face refers to a missing vertex");
    const Vec3 n = (positions[face[1]] - positions[face[0]]).cross(positions[face[2]] - positions[face[0]]);
    if (!n.allFinite()) continue;
    for (Index v : face) normals[v] += n;
  }
  for (Vec3& n : normals) {
    const double length = n.norm();
    n = length > 0 ? Vec3(n / length) : Vec3::Zero();
  }
  return normals;
}

MeshDrawResult drawMesh(Canvas& canvas, const Camera& camera, const MeshData& mesh, const MeshStyle& style) {
  validate(mesh, style);
  MeshDrawResult result;
  const std::vector<Edge> edges = collectEdges(mesh.faces);
  for (const Edge& edge : edges) result.boundaryEdges += edge.faceCount == 1 ? 1 : 0;
  const int width = canvas.width();
  const int height = canvas.height();
  if (width == 0 || height == 0) return result;

  // Vertices to fixed-point pixel coordinates.
  std::vector<ScreenVertex> vertices(mesh.positions.size());
  std::vector<Vec3> pixelPositions(mesh.positions.size());  // unsnapped, for the edges
  parallelFor(mesh.positions.size(), [&](std::size_t i) {
    const Vec3 p = camera.project(mesh.positions[i]);
    pixelPositions[i] = p;
    if (!p.allFinite() || p.x() < -kMaxCoordinate || p.x() > width + kMaxCoordinate ||
        p.y() < -kMaxCoordinate || p.y() > height + kMaxCoordinate)
      return;
    vertices[i] = {std::llround(p.x() * kSubpixel), std::llround(p.y() * kSubpixel), p.z(), true};
  }, {}, 4096);

  // Faces: orientation, area and the pixels to test.
  std::vector<ScreenFace> faces(mesh.faces.size());
  std::vector<std::uint8_t> skipped(mesh.faces.size(), 0);
  parallelFor(mesh.faces.size(), [&](std::size_t f) {
    Face v = mesh.faces[f];
    if (!vertices[v[0]].valid || !vertices[v[1]].valid || !vertices[v[2]].valid) {
      skipped[f] = 1;
      return;
    }
    ScreenFace& face = faces[f];
    const ScreenVertex& a = vertices[v[0]];
    std::int64_t area2 = edgeFunction(a, vertices[v[1]], {vertices[v[2]].x, vertices[v[2]].y});
    if (area2 == 0) return;  // edge-on or degenerate: covers no pixel centre
    if (area2 < 0) {
      std::swap(v[1], v[2]);
      area2 = -area2;
    }
    face.v = v;
    face.area2 = area2;
    std::int64_t minX = a.x, maxX = a.x, minY = a.y, maxY = a.y;
    for (Index k : v) {
      minX = std::min(minX, vertices[k].x);
      maxX = std::max(maxX, vertices[k].x);
      minY = std::min(minY, vertices[k].y);
      maxY = std::max(maxY, vertices[k].y);
    }
    const auto [firstColumn, lastColumn] = centresWithin(minX, maxX);
    const auto [firstRow, lastRow] = centresWithin(minY, maxY);
    face.firstColumn = static_cast<int>(std::max<std::int64_t>(firstColumn, 0));
    face.lastColumn = static_cast<int>(std::min<std::int64_t>(lastColumn, width - 1));
    face.firstRow = static_cast<int>(std::max<std::int64_t>(firstRow, 0));
    face.lastRow = static_cast<int>(std::min<std::int64_t>(lastRow, height - 1));
  }, {}, 1024);
  for (std::uint8_t s : skipped) result.facesSkipped += s;

  auto rowsOf = [&](std::size_t f, int& first, int& last) {
    const ScreenFace& face = faces[f];
    first = face.firstRow;
    last = face.lastRow;
    return face.area2 > 0 && first <= last && face.firstColumn <= face.lastColumn;
  };
  const render_detail::Bands bands = render_detail::binByBands(faces.size(), height, rowsOf);

  std::vector<std::uint64_t> keys = render_detail::keysFromDepth(canvas.depth);
  parallelFor(static_cast<std::size_t>(bands.count), [&](std::size_t band) {
    const int bandFirst = static_cast<int>(band) * render_detail::kBandRows;
    const int bandLast = std::min(bandFirst + render_detail::kBandRows, height) - 1;
    for (std::size_t k = bands.offsets[band]; k < bands.offsets[band + 1]; ++k) {
      const std::uint32_t f = bands.items[k];
      const ScreenFace& face = faces[f];
      const ScreenVertex& v0 = vertices[face.v[0]];
      const ScreenVertex& v1 = vertices[face.v[1]];
      const ScreenVertex& v2 = vertices[face.v[2]];
      // An edge function must reach 0 (top-left edges) or 1 (others) to count.
      const std::int64_t bias0 = isTopLeft(v0, v1) ? 0 : 1;
      const std::int64_t bias1 = isTopLeft(v1, v2) ? 0 : 1;
      const std::int64_t bias2 = isTopLeft(v2, v0) ? 0 : 1;
      const double inverseArea = 1.0 / static_cast<double>(face.area2);
      for (int row = std::max(face.firstRow, bandFirst); row <= std::min(face.lastRow, bandLast); ++row) {
        std::uint64_t* line = keys.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(width);
        const std::int64_t py = row * kSubpixel + kSubpixel / 2;
        for (int column = face.firstColumn; column <= face.lastColumn; ++column) {
          const Point2 p{column * kSubpixel + kSubpixel / 2, py};
          const std::int64_t e0 = edgeFunction(v0, v1, p);  // weight of v2
          const std::int64_t e1 = edgeFunction(v1, v2, p);  // weight of v0
          const std::int64_t e2 = edgeFunction(v2, v0, p);  // weight of v1
          if (e0 < bias0 || e1 < bias1 || e2 < bias2) continue;
          const double depth = (static_cast<double>(e1) * v0.depth + static_cast<double>(e2) * v1.depth +
                                static_cast<double>(e0) * v2.depth) * inverseArea;
          const std::uint64_t key = render_detail::visibilityKey(static_cast<float>(depth), f);
          line[column] = std::min(line[column], key);
        }
      }
    }
  }, {}, 1);

  // Shading.
  std::vector<Vec3> faceNormals(mesh.faces.size(), Vec3::Zero());
  parallelFor(mesh.faces.size(), [&](std::size_t f) {
    const Face& v = mesh.faces[f];
    const Vec3 n = (mesh.positions[v[1]] - mesh.positions[v[0]]).cross(mesh.positions[v[2]] - mesh.positions[v[0]]);
    const double length = n.norm();
    if (length > 0 && std::isfinite(length)) faceNormals[f] = n / length;
  }, {}, 1024);
  std::vector<Vec3> computedNormals;
  std::span<const Vec3> vertexNormals = mesh.vertexNormals;
  if (style.shading == MeshShading::smooth && vertexNormals.empty()) {
    computedNormals = meshVertexNormals(mesh.positions, mesh.faces);
    vertexNormals = computedNormals;
  }
  const bool needsWeights = style.shading == MeshShading::smooth ||
                            (mesh.faceColors.empty() && !mesh.vertexColors.empty());
  const auto rowWidth = static_cast<std::size_t>(width);
  std::vector<std::size_t> coveredPerRow(static_cast<std::size_t>(height), 0);
  parallelFor(static_cast<std::size_t>(height), [&](std::size_t rowIndex) {
    const auto row = static_cast<std::int64_t>(rowIndex);
    for (std::size_t column = 0; column < rowWidth; ++column) {
      const std::size_t pixel = rowIndex * rowWidth + column;
      const std::uint32_t f = render_detail::keyPrimitive(keys[pixel]);
      if (f == kNoPrimitive) continue;
      ++coveredPerRow[rowIndex];
      canvas.depth.depth[pixel] = render_detail::keyDepth(keys[pixel]);
      const ScreenFace& face = faces[f];
      double w0 = 1.0 / 3, w1 = 1.0 / 3, w2 = 1.0 / 3;  // barycentric weights of face.v
      if (needsWeights) {
        const Point2 p{static_cast<std::int64_t>(column) * kSubpixel + kSubpixel / 2,
                       row * kSubpixel + kSubpixel / 2};
        const double inverseArea = 1.0 / static_cast<double>(face.area2);
        w0 = static_cast<double>(edgeFunction(vertices[face.v[1]], vertices[face.v[2]], p)) * inverseArea;
        w1 = static_cast<double>(edgeFunction(vertices[face.v[2]], vertices[face.v[0]], p)) * inverseArea;
        w2 = 1 - w0 - w1;
      }
      Rgb base = style.color;
      if (!mesh.faceColors.empty()) {
        base = mesh.faceColors[f];
      } else if (!mesh.vertexColors.empty()) {
        base = blend3(mesh.vertexColors[face.v[0]], mesh.vertexColors[face.v[1]],
                      mesh.vertexColors[face.v[2]], w0, w1, w2);
      }
      Vec3 normal = faceNormals[f];
      if (style.shading == MeshShading::smooth) {
        const Vec3 interpolated =
            w0 * vertexNormals[face.v[0]] + w1 * vertexNormals[face.v[1]] + w2 * vertexNormals[face.v[2]];
        const double length = interpolated.norm();
        if (length > 1e-12 && std::isfinite(length)) normal = interpolated / length;
      }
      const double shade = style.ambient + (1 - style.ambient) * std::abs(normal.dot(camera.forward));
      canvas.color.set(static_cast<int>(column), static_cast<int>(row), scaled(base, shade));
    }
  }, {}, 8);
  for (std::size_t covered : coveredPerRow) result.pixelsCovered += covered;

  // Edges on top, in edge order (wireframe first, then the boundary over it).
  const double bias = style.edgeDepthBias / camera.scale;
  // One step per pixel the edge crosses along its major axis, sampled on
  // that pixel's centre line (steps of equal t would land on pixel borders,
  // where rounding can skip a pixel).
  auto drawEdge = [&](const Edge& edge, Rgb color, int lineWidth) {
    const Vec3& a = pixelPositions[edge.a];
    const Vec3& b = pixelPositions[edge.b];
    if (!a.allFinite() || !b.allFinite()) return;
    double t0 = 0, t1 = 1;
    if (!clipToImage(a, b, width, height, lineWidth + 1, t0, t1)) return;
    const Vec3 delta = b - a;
    const bool alongX = std::abs(delta.x()) >= std::abs(delta.y());
    const int major = alongX ? 0 : 1;
    const double from = a[major] + t0 * delta[major];
    const double to = a[major] + t1 * delta[major];
    const double low = std::min(from, to);
    const double high = std::max(from, to);
    const int lowOffset = -(lineWidth - 1) / 2;
    for (auto k = static_cast<int>(std::floor(low)); k <= static_cast<int>(std::floor(high)); ++k) {
      const double centre = std::clamp(k + 0.5, low, high);
      const double t = delta[major] == 0 ? t0 : (centre - a[major]) / delta[major];
      const Vec3 p = a + t * delta;
      const int baseColumn = alongX ? k : static_cast<int>(std::floor(p.x()));
      const int baseRow = alongX ? static_cast<int>(std::floor(p.y())) : k;
      for (int offset = lowOffset; offset < lowOffset + lineWidth; ++offset) {
        const int column = alongX ? baseColumn : baseColumn + offset;
        const int row = alongX ? baseRow + offset : baseRow;
        if (!canvas.color.contains(column, row)) continue;
        const std::size_t pixel = canvas.depth.index(column, row);
        const std::uint32_t owner = render_detail::keyPrimitive(keys[pixel]);
        const bool ownFace = owner != kNoPrimitive && (owner == edge.face0 || owner == edge.face1);
        const bool visible = ownFace || p.z() <= static_cast<double>(canvas.depth.depth[pixel]) + bias;
        if (visible) canvas.color.set(column, row, color);
      }
    }
  };
  if (style.wireframe)
    for (const Edge& edge : edges) drawEdge(edge, style.wireColor, 1);
  if (style.boundary)
    for (const Edge& edge : edges)
      if (edge.faceCount == 1) drawEdge(edge, style.boundaryColor, style.boundaryWidth);
  return result;
}

}  // namespace pcflow
