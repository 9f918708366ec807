#include "pcflow/geometry/meshing/mesh_checks.hpp"

#include <tbb/parallel_sort.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/meshing/aabb_tree.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {
namespace {

using Triangle = std::array<Index, 3>;
using TriangleSpan = std::span<const Triangle>;
using Corners = std::array<Vec3, 3>;
using Vec2 = Eigen::Vector2d;

// Distances to a plane of at most this fraction of a pair's size are zero:
// the pair is coplanar up to rounding.
constexpr double kCoplanarTolerance = 1e-12;
// Zero area: the height over the longest edge is at most this fraction of it.
constexpr double kDegenerateHeight = 1e-12;

void checkCorners(Positions vertices, TriangleSpan triangles, const std::string& caller) {
  if (triangles.size() >= std::numeric_limits<Index>::max() / 2)
    throw std::invalid_argument(caller + ": too many triangles (" + std::to_string(triangles.size()) + ")");
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (const Index corner : triangles[t]) {
      if (corner >= vertices.size())
        throw std::invalid_argument(caller + ": triangle " + std::to_string(t) + " has corner " +
                                    std::to_string(corner) + ", but the mesh has " + std::to_string(vertices.size()) +
                                    " vertices");
      if (!vertices[corner].allFinite())
        throw std::invalid_argument(caller + ": triangle " + std::to_string(t) + " has corner " +
                                    std::to_string(corner) + ", whose position is not finite");
    }
}

bool hasRepeatedCorner(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

Corners cornersOf(Positions vertices, const Triangle& t) { return {vertices[t[0]], vertices[t[1]], vertices[t[2]]}; }

bool hasZeroArea(const Corners& p) {
  const double longestSquared =
      std::max({(p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm()});
  // |cross| is twice the area: the height over the longest edge times that edge.
  return (p[1] - p[0]).cross(p[2] - p[0]).norm() <= kDegenerateHeight * longestSquared;
}

// ---- The edges and fans around each vertex ----

// One end of a boundary edge, seen from the vertex v it is at.
struct BoundaryEnd {
  Index other;    // the edge's other vertex
  Index fan;      // the fan around v of the edge's one triangle (an id unique at v)
  bool outgoing;  // the triangle traverses v -> other
};

struct StarCounts {
  Index edges = 0, boundaryEdges = 0, nonManifoldEdges = 0, inconsistentEdges = 0;  // those counted at v
  bool nonManifoldVertex = false;
};

// The triangles around one vertex, and scratch space reused from vertex to vertex.
class Star {
 public:
  // Measures the star of v, whose triangles are `around`: counts each edge at
  // its smaller vertex, and appends v's boundary ends (by other vertex) to
  // `ends`. The fans are the connected sets of the triangles joined by their
  // edges at v (union-find; a fan's id is its first position in `around`).
  StarCounts measure(Index v, std::span<const Index> around, std::span<const Triangle> triangles,
                     std::vector<BoundaryEnd>& ends) {
    spokes_.clear();
    for (Index position = 0; position < around.size(); ++position) {
      const Triangle& t = triangles[around[position]];
      const std::size_t k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      spokes_.push_back({t[(k + 1) % 3], position, true});
      spokes_.push_back({t[(k + 2) % 3], position, false});
    }
    std::sort(spokes_.begin(), spokes_.end(), [](const Spoke& a, const Spoke& b) {
      return a.other < b.other || (a.other == b.other && a.position < b.position);
    });
    fanParent_.resize(around.size());
    std::iota(fanParent_.begin(), fanParent_.end(), Index{0});
    boundarySpokes_.clear();
    StarCounts counts;
    for (std::size_t i = 0, j; i < spokes_.size(); i = j) {
      // The triangles with edge v-other share it: they are in one fan.
      for (j = i + 1; j < spokes_.size() && spokes_[j].other == spokes_[i].other; ++j) {
        const Index a = fanOf(spokes_[i].position), b = fanOf(spokes_[j].position);
        fanParent_[std::max(a, b)] = std::min(a, b);
      }
      const std::size_t uses = j - i;
      if (uses == 1) boundarySpokes_.push_back(i);
      if (spokes_[i].other < v) continue;  // counted at the other end
      ++counts.edges;
      if (uses == 1)
        ++counts.boundaryEdges;
      else if (uses == 2 && spokes_[i].outgoing == spokes_[i + 1].outgoing)
        ++counts.inconsistentEdges;
      else if (uses > 2)
        ++counts.nonManifoldEdges;
    }
    Index fans = 0;
    for (Index position = 0; position < around.size(); ++position) fans += fanOf(position) == position;
    counts.nonManifoldVertex = fans > 1;
    for (const std::size_t i : boundarySpokes_)
      ends.push_back({spokes_[i].other, fanOf(spokes_[i].position), spokes_[i].outgoing});
    return counts;
  }

 private:
  struct Spoke {
    Index other;     // the edge v-other of ...
    Index position;  // ... the triangle at this position around v,
    bool outgoing;   // which traverses v -> other
  };
  Index fanOf(Index position) {
    while (fanParent_[position] != position) position = fanParent_[position] = fanParent_[fanParent_[position]];
    return position;
  }
  std::vector<Spoke> spokes_;
  std::vector<Index> fanParent_;
  std::vector<std::size_t> boundarySpokes_;
};

struct Stars {
  std::size_t edges = 0, boundaryEdges = 0, nonManifoldEdges = 0, inconsistentEdges = 0, nonManifoldVertices = 0;
  std::vector<std::vector<BoundaryEnd>> boundaryEnds;  // per vertex, by other vertex
};

// Every vertex's star, in parallel.
Stars measureStars(std::size_t vertexCount, TriangleSpan triangles) {
  // The triangles around each vertex, in triangle order.
  std::vector<std::size_t> offsets(vertexCount + 1, 0);
  for (const Triangle& t : triangles)
    if (!hasRepeatedCorner(t))
      for (const Index corner : t) ++offsets[corner + 1];
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<Index> around(offsets.back());
  {
    std::vector<std::size_t> next(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < triangles.size(); ++t)
      if (!hasRepeatedCorner(triangles[t]))
        for (const Index corner : triangles[t]) around[next[corner]++] = static_cast<Index>(t);
  }

  std::vector<StarCounts> counts(vertexCount);
  Stars stars;
  stars.boundaryEnds.resize(vertexCount);
  constexpr std::size_t kBlock = 1024;  // vertices a task, sharing one Star
  parallelFor((vertexCount + kBlock - 1) / kBlock,
              [&](std::size_t block) {
                Star star;
                for (std::size_t v = block * kBlock; v < std::min(vertexCount, (block + 1) * kBlock); ++v)
                  if (offsets[v + 1] > offsets[v])
                    counts[v] =
                        star.measure(static_cast<Index>(v),
                                     std::span<const Index>(around).subspan(offsets[v], offsets[v + 1] - offsets[v]),
                                     triangles, stars.boundaryEnds[v]);
              },
              {}, 1);
  for (const StarCounts& vertex : counts) {
    stars.edges += vertex.edges;
    stars.boundaryEdges += vertex.boundaryEdges;
    stars.nonManifoldEdges += vertex.nonManifoldEdges;
    stars.inconsistentEdges += vertex.inconsistentEdges;
    stars.nonManifoldVertices += vertex.nonManifoldVertex;
  }
  return stars;
}

// The boundary edges joined into loops, as boundaryLoops documents.
std::vector<BoundaryLoop> joinBoundary(Positions vertices, const Stars& stars) {
  struct HalfEdge {
    Index from, to;
    bool operator<(const HalfEdge& other) const { return from < other.from || (from == other.from && to < other.to); }
  };
  // The boundary edges in (from, to) order; an edge's id is its place here.
  std::vector<HalfEdge> edges;
  for (std::size_t v = 0; v < stars.boundaryEnds.size(); ++v)
    for (const BoundaryEnd& end : stars.boundaryEnds[v])
      if (end.outgoing) edges.push_back({static_cast<Index>(v), end.other});
  const auto idOf = [&](Index from, Index to) {
    return static_cast<std::size_t>(std::lower_bound(edges.begin(), edges.end(), HalfEdge{from, to}) - edges.begin());
  };

  // At each vertex, the edges in and out of each fan, paired in order.
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> next(edges.size(), kNone);
  std::vector<char> hasPrevious(edges.size(), 0);
  std::vector<BoundaryEnd> in, out;
  const auto byFan = [](const BoundaryEnd& a, const BoundaryEnd& b) {
    return a.fan < b.fan || (a.fan == b.fan && a.other < b.other);
  };
  for (std::size_t v = 0; v < stars.boundaryEnds.size(); ++v) {
    in.clear();
    out.clear();
    for (const BoundaryEnd& end : stars.boundaryEnds[v]) (end.outgoing ? out : in).push_back(end);
    std::sort(in.begin(), in.end(), byFan);
    std::sort(out.begin(), out.end(), byFan);
    for (std::size_t i = 0, o = 0; i < in.size() && o < out.size();) {
      if (in[i].fan < out[o].fan) {
        ++i;
      } else if (out[o].fan < in[i].fan) {
        ++o;
      } else {
        const std::size_t into = idOf(in[i].other, static_cast<Index>(v));
        const std::size_t onward = idOf(static_cast<Index>(v), out[o].other);
        next[into] = onward;
        hasPrevious[onward] = 1;
        ++i;
        ++o;
      }
    }
  }

  // Open chains from the edges nothing leads into; what is left are cycles.
  std::vector<BoundaryLoop> loops;
  std::vector<char> walked(edges.size(), 0);
  const auto walkFrom = [&](std::size_t start, bool closed) {
    BoundaryLoop loop;
    loop.closed = closed;
    std::size_t edge = start, last = start;
    do {
      walked[edge] = 1;
      loop.vertices.push_back(edges[edge].from);
      loop.length += (vertices[edges[edge].to] - vertices[edges[edge].from]).norm();
      last = edge;
      edge = next[edge];
    } while (edge != kNone && edge != start);
    if (!closed) loop.vertices.push_back(edges[last].to);
    loops.push_back(std::move(loop));
  };
  for (std::size_t edge = 0; edge < edges.size(); ++edge)
    if (!hasPrevious[edge]) walkFrom(edge, false);
  for (std::size_t edge = 0; edge < edges.size(); ++edge)
    if (!walked[edge]) walkFrom(edge, true);

  struct Key {
    double length;
    Index smallestVertex;
    std::size_t loop;
  };
  std::vector<Key> keys;
  keys.reserve(loops.size());
  for (std::size_t i = 0; i < loops.size(); ++i)
    keys.push_back({loops[i].length, *std::min_element(loops[i].vertices.begin(), loops[i].vertices.end()), i});
  std::sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) {
    if (a.length != b.length) return a.length > b.length;
    if (a.smallestVertex != b.smallestVertex) return a.smallestVertex < b.smallestVertex;
    const BoundaryLoop &p = loops[a.loop], &q = loops[b.loop];
    if (p.vertices != q.vertices) return p.vertices < q.vertices;
    return p.closed > q.closed;
  });
  std::vector<BoundaryLoop> sorted;
  sorted.reserve(loops.size());
  for (const Key& key : keys) sorted.push_back(std::move(loops[key.loop]));
  return sorted;
}

// ---- Triangle pairs ----

int sign(double x) { return (x > 0) - (x < 0); }

// The plane's coordinates that keep a triangle of this normal non-degenerate.
struct PlaneProjection {
  int u, v;
  explicit PlaneProjection(const Vec3& normal) {
    int dropped = 0;
    normal.cwiseAbs().maxCoeff(&dropped);
    u = (dropped + 1) % 3;
    v = (dropped + 2) % 3;
  }
  Vec2 operator()(const Vec3& p) const { return {p[u], p[v]}; }
};

double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// p, on the line ab, is on the segment.
bool withinSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return (p.array() >= a.cwiseMin(b).array()).all() && (p.array() <= a.cwiseMax(b).array()).all();
}

// Closed segments ab and cd meet.
bool segmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = sign(orient2d(a, b, c)), o2 = sign(orient2d(a, b, d));
  const int o3 = sign(orient2d(c, d, a)), o4 = sign(orient2d(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && withinSegment(a, b, c)) || (o2 == 0 && withinSegment(a, b, d)) ||
         (o3 == 0 && withinSegment(c, d, a)) || (o4 == 0 && withinSegment(c, d, b));
}

// p is in the closed triangle abc.
bool inTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const int s1 = sign(orient2d(a, b, p)), s2 = sign(orient2d(b, c, p)), s3 = sign(orient2d(c, a, p));
  return !((s1 < 0 || s2 < 0 || s3 < 0) && (s1 > 0 || s2 > 0 || s3 > 0));
}

// The direction p - a is in the closed angle bac (less than pi).
bool inAngle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  const int turn = sign(orient2d(a, b, c));
  return turn * sign(orient2d(a, b, p)) >= 0 && turn * sign(orient2d(a, p, c)) >= 0;
}

// Coplanar triangles meet: an edge of one meets an edge of the other, or
// one holds a corner of the other.
bool coplanarTrianglesMeet(const Vec3& normal, const Corners& p3, const Corners& q3) {
  const PlaneProjection project(normal);
  const std::array<Vec2, 3> p = {project(p3[0]), project(p3[1]), project(p3[2])};
  const std::array<Vec2, 3> q = {project(q3[0]), project(q3[1]), project(q3[2])};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (segmentsMeet(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3])) return true;
  return inTriangle(p[0], q[0], q[1], q[2]) || inTriangle(q[0], p[0], p[1], p[2]);
}

// normal · (corner - origin) of each corner, those within `zero` set to 0.
std::array<double, 3> planeSides(const Vec3& normal, const Vec3& origin, const Corners& corners, double zero) {
  std::array<double, 3> sides{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double side = normal.dot(corners[i] - origin);
    sides[i] = std::abs(side) <= zero ? 0 : side;
  }
  return sides;
}

bool allOneSide(const std::array<double, 3>& sides) {
  return (sides[0] > 0 && sides[1] > 0 && sides[2] > 0) || (sides[0] < 0 && sides[1] < 0 && sides[2] < 0);
}

// Coordinate `axis` of the points where the triangle meets the other's
// plane (its corners on it, its edges across it), as an interval.
std::pair<double, double> planeCrossing(const Corners& corners, const std::array<double, 3>& sides, int axis) {
  double lower = std::numeric_limits<double>::infinity(), upper = -lower;
  const auto add = [&](double x) {
    lower = std::min(lower, x);
    upper = std::max(upper, x);
  };
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3;
    if (sides[i] == 0) add(corners[i][axis]);
    if ((sides[i] < 0 && sides[j] > 0) || (sides[i] > 0 && sides[j] < 0))
      add(corners[i][axis] + (corners[j][axis] - corners[i][axis]) * (sides[i] / (sides[i] - sides[j])));
  }
  return {lower, upper};
}

// Triangles without a shared corner meet (touching counts). Möller, "A fast
// triangle-triangle intersection test", J. Graphics Tools 2(2), 1997: none
// when one is strictly on one side of the other's plane; else each meets the
// line L where the planes cross in an interval, and they meet iff the
// intervals overlap (compared along L's largest coordinate). Coplanar
// triangles are tested in their plane.
bool disjointTrianglesMeet(const Corners& p, const Corners& q, double size) {
  const Vec3 normalP = (p[1] - p[0]).cross(p[2] - p[0]);
  const std::array<double, 3> sidesQ = planeSides(normalP, p[0], q, kCoplanarTolerance * normalP.norm() * size);
  if (allOneSide(sidesQ)) return false;
  if (sidesQ[0] == 0 && sidesQ[1] == 0 && sidesQ[2] == 0) return coplanarTrianglesMeet(normalP, p, q);
  const Vec3 normalQ = (q[1] - q[0]).cross(q[2] - q[0]);
  const std::array<double, 3> sidesP = planeSides(normalQ, q[0], p, kCoplanarTolerance * normalQ.norm() * size);
  if (allOneSide(sidesP)) return false;
  int axis = 0;
  normalP.cross(normalQ).cwiseAbs().maxCoeff(&axis);
  const auto [lowerP, upperP] = planeCrossing(p, sidesP, axis);
  const auto [lowerQ, upperQ] = planeCrossing(q, sidesQ, axis);
  return std::max(lowerP, lowerQ) <= std::min(upperP, upperQ);
}

// Triangles abc and ade meet elsewhere than at a. Each lies in its angle at
// a, so coplanar ones meet iff their angles overlap: one holds an edge of
// the other. Otherwise ade meets the plane of abc in a segment [a, x] (or
// only at a), and they meet iff the angle bac holds the direction x - a.
bool meetBeyondCorner(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, double size) {
  const Vec3 normal = (b - a).cross(c - a);
  const double zero = kCoplanarTolerance * normal.norm() * size;
  double sideD = normal.dot(d - a), sideE = normal.dot(e - a);
  if (std::abs(sideD) <= zero) sideD = 0;
  if (std::abs(sideE) <= zero) sideE = 0;
  if (sideD == 0 && sideE == 0) {
    const PlaneProjection project(normal);
    const Vec2 a2 = project(a), b2 = project(b), c2 = project(c), d2 = project(d), e2 = project(e);
    return inAngle(a2, b2, c2, d2) || inAngle(a2, b2, c2, e2) || inAngle(a2, d2, e2, b2) || inAngle(a2, d2, e2, c2);
  }
  if ((sideD > 0 && sideE > 0) || (sideD < 0 && sideE < 0)) return false;
  const Vec3 x = sideD == 0 ? d : sideE == 0 ? e : Vec3(d + (e - d) * (sideD / (sideD - sideE)));
  const Vec3 direction = x - a;
  return normal.dot((b - a).cross(direction)) >= 0 && normal.dot(direction.cross(c - a)) >= 0;
}

// Triangles abc and abd fold over their shared edge: coplanar, with c and d
// on the same side of it.
bool foldOver(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double size) {
  const Vec3 normal = (b - a).cross(c - a);
  if (std::abs(normal.dot(d - a)) > kCoplanarTolerance * normal.norm() * size) return false;
  return normal.dot((b - a).cross(d - a)) > 0;
}

// Non-degenerate triangles t and s meet elsewhere than at their shared
// corners; size is the largest extent of the pair's box.
bool pairMeets(Positions vertices, const Triangle& t, const Triangle& s, double size) {
  constexpr std::size_t kAbsent = 3;
  std::array<std::size_t, 3> placeInS = {kAbsent, kAbsent, kAbsent};  // where each corner of t is in s
  std::size_t sharedCount = 0, sharedInT = 0, unsharedInT = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j)
      if (t[i] == s[j]) placeInS[i] = j;
    if (placeInS[i] == kAbsent) {
      unsharedInT = i;
    } else {
      sharedInT = i;
      ++sharedCount;
    }
  }
  const auto corner = [&](const Triangle& triangle, std::size_t i) -> const Vec3& { return vertices[triangle[i % 3]]; };
  switch (sharedCount) {
    case 0:
      return disjointTrianglesMeet(cornersOf(vertices, t), cornersOf(vertices, s), size);
    case 1: {
      const std::size_t i = sharedInT, j = placeInS[i];
      return meetBeyondCorner(corner(t, i), corner(t, i + 1), corner(t, i + 2), corner(s, j + 1), corner(s, j + 2),
                              size);
    }
    case 2: {
      const std::size_t i = unsharedInT, j = 3 - placeInS[(i + 1) % 3] - placeInS[(i + 2) % 3];  // 0 + 1 + 2 = 3
      return foldOver(corner(t, i + 1), corner(t, i + 2), corner(t, i), corner(s, j), size);
    }
    default:
      return true;  // the same corners: the same triangle twice
  }
}

std::size_t countSelfIntersections(Positions vertices, TriangleSpan triangles, const std::vector<char>& degenerate) {
  std::vector<AabbTree::Bounds> bounds(triangles.size());
  parallelFor(triangles.size(), [&](std::size_t t) {
    const Corners p = cornersOf(vertices, triangles[t]);
    bounds[t] = {p[0].cwiseMin(p[1]).cwiseMin(p[2]), p[0].cwiseMax(p[1]).cwiseMax(p[2]), (p[0] + p[1] + p[2]) / 3};
  });
  const AabbTree tree(bounds);
  // Each pair is counted by its smaller triangle.
  std::vector<Index> meetings(triangles.size(), 0);
  parallelFor(triangles.size(), [&](std::size_t t) {
    if (degenerate[t]) return;
    const AabbTree::Bounds& box = bounds[t];
    Index count = 0;
    tree.forEachOverlapCandidate(box.lower, box.upper, [&](Index s) {
      if (s <= t || degenerate[s]) return;
      const AabbTree::Bounds& other = bounds[s];
      if ((other.lower.array() > box.upper.array()).any() || (box.lower.array() > other.upper.array()).any()) return;
      const double size = (box.upper.cwiseMax(other.upper) - box.lower.cwiseMin(other.lower)).maxCoeff();
      count += pairMeets(vertices, triangles[t], triangles[s], size);
    });
    meetings[t] = count;
  });
  return std::accumulate(meetings.begin(), meetings.end(), std::size_t{0});
}

std::size_t countDuplicateFaces(TriangleSpan triangles) {
  std::vector<Triangle> sortedCorners(triangles.begin(), triangles.end());
  for (Triangle& t : sortedCorners) std::sort(t.begin(), t.end());
  tbb::parallel_sort(sortedCorners.begin(), sortedCorners.end());
  std::size_t duplicates = 0;
  for (std::size_t i = 1; i < sortedCorners.size(); ++i) duplicates += sortedCorners[i] == sortedCorners[i - 1];
  return duplicates;
}

}  // namespace

std::vector<BoundaryLoop> boundaryLoops(Positions vertices, std::span<const std::array<Index, 3>> triangles) {
  checkCorners(vertices, triangles, "boundaryLoops");
  return joinBoundary(vertices, measureStars(vertices.size(), triangles));
}

MeshChecks checkMesh(Positions vertices, std::span<const std::array<Index, 3>> triangles,
                     const MeshCheckOptions& options) {
  checkCorners(vertices, triangles, "checkMesh");
  MeshChecks checks;
  checks.faces = triangles.size();
  std::vector<char> referenced(vertices.size(), 0);
  for (const Triangle& t : triangles)
    for (const Index corner : t) referenced[corner] = 1;
  checks.referencedVertices = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), 1));

  const Stars stars = measureStars(vertices.size(), triangles);
  checks.edges = stars.edges;
  checks.boundaryEdges = stars.boundaryEdges;
  checks.nonManifoldEdges = stars.nonManifoldEdges;
  checks.inconsistentEdges = stars.inconsistentEdges;
  checks.nonManifoldVertices = stars.nonManifoldVertices;
  checks.boundaryLoops = joinBoundary(vertices, stars).size();
  checks.eulerCharacteristic = static_cast<long long>(checks.referencedVertices) -
                               static_cast<long long>(checks.edges) + static_cast<long long>(checks.faces);
  checks.duplicateFaces = countDuplicateFaces(triangles);

  std::vector<char> degenerate(triangles.size(), 0);
  parallelFor(triangles.size(), [&](std::size_t t) {
    degenerate[t] = hasRepeatedCorner(triangles[t]) || hasZeroArea(cornersOf(vertices, triangles[t]));
  });
  checks.degenerateFaces = static_cast<std::size_t>(std::count(degenerate.begin(), degenerate.end(), 1));
  if (options.selfIntersections) checks.selfIntersections = countSelfIntersections(vertices, triangles, degenerate);
  return checks;
}

}  // namespace pcflow
