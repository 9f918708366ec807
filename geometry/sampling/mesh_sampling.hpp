// A triangle mesh sampled uniformly by area, with its ground truth at every
// sample: the face's normal and the distance to the nearest sharp edge,
// what the analytic cube gives (shapes.hpp), for a CAD mesh such as
// fandisk. Open3D's TriangleMesh::sample_points_uniformly and CGAL's
// Random_points_in_triangle_mesh_3 draw the same distribution.
//
//   const SampledMesh samples = sampleMesh(vertices, triangles, {.count = 100000, .seed = 1});
//
// Sharp edges (findSharpEdges): an edge of two faces whose normals differ
// by more than `sharpAngleDegrees` (0 where the mesh is flat, 90° on a
// cube's edges: 180° minus the interior dihedral angle), measured on the
// surface's folding whatever the faces' orientation (a pair of faces that
// disagree on it has one normal flipped first); an edge of three or more
// faces (non-manifold) always. Boundary edges (one face) are the border of
// an open surface rather than a crease of it: sharp only with
// `sharpBoundary`. Faces of zero area take no part: they get no samples and
// give no edges (so their neighbours' edges border on nothing there).
// Vertices at the same position count as one: readers keep a non-manifold
// or wrongly wound face on copies of its vertices, and it still shares its
// edges with its neighbours here. Edges are reported by the lowest index
// at each position.
//
// Edge distance: the Euclidean distance from the sample to the nearest
// point of any sharp edge (a segment), exact to rounding, through an
// AabbTree over the sharp edges; +infinity when the mesh has none (a plane:
// Compare's near_edges then selects no point).
//
// Determinism: sample i is drawn from Random(seed, i) alone (the face by
// inverting the area's cumulative sum, computed serially, then a point of
// it), so the output is bit-identical at any thread count, and sample i
// does not depend on `count`.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct SharpEdgeOptions {
  double sharpAngleDegrees = 30;  // in (0, 180]: sharp where the faces' normals differ by more (180: no crease)
  bool sharpBoundary = false;     // whether boundary edges (one face) count as sharp
};

struct MeshSampleOptions {
  std::size_t count = 10000;  // number of samples
  std::uint64_t seed = 0;     // sample i uses Random(seed, i)
  SharpEdgeOptions edges{};
};

// One array per quantity, all of length `count`; names follow the
// PointCloud column names (docs/attributes.md).
struct SampledMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normal;          // the face's unit normal, (b - a) × (c - a) normalised for corners (a, b, c)
  std::vector<double> edgeDistance;  // to the nearest sharp edge; +infinity without sharp edges
  std::vector<Index> triangle;       // the face sample i lies on
  std::size_t sharpEdgeCount = 0;
};

// The sharp edges of the mesh (see above), each as its two vertex indices
// (smaller first), sorted. std::invalid_argument for a corner out of range,
// a vertex that is not finite, or an angle outside (0, 180].
std::vector<std::array<Index, 2>> findSharpEdges(std::span<const Vec3> vertices,
                                                 std::span<const std::array<Index, 3>> triangles,
                                                 const SharpEdgeOptions& options = {});

// options.count samples uniformly by area, in parallel; progress receives the
// number of samples finished. std::invalid_argument as findSharpEdges, and
// for a mesh without a face of positive area.
SampledMesh sampleMesh(std::span<const Vec3> vertices, std::span<const std::array<Index, 3>> triangles,
                       const MeshSampleOptions& options, const ProgressFn& progress = {});

}  // namespace pcflow
