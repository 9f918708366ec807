// geometry/holes/floater_parameterization.hpp — meshless parameterization of
// a disc-like patch into the plane (Floater & Reimers 2001): the boundary on
// the unit circle, every other point a convex combination of its neighbors,
// or a least-squares conformal map with a free boundary (Lévy et al. 2002);
// with its L2 stretch (Sander et al. 2001) and flipped-triangle count.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// How each interior point's convex-combination weights λ_ij (Σ_j λ_ij = 1)
// are chosen:
//   uniform          λ_ij = 1/k over its k usable neighbors (Tutte 1963)
//   inverseDistance  λ_ij ∝ 1/|p_j − p_i|
//   shapePreserving  Floater 1997 §6: the mean over ring neighbors j of the
//                    barycentric coordinates of p_i in the triangles
//                    (p_j, p_l, p_l+1) of its geodesic polar map; linear
//                    precision: a planar patch is reproduced
//   harmonic         cotangent weights cot α_ij + cot β_ij (Eck et al. 1995,
//                    Pinkall & Polthier 1993) on the local Delaunay
//                    triangulation; negative ones replaced by the uniform
//                    spring constant 1
// The ring of shapePreserving and harmonic is the point's star in the
// Delaunay triangulation of its neighborhood projected on its tangent plane
// (PCA of the point and its neighbors).
enum class FloaterWeights { uniform, inverseDistance, shapePreserving, harmonic };
// circle: the boundary loop on the unit circle, chord-length spacing (Floater
// & Reimers 2001 §3). free: least-squares conformal map (LSCM, Lévy et al.
// 2002) of the local triangulation, two boundary points pinned: the loop's
// first point at (0, 0) and the loop point farthest from it at (d, 0), d their
// distance, so a conformal map keeps the patch's scale; `weights` is unused.
enum class FloaterBoundary { circle, free };

struct FloaterOptions {
  FloaterWeights weights = FloaterWeights::shapePreserving;
  FloaterBoundary boundary = FloaterBoundary::circle;
};

struct FloaterParameterization {
  std::vector<Eigen::Vector2d> uv;  // one per point; circle boundary: on the unit circle, centred at 0
  // The local triangulation the metrics are measured on: each point's star
  // (consecutive neighbors of its local Delaunay star, wound counterclockwise
  // about normals oriented consistently over the patch), triangles found by
  // several stars kept once, in the order first found.
  std::vector<std::array<Index, 3>> triangles;
  // Sander et al. 2001 L2 stretch over `triangles`, sqrt(Σ L2(T)² A(T) / Σ A(T))
  // with A the 3D areas, times sqrt(Σ A_uv / Σ A): 1 for an isometry up to
  // scale, larger otherwise.
  double stretch = 0;
  std::size_t flippedTriangles = 0;  // triangles whose uv orientation disagrees with the majority (or has none)
  std::size_t negativeWeights = 0;   // harmonic: weights that were negative and replaced by uniform ones
  // shapePreserving and harmonic: interior points that their star does not
  // surround (the point on the hull of its projected neighborhood: a hole's
  // rim). shapePreserving gives them inverse-distance weights (no triangle
  // of their ring contains them); harmonic uses their open fan.
  std::size_t unsurroundedPoints = 0;
};

// points: a disc-like patch; neighbors: lists over the patch (indices into
// points; may hold the point itself; each interior point needs >= 3 others);
// boundaryLoop: the patch's outer boundary in order along it (>= 3 points, no
// repeats). Interior points (all others, including the rims of holes inside
// the patch) are convex combinations of their neighbors (Floater & Reimers
// 2001, eq. 3.1); the boundary goes on the unit circle with chord-length
// spacing, its first point at (1, 0), counterclockwise. One sparse LU solve
// (Eigen SparseLU); per-point weights in parallel: the same bytes at any
// thread count. std::invalid_argument for bad input (sizes, indices,
// non-finite points, too few boundary points, an interior point with fewer
// than 3 usable neighbors or a neighborhood on a line, points the neighbor
// lists do not connect to the boundary), naming the point and what to do.
FloaterParameterization floaterParameterize(Positions points, const NeighborLists& neighbors,
                                            std::span<const Index> boundaryLoop, const FloaterOptions& options = {});

// Orders boundary-flagged points into a loop: by angle about their centroid
// in the PCA plane of all `points`, counterclockwise about the plane's
// normal, the point of smallest angle first (ties: nearer the centroid, then
// smaller index). It assumes the boundary is star-shaped about its centroid
// in that plane (true of a convex or nearly convex rim seen along the
// patch's mean normal); a boundary that winds back on itself in projection
// comes out in the wrong order. std::invalid_argument for fewer than 3
// boundary points, indices out of range or repeated, non-finite points, or
// points on a line.
std::vector<Index> orderBoundaryLoop(Positions points, std::span<const Index> boundary);

}  // namespace pcflow
