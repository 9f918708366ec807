// The ball-pivoting algorithm (Bernardini, Mittleman, Rushmeier, Silva,
// Taubin, "The ball-pivoting algorithm for surface reconstruction", TVCG
// 1999): a ball of radius ρ that touches three points and holds no other
// makes a triangle (a seed); the ball then pivots around each edge of the
// front until it touches a fourth point, which makes the next triangle.
// Where no ball pivots, the edge stays a boundary: holes are kept, not filled.
// One exception, at the end: a boundary loop of three edges is a triangle
// the balls just missed (nearly cocircular points, whose circumradius is
// just above one radius while a neighbor sits inside the next ball), and it
// is closed when the triangle agrees with the normals and keeps the mesh
// manifold (BallPivotMesh::closedLoops counts them).
//
//   BallPivotMesh mesh = ballPivot(points, normals, {.radii = {0.01, 0.02}});
//
// Each radius in turn: the boundary edges left by the smaller balls pivot
// again with the larger one, then unused points seed new regions (§4.1 of
// the paper). Orientation: every triangle is wound so that its normal agrees
// with its vertices' normals, and the ball sits on that side; two triangles
// sharing an edge traverse it in opposite directions.
//
// The result is edge-manifold: no edge in more than two triangles, no
// duplicate triangle, consistent orientation, and a new triangle never
// touches a vertex whose fan is already closed. The front is processed
// sequentially in a fixed order (seeds in the k-d tree's leaf order, a FIFO front), so the
// mesh is the same at any thread count; the neighbor searches, which are
// most of the work, run in parallel beforehand.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct BallPivotOptions {
  std::vector<double> radii;  // ρ, increasing, positive and finite
};

struct BallPivotMesh {
  std::vector<std::array<Index, 3>> triangles;  // in the order they were made
  std::vector<std::size_t> trianglesPerRadius;  // how many each radius made
  std::size_t seeds = 0;                        // regions started from a seed triangle
  std::size_t usedPoints = 0;                   // points that are a corner of some triangle
  std::size_t closedLoops = 0;                  // three-edge boundary loops closed at the end
};

// `normals`: one per point, oriented (the side the surface faces); a zero or
// non-finite normal makes its point unusable. std::invalid_argument for
// sizes that disagree, radii that are empty, not increasing or not
// positive, or a non-finite point. Progress counts points: n per radius for
// the neighbor search, then each point as it becomes a corner, the rest at
// the end (radii.size() * n + n in all: ballPivotWork).
BallPivotMesh ballPivot(Positions points, std::span<const Vec3> normals, const BallPivotOptions& options,
                        const ProgressFn& progress = {});
inline std::size_t ballPivotWork(std::size_t pointCount, const BallPivotOptions& options) {
  return (options.radii.size() + 1) * pointCount;
}

}  // namespace pcflow
