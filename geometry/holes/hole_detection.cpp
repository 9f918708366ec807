#include "pcflow/geometry/holes/hole_detection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/curvature/implicit_curvature.hpp"
#include "pcflow/geometry/meshing/mesh_checks.hpp"
#include "pcflow/geometry/neighborhoods/linked_groups.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

void checkOptions(const HoleDetectionOptions& options) {
  if (!(options.angleThreshold > 0 && options.angleThreshold < kTwoPi))
    throw std::invalid_argument("hole detection: the angle threshold must be in (0, 2π) radians, got " +
                                std::to_string(options.angleThreshold));
  if (!(options.maxHoleDiameter > 0))
    throw std::invalid_argument("hole detection: the largest hole diameter must be positive, got " +
                                std::to_string(options.maxHoleDiameter));
  if (!(options.weakAngleThreshold >= 0 && options.weakAngleThreshold <= options.angleThreshold))
    throw std::invalid_argument("hole detection: the weak angle threshold must be in [0, the angle threshold], got " +
                                std::to_string(options.weakAngleThreshold));
  if (options.minPoints < 1) throw std::invalid_argument("hole detection: a group needs at least 1 point");
}

double largestGapAbout(Positions points, const Vec3& normal, Index i, std::span<const Index> neighbors,
                       std::vector<double>& angles) {
  if (!(normal.allFinite() && normal.squaredNorm() > 0)) return kTwoPi;
  const auto [t1, t2] = tangentBasis(normal.normalized());
  angles.clear();
  for (const Index j : neighbors) {
    const Vec3 d = points[j] - points[i];
    const double x = d.dot(t1), y = d.dot(t2);
    if (j == i || (x == 0 && y == 0)) continue;
    angles.push_back(std::atan2(y, x));
  }
  if (angles.size() < 2) return kTwoPi;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + kTwoPi - angles.back();
  for (std::size_t a = 1; a < angles.size(); ++a) gap = std::max(gap, angles[a] - angles[a - 1]);
  return gap;
}

// Groups in the output order (holes, then borders; each by decreasing
// diameter, then smallest rim index), every point's id and flag set.
HoleDetection finish(std::size_t n, std::vector<DetectedHole> groups, std::vector<double> gaps,
                     const HoleDetectionOptions& options) {
  std::erase_if(groups, [&](const DetectedHole& g) { return g.rim.size() < options.minPoints; });
  for (DetectedHole& g : groups) g.border = g.diameter > options.maxHoleDiameter;
  std::sort(groups.begin(), groups.end(), [](const DetectedHole& a, const DetectedHole& b) {
    if (a.border != b.border) return !a.border;
    if (a.diameter != b.diameter) return a.diameter > b.diameter;
    return *std::min_element(a.rim.begin(), a.rim.end()) < *std::min_element(b.rim.begin(), b.rim.end());
  });
  HoleDetection found;
  found.largestGap = std::move(gaps);
  found.boundary.assign(n, 0);
  found.holeId.assign(n, -1);
  for (std::size_t h = 0; h < groups.size(); ++h)
    for (const Index i : groups[h].rim) {
      found.boundary[i] = 1;
      found.holeId[i] = int(h);
    }
  found.holes = std::move(groups);
  return found;
}

}  // namespace

double rimDiameter(Positions points, std::span<const Index> rim) {
  double largest = 0;
  if (rim.size() <= kExactDiameterPoints) {
    for (std::size_t a = 0; a < rim.size(); ++a)
      for (std::size_t b = a + 1; b < rim.size(); ++b)
        largest = std::max(largest, (points[rim[a]] - points[rim[b]]).squaredNorm());
    return std::sqrt(largest);
  }
  // double sweeps: the point farthest from a point, then the one farthest from that
  Index from = rim[0];
  for (int sweep = 0; sweep < 4; ++sweep) {
    Index farthest = from;
    double best = -1;
    for (const Index i : rim)
      if (const double d = (points[i] - points[from]).squaredNorm(); d > best) {
        best = d;
        farthest = i;
      }
    largest = std::max(largest, best);
    from = farthest;
  }
  return std::sqrt(largest);
}

std::size_t HoleDetection::holeCount() const {
  return std::size_t(std::count_if(holes.begin(), holes.end(), [](const DetectedHole& h) { return !h.border; }));
}

std::vector<double> largestAngularGaps(Positions points, std::span<const Vec3> normals,
                                       const NeighborLists& neighbors, const ProgressFn& progress) {
  checkNeighborLists("hole detection", neighbors, points.size());
  if (normals.size() != points.size())
    throw std::invalid_argument("hole detection: " + std::to_string(normals.size()) + " normals for " +
                                std::to_string(points.size()) + " points");
  std::vector<double> gaps(points.size());
  parallelFor(points.size(), [&](std::size_t i) {
    thread_local std::vector<double> angles;
    gaps[i] = largestGapAbout(points, normals[i], Index(i), neighbors.of(i), angles);
  }, progress);
  return gaps;
}

HoleDetection detectHoles(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                          const HoleDetectionOptions& options, const ProgressFn& progress) {
  checkOptions(options);
  checkFinitePoints("hole detection", points, 1);
  std::vector<double> gaps = largestAngularGaps(points, normals, neighbors, progress);
  const std::size_t n = points.size();
  // boundary points linked through the (symmetrised) lists
  LinkedGroups linked(n);
  const double weak = options.weakAngleThreshold > 0 ? options.weakAngleThreshold : options.angleThreshold;
  auto candidate = [&](Index i) { return gaps[i] > weak; };
  for (Index i = 0; i < n; ++i) {
    if (!candidate(i)) continue;
    for (const Index j : neighbors.of(i)) {
      if (j == i || !candidate(j)) continue;
      linked.link(i, j);
    }
  }
  // a group of candidates is kept when one of them passes the strong threshold
  std::vector<char> strong(n, 0);
  for (Index i = 0; i < n; ++i)
    if (gaps[i] > options.angleThreshold) strong[linked.root(i)] = 1;
  std::vector<int> groupOf(n, -1);
  std::vector<DetectedHole> groups;
  for (Index i = 0; i < n; ++i) {
    if (!candidate(i) || !strong[linked.root(i)]) continue;
    const Index root = linked.root(i);
    if (groupOf[root] < 0) {
      groupOf[root] = int(groups.size());
      groups.emplace_back();
    }
    groups[std::size_t(groupOf[root])].rim.push_back(i);
  }
  parallelFor(groups.size(), [&](std::size_t g) { groups[g].diameter = rimDiameter(points, groups[g].rim); }, {}, 1);
  return finish(n, std::move(groups), std::move(gaps), options);
}

HoleDetection detectMeshHoles(Positions vertices, std::span<const std::array<Index, 3>> triangles,
                              const HoleDetectionOptions& options) {
  checkOptions(options);
  std::vector<double> gaps(vertices.size(), 0.0);
  std::vector<DetectedHole> groups;
  for (BoundaryLoop& loop : boundaryLoops(vertices, triangles)) {
    DetectedHole group;
    group.rim = std::move(loop.vertices);
    group.diameter = rimDiameter(vertices, group.rim);
    for (const Index v : group.rim) gaps[v] = std::numbers::pi;
    groups.push_back(std::move(group));
  }
  return finish(vertices.size(), std::move(groups), std::move(gaps), options);
}

}  // namespace pcflow
