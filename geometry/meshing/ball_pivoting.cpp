#include "pcflow/geometry/meshing/ball_pivoting.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/meshing/mesh_checks.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {

namespace {

constexpr double kTwoPi = 6.283185307179586;
// A point closer than (1 - kEmptySlack) ρ to a ball's centre is inside it;
// the three points the ball touches sit at ρ up to rounding.
constexpr double kEmptySlack = 1e-9;
// Pivot angles within this of 0 (radians) are 0: rounding, not a turn.
constexpr double kCocircular = 1e-9;

// The centre of the ball of radius rho through a, b, c on the side of the
// triangle's normal (b - a) x (c - a); none when the circumradius exceeds rho.
std::optional<Vec3> ballCentre(const Vec3& a, const Vec3& b, const Vec3& c, double rho) {
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 normal = ab.cross(ac);
  const double twiceAreaSq = normal.squaredNorm();
  if (!(twiceAreaSq > 0)) return std::nullopt;
  // circumcentre: a + (|ac|^2 (n x ab) + |ab|^2 (ac x n)) / (2 |n|^2)
  const Vec3 toCentre = (ac.squaredNorm() * normal.cross(ab) + ab.squaredNorm() * ac.cross(normal)) / (2 * twiceAreaSq);
  const double heightSq = rho * rho - toCentre.squaredNorm();
  if (!(heightSq >= 0)) return std::nullopt;
  return a + toCentre + std::sqrt(heightSq / twiceAreaSq) * normal;
}

// An edge of the mesh, stored at its smaller vertex: how many triangles use
// it (0 to 2), and whether the first traverses it from the smaller vertex.
struct EdgeEntry {
  Index other;
  std::uint8_t faces;
  bool fromSmaller;
};

// A front edge: a -> b as its triangle (a, b, opposite) traverses it, and the
// centre of that triangle's ball.
struct FrontEdge {
  Index a, b, opposite;
  Vec3 centre;
};

class Pivoter {
 public:
  Pivoter(Positions points, std::span<const Vec3> normals, const ProgressFn& progress)
      : points_(points), normals_(normals), edges_(points.size()), boundaryEdges_(points.size(), 0),
        used_(points.size(), 0), progress_(progress) {}

  void run(double rho, const NeighborLists& balls, BallPivotMesh& mesh) {
    rho_ = rho;
    balls_ = &balls;
    const std::size_t before = triangles_.size();
    // the boundary a smaller ball left pivots again with this one
    if (before > 0) requeueBoundary();
    expand();
    for (std::size_t p = 0; p < points_.size(); ++p) {
      if (used_[p] || !usable(p)) continue;
      if (seed(static_cast<Index>(p))) {
        ++mesh.seeds;
        expand();
      }
    }
    mesh.trianglesPerRadius.push_back(triangles_.size() - before);
  }

  // A boundary loop of three edges is a triangle the balls missed (its
  // circumradius just above one radius, a neighbor inside the next ball):
  // it is closed where the triangle agrees with the normals and keeps the
  // mesh manifold. Returns how many were closed.
  std::size_t closeTriangularLoops(BallPivotMesh& mesh) {
    std::size_t closed = 0;
    for (const BoundaryLoop& loop : boundaryLoops(points_, triangles_)) {
      if (!loop.closed || loop.vertices.size() != 3) continue;
      // the loop runs the way its triangles traverse the edges: the missing one runs against it
      const Index a = loop.vertices[0], b = loop.vertices[2], c = loop.vertices[1];
      if (!agreesWithNormals(a, b, c) || !canAdd(a, b, c)) continue;
      addTriangle(a, b, c, Vec3::Zero());  // no ball pivots from it: the front is dropped below
      ++closed;
    }
    front_.clear();
    if (!mesh.trianglesPerRadius.empty()) mesh.trianglesPerRadius.back() += closed;
    return closed;
  }

  // Points that can still take a triangle: unused, or on the boundary.
  std::vector<std::uint8_t> activePoints() const {
    std::vector<std::uint8_t> active(points_.size());
    for (std::size_t p = 0; p < points_.size(); ++p) active[p] = !used_[p] || boundaryEdges_[p] > 0;
    return active;
  }

  std::vector<std::array<Index, 3>> takeTriangles() { return std::move(triangles_); }
  std::size_t usedPoints() const { return usedCount_; }

 private:
  bool usable(std::size_t p) const { return isUsableNormal(normals_[p]); }

  EdgeEntry* findEdge(Index u, Index v) {
    const Index low = std::min(u, v), high = std::max(u, v);
    for (EdgeEntry& entry : edges_[low])
      if (entry.other == high) return &entry;
    return nullptr;
  }
  std::uint8_t faceCount(Index u, Index v) {
    const EdgeEntry* entry = findEdge(u, v);
    return entry ? entry->faces : 0;
  }

  // Whether directed edge u -> v may join a new triangle: unused, or used
  // once in the opposite direction.
  bool edgeAccepts(Index u, Index v) {
    const EdgeEntry* entry = findEdge(u, v);
    if (!entry || entry->faces == 0) return true;
    if (entry->faces >= 2) return false;
    const bool firstFromU = (u < v) == entry->fromSmaller;
    return !firstFromU;
  }
  // A vertex takes a new triangle unless its fan is closed (used, no boundary edge).
  bool vertexAccepts(Index v) const { return !used_[v] || boundaryEdges_[v] > 0; }

  bool canAdd(Index a, Index b, Index c) {
    return vertexAccepts(a) && vertexAccepts(b) && vertexAccepts(c) && edgeAccepts(a, b) && edgeAccepts(b, c) &&
           edgeAccepts(c, a);
  }

  void addEdgeUse(Index u, Index v) {
    EdgeEntry* entry = findEdge(u, v);
    if (!entry) {
      edges_[std::min(u, v)].push_back({std::max(u, v), 0, u < v});
      entry = &edges_[std::min(u, v)].back();
    }
    ++entry->faces;
    const int change = entry->faces == 1 ? 1 : -1;  // a boundary edge appears, or closes
    boundaryEdges_[u] = static_cast<std::uint32_t>(static_cast<int>(boundaryEdges_[u]) + change);
    boundaryEdges_[v] = static_cast<std::uint32_t>(static_cast<int>(boundaryEdges_[v]) + change);
  }

  void addTriangle(Index a, Index b, Index c, const Vec3& centre) {
    triangles_.push_back({a, b, c});
    addEdgeUse(a, b);
    addEdgeUse(b, c);
    addEdgeUse(c, a);
    for (Index v : {a, b, c})
      if (!used_[v]) {
        used_[v] = 1;
        ++usedCount_;
        if (progress_) progress_(1);
      }
    for (const auto& [u, v, w] : {std::array{a, b, c}, std::array{b, c, a}, std::array{c, a, b}})
      if (faceCount(u, v) == 1) front_.push_back({u, v, w, centre});
  }

  // No point strictly inside the ball at `centre`; every such point lies
  // within 2 rho of `near`, one of the points the ball touches.
  bool ballIsEmpty(const Vec3& centre, Index near, Index a, Index b, Index c) const {
    const double inside = rho_ * rho_ * (1 - kEmptySlack);
    for (Index q : balls_->of(near)) {
      if (q == a || q == b || q == c) continue;
      if ((points_[q] - centre).squaredNorm() < inside) return false;
    }
    return true;
  }

  // The face normal must agree with its corners' normals.
  bool agreesWithNormals(Index a, Index b, Index c) const {
    const Vec3 normal = (points_[b] - points_[a]).cross(points_[c] - points_[a]);
    return normal.dot(normals_[a] + normals_[b] + normals_[c]) > 0;
  }

  // §4.3: a seed triangle at p, from its nearest neighbors first.
  bool seed(Index p) {
    const std::span<const Index> near = balls_->of(p);
    const std::size_t count = std::min<std::size_t>(near.size(), kSeedNeighbors);
    for (std::size_t i = 0; i < count; ++i) {
      const Index q = near[i];
      if (q == p || used_[q] || !usable(q)) continue;
      for (std::size_t j = i + 1; j < count; ++j) {
        Index r = near[j];
        if (r == p || used_[r] || !usable(r)) continue;
        Index second = q;
        if (!agreesWithNormals(p, second, r)) std::swap(second, r);
        if (!agreesWithNormals(p, second, r)) continue;
        const std::optional<Vec3> centre = ballCentre(points_[p], points_[second], points_[r], rho_);
        if (!centre || !ballIsEmpty(*centre, p, p, second, r)) continue;
        addTriangle(p, second, r, *centre);
        return true;
      }
    }
    return false;
  }

  // §4.2: the ball on edge a -> b (triangle a, b, opposite; centre c) turns
  // around the edge, away from that triangle, until it touches a point k;
  // the new triangle would be (b, a, k). A function of the points alone, not
  // of the mesh, so a batch of front edges pivots in parallel.
  struct Pivot {
    Index point = KdTree::noIndex;  // none: the ball touches nothing it may keep
    Vec3 centre = Vec3::Zero();
  };
  Pivot pivot(const FrontEdge& edge) const {
    const Vec3& pa = points_[edge.a];
    const Vec3& pb = points_[edge.b];
    const Vec3 mid = 0.5 * (pa + pb);
    const Vec3 axis = (pb - pa).normalized();
    const Vec3 start = edge.centre - mid;
    const double reach = start.norm() + rho_;
    double bestAngle = std::numeric_limits<double>::infinity();
    Pivot best;
    for (Index k : balls_->of(edge.a)) {
      if (k == edge.a || k == edge.b || k == edge.opposite) continue;
      const Vec3& pk = points_[k];
      if ((pk - mid).squaredNorm() > reach * reach) continue;
      // The ball touches k first on the new triangle's outward side; where it
      // would have passed through k from below, k lies inside the ball the
      // turn stops at, which the emptiness check below refuses.
      const std::optional<Vec3> centre = ballCentre(pb, pa, pk, rho_);
      if (!centre) continue;
      const Vec3 to = *centre - mid;
      double angle = std::atan2(axis.dot(start.cross(to)), start.dot(to));
      // a point on the current ball's own sphere (a cocircular quad of a
      // regular grid) is touched at once: angle 0, whatever the rounding
      if (angle < -kCocircular) angle += kTwoPi;
      else angle = std::max(angle, 0.0);
      if (angle < bestAngle || (angle == bestAngle && k < best.point)) {
        bestAngle = angle;
        best = {k, *centre};
      }
    }
    if (best.point == KdTree::noIndex || !usable(best.point) || !agreesWithNormals(edge.b, edge.a, best.point) ||
        !ballIsEmpty(best.centre, edge.a, edge.a, edge.b, best.point))
      return {};
    return best;
  }

  // The front, first in first out. Pivots are computed for a batch of front
  // edges at a time, in parallel, then applied one by one in queue order,
  // which is the order a sequential front would take: the same mesh at any
  // thread count. An edge closed by an earlier one of its batch is skipped,
  // its pivot wasted.
  void expand() {
    std::vector<FrontEdge> batch;
    std::vector<Pivot> pivots;
    while (!front_.empty()) {
      batch.clear();
      while (!front_.empty() && batch.size() < kBatch) {
        if (faceCount(front_.front().a, front_.front().b) == 1) batch.push_back(front_.front());
        front_.pop_front();
      }
      pivots.resize(batch.size());
      parallelFor(batch.size(), [&](std::size_t e) { pivots[e] = pivot(batch[e]); }, {}, 64);
      for (std::size_t e = 0; e < batch.size(); ++e) {
        const FrontEdge& edge = batch[e];
        if (faceCount(edge.a, edge.b) != 1) continue;  // closed since it was queued
        const Pivot& found = pivots[e];
        if (found.point != KdTree::noIndex && canAdd(edge.b, edge.a, found.point))
          addTriangle(edge.b, edge.a, found.point, found.centre);
      }
    }
  }

  // Every edge still used once goes back on the front, with its triangle's
  // ball of the new radius.
  void requeueBoundary() {
    for (const auto& [a, b, c] : triangles_)
      for (const auto& [u, v, w] : {std::array{a, b, c}, std::array{b, c, a}, std::array{c, a, b}}) {
        if (faceCount(u, v) != 1) continue;
        if (const auto centre = ballCentre(points_[u], points_[v], points_[w], rho_))
          front_.push_back({u, v, w, *centre});
      }
  }

  static constexpr std::size_t kSeedNeighbors = 24;
  static constexpr std::size_t kBatch = 2048;  // front edges pivoted at once

  Positions points_;
  std::span<const Vec3> normals_;
  std::vector<std::vector<EdgeEntry>> edges_;
  std::vector<std::uint32_t> boundaryEdges_;
  std::vector<std::uint8_t> used_;
  std::size_t usedCount_ = 0;
  std::vector<std::array<Index, 3>> triangles_;
  std::deque<FrontEdge> front_;
  double rho_ = 0;
  const NeighborLists* balls_ = nullptr;
  const ProgressFn& progress_;
};

void checkOptions(Positions points, std::span<const Vec3> normals, const BallPivotOptions& options) {
  if (normals.size() != points.size())
    throw std::invalid_argument("ball pivoting: " + std::to_string(normals.size()) + " normals for " +
                                std::to_string(points.size()) + " points");
  if (options.radii.empty()) throw std::invalid_argument("ball pivoting: no radius given");
  for (std::size_t i = 0; i < options.radii.size(); ++i) {
    const double rho = options.radii[i];
    if (!(rho > 0) || !std::isfinite(rho))
      throw std::invalid_argument("ball pivoting: radius " + std::to_string(rho) + " is not a positive length");
    if (i > 0 && !(rho > options.radii[i - 1]))
      throw std::invalid_argument("ball pivoting: the radii must increase, got " +
                                  std::to_string(options.radii[i - 1]) + " then " + std::to_string(rho));
  }
}

// The pivoting runs on the points renumbered in the tree's leaf order, so
// that points near in space are near in memory (a front walks the surface;
// in a scan's or a sampler's order its neighbors would be all over memory).
struct LeafOrder {
  std::span<const Index> original;  // local index -> the caller's
  std::vector<Index> local;         // the caller's index -> local
  std::vector<Vec3> points;
  std::vector<Vec3> normals;
};

LeafOrder leafOrder(const KdTree& tree, std::span<const Vec3> normals) {
  LeafOrder order{.original = tree.leafOrder()};
  const std::size_t n = order.original.size();
  order.local.resize(n);
  order.points.resize(n);
  order.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Index p = order.original[i];
    order.local[p] = static_cast<Index>(i);
    order.points[i] = tree.points()[p];
    order.normals[i] = normals[p];
  }
  return order;
}

// Each active point's neighbors within `radius`, nearest first, in local
// indices (empty lists for the others): every point a ball through an
// active point can touch.
NeighborLists searchBalls(const KdTree& tree, const LeafOrder& order, double radius,
                          const std::vector<std::uint8_t>& active, const ProgressFn& progress) {
  const std::size_t n = active.size();
  std::vector<std::vector<Index>> lists(n);
  parallelFor(n, [&](std::size_t i) {
    if (!active[i]) return;
    thread_local std::vector<double> sqDistances;
    tree.radius(order.points[i], radius, lists[i], sqDistances);
    for (Index& q : lists[i]) q = order.local[q];
  }, progress);
  NeighborLists balls;
  balls.offsets.resize(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) balls.offsets[i + 1] = balls.offsets[i] + lists[i].size();
  balls.indices.resize(balls.offsets.back());
  for (std::size_t i = 0; i < n; ++i) {
    std::copy(lists[i].begin(), lists[i].end(), balls.indices.begin() + static_cast<std::ptrdiff_t>(balls.offsets[i]));
    std::vector<Index>().swap(lists[i]);
  }
  return balls;
}

}  // namespace

BallPivotMesh ballPivot(Positions points, std::span<const Vec3> normals, const BallPivotOptions& options,
                        const ProgressFn& progress) {
  checkOptions(points, normals, options);
  BallPivotMesh mesh;
  if (points.size() < 3) return mesh;
  const KdTree tree(points, KdTree::defaultLeafSize, progress);
  const LeafOrder order = leafOrder(tree, normals);
  Pivoter pivoter(order.points, order.normals, progress);
  for (double rho : options.radii) {
    // every point a ball of radius rho through p can touch lies within 2 rho of p
    const NeighborLists balls = searchBalls(tree, order, 2 * rho, pivoter.activePoints(), progress);
    pivoter.run(rho, balls, mesh);
  }
  mesh.closedLoops = pivoter.closeTriangularLoops(mesh);
  mesh.usedPoints = pivoter.usedPoints();
  if (progress) progress(points.size() - mesh.usedPoints);
  mesh.triangles = pivoter.takeTriangles();
  for (auto& triangle : mesh.triangles)
    for (Index& corner : triangle) corner = order.original[corner];
  return mesh;
}

}  // namespace pcflow
