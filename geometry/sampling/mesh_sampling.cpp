#include "pcflow/geometry/sampling/mesh_sampling.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>

#include "pcflow/geometry/meshing/segment_distance.hpp"
#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/random.hpp"

namespace pcflow {
namespace {

// Each face's unit normal and area; a face of zero area has area 0 and a
// zero normal.
struct FaceGeometry {
  std::vector<Vec3> normal;
  std::vector<double> area;
};

FaceGeometry checkedFaceGeometry(std::span<const Vec3> vertices, std::span<const std::array<Index, 3>> triangles) {
  for (std::size_t v = 0; v < vertices.size(); ++v)
    if (!vertices[v].allFinite())
      throw std::invalid_argument("mesh sampling: vertex " + std::to_string(v) + " is not finite");
  FaceGeometry faces;
  faces.normal.resize(triangles.size(), Vec3::Zero());
  faces.area.resize(triangles.size(), 0.0);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (const Index corner : triangles[t])
      if (corner >= vertices.size())
        throw std::invalid_argument("mesh sampling: triangle " + std::to_string(t) + " has corner " +
                                    std::to_string(corner) + ", but the mesh has " + std::to_string(vertices.size()) +
                                    " vertices");
    const Vec3& a = vertices[triangles[t][0]];
    const Vec3 cross = (vertices[triangles[t][1]] - a).cross(vertices[triangles[t][2]] - a);
    const double twiceArea = cross.norm();
    if (twiceArea > 0 && std::isfinite(twiceArea)) {
      faces.normal[t] = cross / twiceArea;
      faces.area[t] = 0.5 * twiceArea;
    }
  }
  return faces;
}

// Each vertex's stand-in: the lowest index at the same position. Readers
// (ReadMesh, OpenMesh) keep a face that would make the mesh non-manifold, or
// that is wound against its neighbour, on copies of its vertices: the edges
// are found on the stand-ins, so such a face still meets its neighbours.
std::vector<Index> weldedVertices(std::span<const Vec3> vertices) {
  std::vector<Index> order(vertices.size());
  for (std::size_t v = 0; v < order.size(); ++v) order[v] = static_cast<Index>(v);
  auto key = [&](Index v) { return std::tie(vertices[v].x(), vertices[v].y(), vertices[v].z()); };
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return std::tuple(key(a), a) < std::tuple(key(b), b); });
  std::vector<Index> standIn(vertices.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    standIn[order[i]] = i > 0 && key(order[i]) == key(order[i - 1]) ? standIn[order[i - 1]] : order[i];
  return standIn;
}

std::vector<std::array<Index, 2>> sharpEdgesOf(std::span<const Vec3> vertices,
                                                std::span<const std::array<Index, 3>> triangles,
                                                const FaceGeometry& faces, const SharpEdgeOptions& options) {
  if (!(options.sharpAngleDegrees > 0 && options.sharpAngleDegrees <= 180))
    throw std::invalid_argument("mesh sampling: the sharp-edge angle must be in (0, 180] degrees, not " +
                                std::to_string(options.sharpAngleDegrees));
  // Every face's three edges as (low, high, face, forward), sorted: the faces
  // of one edge are then adjacent. `forward` is whether the face runs low -> high.
  struct FaceEdge {
    Index low, high, face;
    bool forward;
  };
  const std::vector<Index> standIn = weldedVertices(vertices);
  std::vector<FaceEdge> edges;
  edges.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (!(faces.area[t] > 0)) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const Index from = standIn[triangles[t][k]], to = standIn[triangles[t][(k + 1) % 3]];
      edges.push_back({std::min(from, to), std::max(from, to), static_cast<Index>(t), from < to});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const FaceEdge& x, const FaceEdge& y) {
    return std::tie(x.low, x.high, x.face) < std::tie(y.low, y.high, y.face);
  });
  const double threshold = options.sharpAngleDegrees * std::numbers::pi / 180;
  std::vector<std::array<Index, 2>> sharp;
  for (std::size_t begin = 0, end = 0; begin < edges.size(); begin = end) {
    end = begin + 1;
    while (end < edges.size() && edges[end].low == edges[begin].low && edges[end].high == edges[begin].high) ++end;
    bool isSharp = false;
    if (end - begin == 1) {
      isSharp = options.sharpBoundary;
    } else if (end - begin == 2) {
      // Consistently oriented neighbours run the edge in opposite directions;
      // otherwise one normal is flipped, so the angle is the surface's fold.
      const Vec3& first = faces.normal[edges[begin].face];
      const Vec3 second = (edges[begin].forward != edges[begin + 1].forward ? 1.0 : -1.0) * faces.normal[edges[begin + 1].face];
      isSharp = std::atan2(first.cross(second).norm(), first.dot(second)) > threshold;
    } else {
      isSharp = true;  // non-manifold: three or more faces meet
    }
    if (isSharp) sharp.push_back({edges[begin].low, edges[begin].high});
  }
  return sharp;
}

}  // namespace

std::vector<std::array<Index, 2>> findSharpEdges(std::span<const Vec3> vertices,
                                                 std::span<const std::array<Index, 3>> triangles,
                                                 const SharpEdgeOptions& options) {
  return sharpEdgesOf(vertices, triangles, checkedFaceGeometry(vertices, triangles), options);
}

SampledMesh sampleMesh(std::span<const Vec3> vertices, std::span<const std::array<Index, 3>> triangles,
                       const MeshSampleOptions& options, const ProgressFn& progress) {
  const FaceGeometry faces = checkedFaceGeometry(vertices, triangles);
  // The face of sample i is the first whose cumulative area exceeds u A
  // (u uniform in [0, 1), A the total): probability area / A, and a face of
  // zero area, whose cumulative sum equals its predecessor's, is never chosen.
  std::vector<double> cumulativeArea(triangles.size());
  double total = 0;
  std::size_t lastWithArea = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    total += faces.area[t];
    cumulativeArea[t] = total;
    if (faces.area[t] > 0) lastWithArea = t;
  }
  if (!(total > 0 && std::isfinite(total)))
    throw std::invalid_argument("mesh sampling: the mesh has no face of positive area (" +
                                std::to_string(triangles.size()) + " triangles)");

  std::vector<std::array<Index, 2>> sharp = sharpEdgesOf(vertices, triangles, faces, options.edges);
  SampledMesh result;
  result.sharpEdgeCount = sharp.size();
  const SegmentSetDistance edges(std::vector<Vec3>(vertices.begin(), vertices.end()), std::move(sharp));
  const std::size_t count = options.count;
  result.positions.resize(count);
  result.normal.resize(count);
  result.edgeDistance.resize(count);
  result.triangle.resize(count);
  parallelFor(
      count,
      [&](std::size_t i) {
        Random rng(options.seed, i);
        const double target = rng.uniform() * total;
        // u A rounds to A at worst: the last face with area then.
        const auto face = std::min<std::size_t>(
            static_cast<std::size_t>(std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), target) -
                                     cumulativeArea.begin()),
            lastWithArea);
        // Osada, Funkhouser, Chazelle & Dobkin 2002 ("Shape distributions",
        // §4.2): p = (1 - √r1) a + √r1 (1 - r2) b + √r1 r2 c is uniform on the
        // triangle for r1, r2 uniform in [0, 1].
        const double root = std::sqrt(rng.uniform()), r2 = rng.uniform();
        const auto& corners = triangles[face];
        const Vec3 position = (1 - root) * vertices[corners[0]] + root * (1 - r2) * vertices[corners[1]] +
                              root * r2 * vertices[corners[2]];
        result.positions[i] = position;
        result.normal[i] = faces.normal[face];
        result.edgeDistance[i] = edges.distance(position);
        result.triangle[i] = static_cast<Index>(face);
      },
      progress);
  return result;
}

}  // namespace pcflow
