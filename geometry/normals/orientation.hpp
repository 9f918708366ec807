// Consistent signs for unoriented normals.
//
// orientByMst: Hoppe, DeRose, Duchamp, McDonald & Stuetzle, "Surface
// reconstruction from unorganized points" (SIGGRAPH 1992), §3.3: on the
// neighbor graph (made symmetric) with edge cost 1 - |n_i . n_j|, grow a
// minimum spanning tree from a seed and give each point the sign that agrees
// with its tree parent (n_j . n_i >= 0). The seed is the point of largest z,
// its normal turned to +z (outward for a closed surface), or a given point
// whose sign is kept. Each connected component gets its own seed, the same
// way. Prim's algorithm with ties broken by (cost, point index): the same
// result at any thread count.
//
// orientTowardViewpoint: each normal turned to face the viewpoint, the
// scanner's position (n . (v - p) >= 0).
//
// Points whose normal is zero or not finite (PCAFrame's undefined frames)
// are left as they are and counted; the tree does not pass through them.
#pragma once
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// A normal that has a direction to orient: finite and not zero.
inline bool isUsableNormal(const Vec3& n) { return n.allFinite() && n.squaredNorm() > 0; }

struct Orientation {
  std::vector<Vec3> normals;   // the input normals, some of them negated
  std::size_t flipped = 0;     // normals negated
  std::size_t components = 0;  // trees grown (orientByMst), one seed each
  std::size_t unoriented = 0;  // zero or non-finite normals, left as they were
};

// std::invalid_argument when the sizes disagree, a neighbor index is out of
// range, or the seed is not a point with a usable normal. Serial. Progress
// counts 2n items (orientByMstWork): n as the symmetric graph is built, then
// n as the trees take in the points (the points without a normal at once).
Orientation orientByMst(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                        std::optional<std::size_t> seed = {}, const ProgressFn& progress = {});
inline std::size_t orientByMstWork(std::size_t pointCount) { return 2 * pointCount; }

Orientation orientTowardViewpoint(Positions points, std::span<const Vec3> normals, const Vec3& viewpoint);

// Negates each normal, and the signed length measured along it, where it
// disagrees with its point's reference normal (both usable): how a filter
// whose normals have no sign keeps a file's outward normals outward. Returns
// the count negated. `signedLengths` may be empty. std::invalid_argument
// when the sizes disagree.
std::size_t orientLike(std::span<Vec3> normals, std::span<double> signedLengths, std::span<const Vec3> reference);

}  // namespace pcflow
