// The mean point spacing s of a cloud, the unit of `N spacing` lengths
// (DESIGN.md, "Nodes").
#pragma once
#include <cmath>
#include <cstddef>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct SpacingOptions {
  int k = 6;                       // r_k: distance to the k-th neighbor (DESIGN.md: k = 6)
  std::size_t maxSamples = 20000;  // query points at most, taken with a fixed stride
  // > 0: a cloud of n > maxPoints points is first thinned to every
  // ceil(n / maxPoints)-th point, and the thinned cloud's s is scaled by
  // sqrt(kept / n) (s goes as 1/sqrt(density)). An estimate for display
  // (Render's splat size), not for lengths that must match across runs of
  // different sizes.
  std::size_t maxPoints = 0;
};

// s is the side of the square each point covers on the surface, s = sqrt(area/n).
// A disk of radius r_k around a point holds about k other points, so
// pi r_k^2 ~ k s^2 and s_i = r_k(i) sqrt(pi/k); s is the median of s_i.
//
// Duplicates: r_k is taken over the cloud's distinct positions, since a
// position covers the same area however many points sit on it. Duplicated
// points therefore leave s unchanged (counting them, 20% duplicates would
// raise the density by 1.2 and lower s by 8.7%). Non-finite points are
// ignored. Outliers: far ones move the median only by their share of the
// samples (5% of outliers: about +1.3%).
//
// Cost: a sort and a tree over the distinct positions (every one of them, so
// each r_k is exact), then at most maxSamples queries, at positions
// 0, stride, 2 stride, ... of the lexicographically sorted distinct
// positions (an even spread along x). Deterministic.
//
// What to expect: on a square grid of step h, r_6 = sqrt(2) h (4 neighbors at
// h, 4 at sqrt(2) h), so s = sqrt(pi/3) h = 1.0233 h. For independent uniform
// samples of density 1/s^2, pi r_6^2 / s^2 is Gamma(6, 1) distributed, whose
// median is 5.670, so s comes out as sqrt(5.670/6) = 0.972 of sqrt(area/n).
//
// std::invalid_argument when k < 1 or maxSamples == 0, when the cloud has
// fewer than k + 1 points, or fewer than k + 1 distinct finite positions
// (all points identical, say).
double estimateSpacing(Positions points, const SpacingOptions& options = {});

// The radius whose disk holds about `neighbors` points of a surface of
// spacing s: pi r^2 = neighbors s^2 (the definition above), so 2 spacings
// hold 4 pi = 12.6. RadiusGraph's `radius: auto`.
inline double radiusForNeighbors(double spacing, double neighbors) {
  return spacing * std::sqrt(neighbors / 3.14159265358979323846);
}

}  // namespace pcflow
