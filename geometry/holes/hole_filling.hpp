// MLS hole filling (the Floater notes, "MLS Projection - For Hole filling";
// Wang & Oliveira 2003): around each hole, the ring of points within
// ringWidth of its rim is parameterized into the unit disc (Floater &
// Reimers 2001, floater_parameterization.hpp); the hole is the empty region
// the rim encloses in uv; new samples are placed there by Poisson-disk
// sampling in the metric pulled back from the surface, so that their
// spacing matches the rim's; each is lifted to the surface by an MLS
// bi-quadratic fit over the weighted-PCA plane of its nearest existing
// points (mls_projection.hpp with no Newton steps: the notes' variant),
// from the rim inward, every lifted sample joining the points later fits
// use.
//
//   HoleFilling filled = fillHoles(points, normals, neighbors, rims, {.ringWidth = 4 * spacing});
//   // filled.points: the new points only; filled.holes[h].problem says why hole h was not filled
//
// Each hole is filled from the input points alone (holes in parallel; one
// hole's samples in a fixed order), so the result is the same at any
// thread count.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pcflow/geometry/holes/floater_parameterization.hpp"
#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct HoleFillOptions {
  // The ring parameterized around a hole: the points within this distance
  // of its rim. > 0; 4 spacings is ample (the MLS fits reach about 3).
  double ringWidth = 0;
  // The new points' spacing s: the side of the square each covers (as
  // estimateSpacing measures it). 0: each ring's own, so that a hole is
  // filled at the density around it. >= 0.
  double spacing = 0;
  // The MLS fit of each new point: its `mlsNeighbors` nearest existing
  // points, Gaussian weights of width the farthest one's distance (mls_
  // projection.hpp, radius 0). >= 10 (a quadric has 6 coefficients).
  std::size_t mlsNeighbors = 24;
  // Poisson-disk sampling's attempts per active sample (Bridson 2007). >= 1.
  int attempts = 30;
  std::uint64_t seed = 0;
};

// What happened to one hole.
struct FilledHole {
  std::size_t rimPoints = 0;
  std::size_t ringPoints = 0;   // the patch parameterized: ring and rim
  double diameter = 0;          // the rim's (the largest distance between two of its points)
  double spacing = 0;           // the new points' (HoleFillOptions::spacing)
  std::size_t added = 0;        // new points
  // the largest weighted RMS residual of a new point's MLS fit: how far its
  // neighbors lie from the bi-quadratic it was lifted to
  double maxResidual = 0;
  double stretch = 0;           // the ring's parameterization: L2 stretch (1: isometric up to scale)
  std::size_t flippedTriangles = 0;
  std::string problem;          // why it was not filled ("" when it was)
};

// The problem of a hole with no room for a new point: the rim of a gap of
// the sampling, about 2 spacings wide, not a hole to fill.
inline constexpr std::string_view kNothingToFill =
    "nothing to fill: its rim encloses no room for a point (a gap of the sampling)";

struct HoleFilling {
  std::vector<Vec3> points;    // the new points, hole by hole, each hole's from its rim inward
  std::vector<Vec3> normals;   // unit, oriented like their neighbors' normals
  std::vector<int> hole;       // each new point's index into `holes`
  std::vector<double> residual;  // each new point's MLS fit residual (see FilledHole::maxResidual)
  std::vector<FilledHole> holes;  // one per rim given
};

// Fills each hole given by its rim (indices into points; the rims of
// HoleDetection's groups). A hole that cannot be filled keeps its problem
// text and adds nothing; the others are filled: too few rim points (< 6), a
// ring that is not a disc (its outer edge in several pieces: a handle, a
// tunnel, or another border in reach), a ring reaching a point of `stop`
// (nonzero: a border's points; empty: none), a hole that is not enclosed in
// uv (its empty region joins the ring's outside), a ring narrower than 3
// of its spacings. A rim that encloses no room for a point (a void of a
// random sampling) adds none, its problem kNothingToFill.
// normals: unit or zero, oriented; the new normals follow them.
// std::invalid_argument for sizes that do not fit, an index out of range,
// a non-finite point, or options out of range.
HoleFilling fillHoles(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                      std::span<const std::vector<Index>> rims, const HoleFillOptions& options,
                      std::span<const std::uint8_t> stop = {}, const ProgressFn& progress = {});

}  // namespace pcflow
