// Measurements of a triangle mesh given as plain arrays: its boundary loops,
// and the counts that say whether it is a closed, consistently oriented,
// manifold surface without self-intersections. What BallPivot's meshes and
// the meshing benchmark are checked with.
//
//   const MeshChecks checks = checkMesh(vertices, triangles);
//   const bool closedManifold = checks.boundaryEdges == 0 && checks.nonManifoldEdges == 0 &&
//                               checks.nonManifoldVertices == 0;
//
// The edges are the unordered pairs of corners of the triangles with three
// distinct corners; a triangle with a repeated corner counts in faces,
// referencedVertices, duplicateFaces and degenerateFaces only. Vertices and
// triangles are told apart by index: two vertices at one position are two
// vertices.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct BoundaryLoop {
  std::vector<Index> vertices;  // in order along the loop, each edge's start; an open chain adds its last end
  double length = 0;            // the sum of its edges' lengths
  bool closed = true;           // false: an open chain, where the orientation flips (see boundaryLoops)
};

// The boundary edges (edges of exactly one triangle), each directed the way
// its triangle traverses it, joined into loops. An edge into vertex v goes
// on with an edge out of v in the same fan, the triangles around v connected
// through their edges at v: the two fans of a bowtie give two loops. Several
// in one fan (around a non-manifold edge) are paired in the order of their
// other vertex. Every boundary edge is in exactly one loop. Where the
// orientation flips (an inconsistent edge) an edge can lack a continuation:
// that loop is an open chain, from an edge nothing leads into to one that
// leads nowhere. A closed loop starts at its smallest edge (start, then end
// index). Sorted by length, longest first, then by smallest vertex index,
// then by vertex sequence.
//
// std::invalid_argument for a corner index out of range, a corner that is
// not finite, or 2^31 - 1 triangles or more.
std::vector<BoundaryLoop> boundaryLoops(Positions vertices, std::span<const std::array<Index, 3>> triangles);

struct MeshChecks {
  std::size_t referencedVertices = 0;   // vertices that are a corner of some triangle
  std::size_t edges = 0;                // distinct unordered edges
  std::size_t faces = 0;                // all triangles
  std::size_t boundaryEdges = 0;        // edges of exactly 1 triangle
  std::size_t nonManifoldEdges = 0;     // edges of more than 2 triangles
  std::size_t inconsistentEdges = 0;    // edges of exactly 2 triangles that traverse it in the same direction
  std::size_t duplicateFaces = 0;       // triangles with the same corners (in any order) as an earlier one
  std::size_t degenerateFaces = 0;      // a repeated corner, or zero area (see below)
  std::size_t nonManifoldVertices = 0;  // vertices whose triangles form more than one fan (see boundaryLoops)
  std::size_t boundaryLoops = 0;        // boundaryLoops(...).size(), open chains included
  long long eulerCharacteristic = 0;    // referencedVertices - edges + faces
  std::size_t selfIntersections = 0;    // pairs of triangles meeting elsewhere than at their shared corners
};

struct MeshCheckOptions {
  bool selfIntersections = true;  // false: MeshChecks::selfIntersections stays 0 (the other counts are linear time)
};

// Every count of MeshChecks, in parallel; the same at any thread count.
//
// Zero area: the height over the longest edge is at most 1e-12 times that
// edge (collinear up to rounding). Degenerate triangles are left out of the
// self-intersections. A pair of the others counts when the triangles meet
// anywhere but at the corners they share: a pair sharing an edge when they
// are coplanar and fold over it, a pair sharing one corner when they meet
// elsewhere too, a duplicate always. Candidate pairs come from an AabbTree of
// the triangles' boxes; each is tested by Möller's interval test (see
// mesh_checks.cpp), distances to a plane below 1e-12 of the pair's size
// counting as zero (coplanar), and touching counting as meeting.
//
// std::invalid_argument as for boundaryLoops.
MeshChecks checkMesh(Positions vertices, std::span<const std::array<Index, 3>> triangles,
                     const MeshCheckOptions& options = {});

}  // namespace pcflow
