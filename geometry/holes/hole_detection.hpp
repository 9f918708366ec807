// Holes of a point cloud or a mesh: the boundary points, found by the
// largest angular gap between their neighbors in the tangent plane, joined
// into groups, one per hole; a group wider than maxHoleDiameter is an outer
// border (a height field's rim, a scan's edge), not a hole.
//
//   HoleDetection found = detectHoles(points, normals, knnAll(points, {.k = 16}),
//                                     {.maxHoleDiameter = 20 * spacing});
//   for (const DetectedHole& hole : found.holes) if (!hole.border) fill(hole.rim);
//
// The angle criterion (Linsen & Prautzsch 2001; Bendels, Schnabel & Klein
// 2006): a point inside the surface has neighbors all around it, one on a
// boundary sees an empty sector of about 180° on the side away from the
// surface. A group is the rim of one hole: boundary points linked where one
// is in the other's neighbor list.
#pragma once
#include <array>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct HoleDetectionOptions {
  // A point is on a boundary when the largest angle between consecutive
  // neighbors about it, in its tangent plane, exceeds this (radians), or
  // exceeds weakAngleThreshold and is linked to such a point (hysteresis,
  // as Canny's edges: a rim stays whole where the hole bends it). On a
  // straight border the gap is 180°; on the rim of a round hole of radius R
  // seen by neighbors within rho, 2 acos(rho / 2R): 116° for R = 3 spacings
  // and 32 neighbors (rho = 3.2 spacings). A uniform random sampling has
  // empty patches of its own. Measured on 50,000 random points of a sphere
  // with five holes of radius 3, 6 or 10 spacings and 32 neighbors, these
  // defaults find the five, the smallest rim of 12 points, and 13 or 14
  // other groups of at most 4 points (voids of the sampling, which
  // minPoints drops); 115° alone leaves groups of 3 but flagged only 8
  // points of the rim of radius 3 of docs/examples/data/torus-holes.xyz, too
  // few to enclose it, 130° (hysteresis to 105°) none, and 16 neighbors
  // flag 7% of the points.
  // In (0, 2π).
  double angleThreshold = 115 * std::numbers::pi / 180;
  // In (0, angleThreshold]; 0: angleThreshold (no hysteresis).
  double weakAngleThreshold = 110 * std::numbers::pi / 180;
  // Groups whose diameter (the largest distance between two of their points)
  // is larger are borders, not holes. > 0; infinity: every group is a hole.
  double maxHoleDiameter = std::numeric_limits<double>::infinity();
  // Groups of fewer boundary points are dropped (their points' `boundary`
  // cleared): a few points flagged where the sampling thins are not a hole
  // (a hole of radius 3 spacings has about 19 on its rim). >= 1.
  std::size_t minPoints = 6;
};

struct DetectedHole {
  std::vector<Index> rim;  // its boundary points, by increasing index (a mesh's: in order along the loop)
  double diameter = 0;     // the largest distance between two of them (rimDiameter)
  bool border = false;     // diameter > maxHoleDiameter: an outer border, not a hole
};

struct HoleDetection {
  std::vector<double> largestGap;     // per point (radians); 2π for a point with no usable neighbor
  std::vector<std::uint8_t> boundary; // per point: 1 on a kept group
  std::vector<int> holeId;            // per point: its group's index in `holes`, -1 for none
  // The groups: holes first, by decreasing diameter, then borders, by
  // decreasing diameter; ties by smallest rim index.
  std::vector<DetectedHole> holes;
  std::size_t holeCount() const;      // the groups that are not borders
};

// The largest distance between two points of `rim` (indices into points):
// exact up to kExactDiameterPoints points (O(m^2)); beyond, four double
// sweeps (the point farthest from a point, then the one farthest from
// that, ...: exact for a convex rim, at least half the diameter always),
// so that a rim of 10^5 points (a scan's border) costs O(m).
inline constexpr std::size_t kExactDiameterPoints = 4096;
double rimDiameter(Positions points, std::span<const Index> rim);

// The largest angular gap about every point: its neighbors other than
// itself (and its exact duplicates) projected on the plane orthogonal to
// its normal, the largest angle between consecutive ones (2π with fewer
// than 2, or where the normal is zero or not finite). Parallel, the same at
// any thread count.
std::vector<double> largestAngularGaps(Positions points, std::span<const Vec3> normals,
                                       const NeighborLists& neighbors, const ProgressFn& progress = {});

// Boundary points (gap > angleThreshold, or > weakAngleThreshold and
// linked to such a point) joined into groups through the neighbor lists (i
// and j linked when either lists the other). The diameter of a group of m
// points takes O(m^2).
// std::invalid_argument for normals or lists that do not fit the cloud, or
// options out of range.
HoleDetection detectHoles(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                          const HoleDetectionOptions& options = {}, const ProgressFn& progress = {});

// A mesh's holes: its boundary loops (boundaryLoops, geometry/meshing/
// mesh_checks.hpp), each rim in order along its loop; largestGap is 0 for
// every vertex but the loops' (π). angleThreshold is not used; minPoints
// and maxHoleDiameter are.
HoleDetection detectMeshHoles(Positions vertices, std::span<const std::array<Index, 3>> triangles,
                              const HoleDetectionOptions& options = {});

}  // namespace pcflow
