#include "pcflow/geometry/holes/floater_parameterization.hpp"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/neighborhoods/linked_groups.hpp"
#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {

namespace {

using Vec2 = Eigen::Vector2d;
constexpr const char* kWho = "floaterParameterize";
constexpr double kTwoPi = 2 * std::numbers::pi;

std::invalid_argument inputError(const std::string& what) { return std::invalid_argument(std::string(kWho) + ": " + what); }

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Point i's neighbors that can carry a weight: other points (not i, not at
// its very position), each once, in list order.
std::vector<Index> usableNeighbors(Positions points, const NeighborLists& neighbors, std::size_t i) {
  std::vector<Index> usable;
  for (Index j : neighbors.of(i))
    if (j != i && points[j] != points[i] && std::find(usable.begin(), usable.end(), j) == usable.end())
      usable.push_back(j);
  return usable;
}

// The tangent plane of point i: PCA of the point and its usable neighbors
// (geometry/fits/plane_fit.hpp, unit weights).
struct TangentFrame {
  Vec3 tangent = Vec3::Zero(), bitangent = Vec3::Zero(), normal = Vec3::Zero();
  bool defined = false;
};

TangentFrame tangentFrame(Positions points, std::size_t i, const std::vector<Index>& usable) {
  PlaneFit fit;
  fit.init(points[i]);
  fit.add(points[i], 1);
  for (Index j : usable) fit.add(points[j], 1);
  if (fit.finalize() == FitStatus::undefined) return {};
  return {fit.tangent(), fit.bitangent(), fit.normal(), true};
}

// Point i's star in the Delaunay triangulation of {p_i} ∪ usable, projected
// on its tangent plane, in counterclockwise angular order about (tangent,
// bitangent). j is a Delaunay neighbor of i iff its bisector constraint
// x·q_j <= |q_j|²/2 bounds i's Voronoi cell, which (polar duality, with
// a_j = q_j / |q_j|²) holds iff a_j is a vertex of conv({0} ∪ {a_j}); the
// hull's counterclockwise order is the angular order. closed: i is inside
// the hull of its neighbors (0 not a hull vertex); otherwise the ring is the
// open fan from the hull vertex after 0 to the one before it.
struct Star {
  std::vector<Index> ring;
  bool closed = false;
};

Star delaunayStar(Positions points, std::size_t i, const std::vector<Index>& usable, const TangentFrame& frame) {
  struct Dual {
    Vec2 a;
    Index point;
    bool origin;
  };
  std::vector<Dual> duals{{Vec2::Zero(), 0, true}};
  for (Index j : usable) {
    const Vec3 q3 = points[j] - points[i];
    const Vec2 q(q3.dot(frame.tangent), q3.dot(frame.bitangent));
    const double sq = q.squaredNorm();
    if (sq > 0) duals.push_back({q / sq, j, false});
  }
  // Andrew's monotone chain, collinear points dropped (their Voronoi edge
  // has zero length: a cotangent weight of 0, no triangle)
  std::sort(duals.begin(), duals.end(), [](const Dual& l, const Dual& r) {
    if (l.a.x() != r.a.x()) return l.a.x() < r.a.x();
    if (l.a.y() != r.a.y()) return l.a.y() < r.a.y();
    return l.origin > r.origin || (l.origin == r.origin && l.point < r.point);
  });
  std::vector<const Dual*> hull;
  auto build = [&](auto first, auto last, std::size_t floor) {
    for (auto it = first; it != last; ++it) {
      while (hull.size() >= floor + 2 &&
             cross2(hull[hull.size() - 1]->a - hull[hull.size() - 2]->a, it->a - hull[hull.size() - 2]->a) <= 0)
        hull.pop_back();
      hull.push_back(&*it);
    }
  };
  build(duals.begin(), duals.end(), 0);
  build(std::next(duals.rbegin()), duals.rend(), hull.size() - 1);
  hull.pop_back();  // the first point, repeated at the end
  Star star;
  if (hull.size() < 3) {  // all duals on a line through 0 or fewer than 2
    for (const Dual* dual : hull)
      if (!dual->origin) star.ring.push_back(dual->point);
    return star;
  }
  const auto origin = std::find_if(hull.begin(), hull.end(), [](const Dual* d) { return d->origin; });
  star.closed = origin == hull.end();
  const std::size_t start = star.closed ? 0 : static_cast<std::size_t>(origin - hull.begin()) + 1;
  for (std::size_t m = 0; m < hull.size(); ++m) {
    const Dual* dual = hull[(start + m) % hull.size()];
    if (!dual->origin) star.ring.push_back(dual->point);
  }
  return star;
}

using Weights = std::vector<std::pair<Index, double>>;

Weights inverseDistanceWeights(Positions points, std::size_t i, const std::vector<Index>& usable) {
  Weights weights;
  double sum = 0;
  for (Index j : usable) {
    const double w = 1 / (points[j] - points[i]).norm();
    weights.emplace_back(j, w);
    sum += w;
  }
  for (auto& [j, w] : weights) w /= sum;
  return weights;
}

// Floater 1997 §6 on a closed ring: the geodesic polar map keeps the
// distances r_m = |p_m − p_i| and scales the angles θ_m between consecutive
// ring neighbors to sum to 2π (eq. 6.1); then for each m, the triangle
// (u_m, u_l, u_l+1) of the map that contains the origin gives barycentric
// coordinates μ (eq. 6.2), and λ = (1/d) Σ_m μ^m (eq. 6.3). Empty when the
// scaled map leaves the origin outside some triangle search (a gap >= π).
Weights shapePreservingWeights(Positions points, std::size_t i, const std::vector<Index>& ring) {
  const std::size_t d = ring.size();
  std::vector<double> angles(d);
  double angleSum = 0;
  for (std::size_t m = 0; m < d; ++m) {
    const Vec3 a = points[ring[m]] - points[i], b = points[ring[(m + 1) % d]] - points[i];
    angles[m] = std::atan2(a.cross(b).norm(), a.dot(b));
    angleSum += angles[m];
  }
  std::vector<Vec2> polar(d);
  double phi = 0;
  for (std::size_t m = 0; m < d; ++m) {
    const double r = (points[ring[m]] - points[i]).norm();
    polar[m] = Vec2(r * std::cos(phi), r * std::sin(phi));
    phi += kTwoPi * angles[m] / angleSum;
  }
  std::vector<double> lambda(d, 0.0);
  for (std::size_t m = 0; m < d; ++m) {
    bool found = false;
    for (std::size_t l = 0; l < d && !found; ++l) {
      const std::size_t next = (l + 1) % d;
      if (l == m || next == m) continue;
      // barycentric coordinates of 0 in (u_m, u_l, u_next)
      const Vec2 &um = polar[m], &ul = polar[l], &un = polar[next];
      const double area = cross2(ul - um, un - um);
      if (!(area > 0)) continue;
      const double muM = cross2(ul, un) / area, muL = cross2(un, um) / area, muN = cross2(um, ul) / area;
      if (muM < 0 || muL < 0 || muN < 0) continue;
      lambda[m] += muM;
      lambda[l] += muL;
      lambda[next] += muN;
      found = true;
    }
    if (!found) return {};
  }
  Weights weights;
  for (std::size_t m = 0; m < d; ++m) weights.emplace_back(ring[m], lambda[m] / static_cast<double>(d));
  return weights;
}

// cot of the angle at `apex` in the 3D triangle (apex, a, b); NaN if degenerate.
double cotangentAt(const Vec3& apex, const Vec3& a, const Vec3& b) {
  const Vec3 u = a - apex, v = b - apex;
  const double sine = u.cross(v).norm();
  return sine > 0 ? u.dot(v) / sine : std::numeric_limits<double>::quiet_NaN();
}

// Cotangent weights w_ij = cot α_ij + cot β_ij of the 3D triangles of point
// i's star (Eck et al. 1995, eq. 4; Pinkall & Polthier 1993), negative ones
// replaced by the uniform spring constant 1 (the notes: "replaced by a uniform
// spring constant"; 1 is of the order of an equilateral star's 2 cot 60°).
Weights harmonicWeights(Positions points, std::size_t i, const Star& star, std::size_t& negative) {
  const std::size_t d = star.ring.size();
  if (d == 0) return {};
  std::vector<double> w(d, 0.0);
  const std::size_t pairs = star.closed ? d : d - 1;
  for (std::size_t m = 0; m < pairs; ++m) {
    const std::size_t next = (m + 1) % d;
    const Vec3 &pi = points[i], &pm = points[star.ring[m]], &pn = points[star.ring[next]];
    const double cotAtNext = cotangentAt(pn, pi, pm), cotAtM = cotangentAt(pm, pi, pn);
    if (std::isnan(cotAtNext) || std::isnan(cotAtM)) continue;
    w[m] += cotAtNext;  // edge (i, m) is opposite the angle at `next`
    w[next] += cotAtM;
  }
  Weights weights;
  double sum = 0;
  for (std::size_t m = 0; m < d; ++m) {
    if (w[m] < 0) {
      w[m] = 1;
      ++negative;
    }
    weights.emplace_back(star.ring[m], w[m]);
    sum += w[m];
  }
  if (!(sum > 0)) return {};
  for (auto& [j, weight] : weights) weight /= sum;
  return weights;
}

// Each point's star triangles, counterclockwise about its oriented normal,
// deduplicated (the first winding found kept).
std::vector<std::array<Index, 3>> starTriangles(const std::vector<Star>& stars, const std::vector<bool>& reversed) {
  struct Found {
    std::array<Index, 3> key, triangle;
    std::size_t order;
  };
  std::vector<Found> found;
  for (std::size_t i = 0; i < stars.size(); ++i) {
    const Star& star = stars[i];
    const std::size_t d = star.ring.size();
    if (d < 2) continue;
    const std::size_t pairs = star.closed ? d : d - 1;
    for (std::size_t m = 0; m < pairs; ++m) {
      std::array<Index, 3> triangle{static_cast<Index>(i), star.ring[m], star.ring[(m + 1) % d]};
      if (reversed[i]) std::swap(triangle[1], triangle[2]);
      std::array<Index, 3> key = triangle;
      std::sort(key.begin(), key.end());
      found.push_back({key, triangle, found.size()});
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const Found& l, const Found& r) { return l.key < r.key; });
  found.erase(std::unique(found.begin(), found.end(), [](const Found& l, const Found& r) { return l.key == r.key; }),
              found.end());
  std::sort(found.begin(), found.end(), [](const Found& l, const Found& r) { return l.order < r.order; });
  std::vector<std::array<Index, 3>> triangles;
  for (const Found& f : found) triangles.push_back(f.triangle);
  return triangles;
}

double uvArea(const std::vector<Vec2>& uv, const std::array<Index, 3>& t) {
  return 0.5 * cross2(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
}

// Sander, Snyder, Gortler & Hoppe 2001, §3: per triangle the Jacobian S_s,
// S_t of the map uv -> 3D, L2(T) = sqrt((|S_s|² + |S_t|²) / 2), and
// L2 = sqrt(Σ L2(T)² A(T) / Σ A(T)) over 3D areas A; times
// sqrt(Σ |A_uv| / Σ A) so that a uniform scale of the uv domain does not count.
// Triangles with no uv area (infinite stretch) are left out; they are flipped.
double l2Stretch(Positions points, const std::vector<Vec2>& uv, const std::vector<std::array<Index, 3>>& triangles) {
  double weighted = 0, area3 = 0, areaUv = 0;
  for (const auto& t : triangles) {
    const Vec3 &q1 = points[t[0]], &q2 = points[t[1]], &q3 = points[t[2]];
    const double s1 = uv[t[0]].x(), s2 = uv[t[1]].x(), s3 = uv[t[2]].x();
    const double t1 = uv[t[0]].y(), t2 = uv[t[1]].y(), t3 = uv[t[2]].y();
    const double a = ((s2 - s1) * (t3 - t1) - (s3 - s1) * (t2 - t1)) / 2;
    const double area = 0.5 * (q2 - q1).cross(q3 - q1).norm();
    if (a == 0 || area == 0) continue;
    const Vec3 Ss = (q1 * (t2 - t3) + q2 * (t3 - t1) + q3 * (t1 - t2)) / (2 * a);
    const Vec3 St = (q1 * (s3 - s2) + q2 * (s1 - s3) + q3 * (s2 - s1)) / (2 * a);
    weighted += (Ss.squaredNorm() + St.squaredNorm()) / 2 * area;
    area3 += area;
    areaUv += std::abs(a);
  }
  if (!(area3 > 0)) return 0;
  return std::sqrt(weighted / area3) * std::sqrt(areaUv / area3);
}

std::size_t flippedCount(const std::vector<Vec2>& uv, const std::vector<std::array<Index, 3>>& triangles) {
  std::size_t positive = 0, negative = 0;
  for (const auto& t : triangles) {
    const double a = uvArea(uv, t);
    positive += a > 0;
    negative += a < 0;
  }
  return triangles.size() - std::max(positive, negative);
}

void checkBoundaryIndices(const char* who, std::span<const Index> boundary, std::size_t pointCount) {
  const std::string prefix = std::string(who) + ": ";
  if (boundary.size() < 3)
    throw std::invalid_argument(prefix + "the boundary has " + std::to_string(boundary.size()) +
                                " points; a loop needs at least 3");
  std::vector<bool> seen(pointCount, false);
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    const Index b = boundary[k];
    if (b >= pointCount)
      throw std::invalid_argument(prefix + "boundary entry " + std::to_string(k) + " is point " + std::to_string(b) +
                                  ", out of range for a patch of " + std::to_string(pointCount) + " points");
    if (seen[b])
      throw std::invalid_argument(prefix + "point " + std::to_string(b) +
                                  " is in the boundary twice; each boundary point once, in order along the loop");
    seen[b] = true;
  }
}

// Floater & Reimers 2001 §3: the boundary on the unit circle, the angle
// between consecutive boundary points proportional to their distance.
void placeOnCircle(Positions points, std::span<const Index> loop, std::vector<Vec2>& uv) {
  std::vector<double> arc(loop.size() + 1, 0.0);
  for (std::size_t k = 0; k < loop.size(); ++k)
    arc[k + 1] = arc[k] + (points[loop[(k + 1) % loop.size()]] - points[loop[k]]).norm();
  if (!(arc.back() > 0)) throw inputError("the boundary points all lie at one position; a loop needs extent");
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const double phi = kTwoPi * arc[k] / arc.back();
    uv[loop[k]] = Vec2(std::cos(phi), std::sin(phi));
  }
}

// Every interior point must reach the boundary through positive weights,
// or the system I − Λ is singular (a free-floating group of points).
void checkConnected(const std::vector<Weights>& weights, const std::vector<bool>& onBoundary) {
  const std::size_t n = weights.size();
  std::vector<std::vector<Index>> dependents(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& [j, w] : weights[i])
      if (w > 0) dependents[j].push_back(static_cast<Index>(i));
  std::vector<bool> reached = onBoundary;
  std::vector<Index> queue;
  for (std::size_t i = 0; i < n; ++i)
    if (onBoundary[i]) queue.push_back(static_cast<Index>(i));
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (Index i : dependents[queue[head]])
      if (!reached[i]) {
        reached[i] = true;
        queue.push_back(i);
      }
  const auto first = std::find(reached.begin(), reached.end(), false);
  if (first == reached.end()) return;
  const auto count = std::count(reached.begin(), reached.end(), false);
  throw inputError("point " + std::to_string(first - reached.begin()) + (count > 1 ? " and " + std::to_string(count - 1) + " others are" : " is") +
                   " not connected to the boundary loop through the neighbor lists, so the system is singular; "
                   "give neighbor lists that link every point to the boundary (a larger k), or leave such points "
                   "out of the patch");
}

// Solves u_i − Σ_j λ_ij u_j = 0 for the interior points, the boundary's u
// moved to the right-hand side (Floater & Reimers 2001, eq. 3.2).
void solveConvexCombinations(const std::vector<Weights>& weights, const std::vector<bool>& onBoundary,
                             std::vector<Vec2>& uv) {
  const std::size_t n = weights.size();
  std::vector<Index> unknown(n, 0);
  Index unknowns = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!onBoundary[i]) unknown[i] = unknowns++;
  if (unknowns == 0) return;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns, 2);
  for (std::size_t i = 0; i < n; ++i) {
    if (onBoundary[i]) continue;
    const int row = static_cast<int>(unknown[i]);
    entries.emplace_back(row, row, 1.0);
    for (const auto& [j, w] : weights[i]) {
      if (onBoundary[j])
        rhs.row(row) += w * uv[j].transpose();
      else
        entries.emplace_back(row, static_cast<int>(unknown[j]), -w);
    }
  }
  Eigen::SparseMatrix<double> system(unknowns, unknowns);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(system);
  if (lu.info() != Eigen::Success)
    throw inputError("the convex-combination system is singular (" + lu.lastErrorMessage() +
                     "); check that the neighbor lists link every point to the boundary");
  const Eigen::MatrixX2d solution = lu.solve(rhs);
  for (std::size_t i = 0; i < n; ++i)
    if (!onBoundary[i]) uv[i] = solution.row(unknown[i]).transpose();
}

// Lévy, Petitjean, Ray & Maillot 2002, §3.2: minimise the conformal energy
// Σ_T A_T |∇u + R90 ∇v|² (Cauchy–Riemann, u_x = v_y, u_y = −v_x) over the
// triangles, each in its own orthonormal frame, with two points pinned; the
// normal equations are symmetric positive definite when the triangles
// connect every point to the pins (§3.3).
void leastSquaresConformalMap(Positions points, const std::vector<std::array<Index, 3>>& triangles,
                              std::span<const Index> loop, std::vector<Vec2>& uv) {
  const std::size_t n = points.size();
  // the pins: the loop's first point and the loop point farthest from it
  const Index pinA = loop[0];
  Index pinB = loop[1];
  for (Index b : loop)
    if ((points[b] - points[pinA]).squaredNorm() > (points[pinB] - points[pinA]).squaredNorm()) pinB = b;
  uv[pinA] = Vec2::Zero();
  uv[pinB] = Vec2((points[pinB] - points[pinA]).norm(), 0);

  // every point in a triangle, all triangles joined into one piece
  LinkedGroups pieces(n);
  std::vector<bool> covered(n, false);
  for (const auto& t : triangles)
    for (std::size_t k = 0; k < 3; ++k) {
      covered[t[k]] = true;
      pieces.link(t[k], t[(k + 1) % 3]);
    }
  for (std::size_t i = 0; i < n; ++i)
    if (!covered[i] || pieces.root(static_cast<Index>(i)) != pieces.root(pinA))
      throw inputError("point " + std::to_string(i) +
                       (covered[i] ? " is in a piece of the local triangulation apart from the boundary's"
                                   : " is in no triangle of the local triangulation") +
                       ", so the free-boundary (LSCM) map leaves it undetermined; use a larger k, or the circle "
                       "boundary");

  std::vector<Index> unknown(n, 0);
  Index free = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (i != pinA && i != pinB) unknown[i] = free++;
  const int columns = 2 * static_cast<int>(free);  // u of the free points, then their v
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(triangles.size()));
  int row = 0;
  for (const auto& t : triangles) {
    const Vec3 e1 = points[t[1]] - points[t[0]], e2 = points[t[2]] - points[t[0]];
    const Vec3 normal = e1.cross(e2);
    const double doubleArea = normal.norm();
    if (!(doubleArea > 0)) {
      row += 2;
      continue;
    }
    const Vec3 x = e1.normalized(), y = normal.normalized().cross(x);
    const std::array<Vec2, 3> corner{Vec2::Zero(), Vec2(e1.norm(), 0), Vec2(e2.dot(x), e2.dot(y))};
    const double rootArea = std::sqrt(doubleArea / 2);
    for (std::size_t k = 0; k < 3; ++k) {
      // ∇φ_k = R90(x_k+2 − x_k+1) / 2A, R90(a, b) = (−b, a)
      const Vec2 edge = corner[(k + 2) % 3] - corner[(k + 1) % 3];
      const Vec2 gradient = Vec2(-edge.y(), edge.x()) / doubleArea * rootArea;
      // row 0: u_x − v_y; row 1: u_y + v_x
      const Index v = t[k];
      if (v == pinA || v == pinB) {
        rhs[row] -= gradient.x() * uv[v].x() - gradient.y() * uv[v].y();
        rhs[row + 1] -= gradient.y() * uv[v].x() + gradient.x() * uv[v].y();
      } else {
        const int u = static_cast<int>(unknown[v]), w = u + static_cast<int>(free);
        entries.emplace_back(row, u, gradient.x());
        entries.emplace_back(row, w, -gradient.y());
        entries.emplace_back(row + 1, u, gradient.y());
        entries.emplace_back(row + 1, w, gradient.x());
      }
    }
    row += 2;
  }
  Eigen::SparseMatrix<double> energy(row, columns);
  energy.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SparseMatrix<double> normal = energy.transpose() * energy;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
  if (ldlt.info() != Eigen::Success)
    throw inputError("the free-boundary (LSCM) system is singular; use a larger k, or the circle boundary");
  const Eigen::VectorXd solution = ldlt.solve(energy.transpose() * rhs);
  for (std::size_t i = 0; i < n; ++i)
    if (i != pinA && i != pinB) uv[i] = Vec2(solution[unknown[i]], solution[unknown[i] + free]);
}

}  // namespace

FloaterParameterization floaterParameterize(Positions points, const NeighborLists& neighbors,
                                            std::span<const Index> boundaryLoop, const FloaterOptions& options) {
  checkFinitePoints(kWho, points, 3);
  checkNeighborLists(kWho, neighbors, points.size());
  checkBoundaryIndices(kWho, boundaryLoop, points.size());
  const std::size_t n = points.size();
  std::vector<bool> onBoundary(n, false);
  for (Index b : boundaryLoop) onBoundary[b] = true;

  const bool needsStar = options.weights == FloaterWeights::shapePreserving ||
                         options.weights == FloaterWeights::harmonic || options.boundary == FloaterBoundary::free;
  std::vector<std::vector<Index>> usable(n);
  std::vector<TangentFrame> frames(n);
  std::vector<Star> stars(n);
  parallelFor(n, [&](std::size_t i) {
    usable[i] = usableNeighbors(points, neighbors, i);
    frames[i] = tangentFrame(points, i, usable[i]);
    if (frames[i].defined) stars[i] = delaunayStar(points, i, usable[i], frames[i]);
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (onBoundary[i]) continue;
    if (usable[i].size() < 3)
      throw inputError("interior point " + std::to_string(i) + " has " + std::to_string(usable[i].size()) +
                       " usable neighbors (others, not at its position); each interior point needs 3: use a larger "
                       "k, or put the point in the boundary loop");
    if (needsStar && !frames[i].defined)
      throw inputError("interior point " + std::to_string(i) +
                       "'s neighbors lie on a line, so it has no tangent plane; use a larger k");
  }

  FloaterParameterization result;
  std::vector<Vec2> uv(n, Vec2::Zero());
  if (options.boundary == FloaterBoundary::circle) {
    std::vector<Weights> weights(n);
    std::vector<std::size_t> negative(n, 0);
    std::vector<bool> unsurrounded(n, false);
    parallelFor(n, [&](std::size_t i) {
      if (onBoundary[i]) return;
      switch (options.weights) {
        case FloaterWeights::uniform:
          for (Index j : usable[i]) weights[i].emplace_back(j, 1.0 / static_cast<double>(usable[i].size()));
          break;
        case FloaterWeights::inverseDistance:
          weights[i] = inverseDistanceWeights(points, i, usable[i]);
          break;
        case FloaterWeights::shapePreserving:
          if (stars[i].closed) weights[i] = shapePreservingWeights(points, i, stars[i].ring);
          if (weights[i].empty()) {
            unsurrounded[i] = true;
            weights[i] = inverseDistanceWeights(points, i, usable[i]);
          }
          break;
        case FloaterWeights::harmonic:
          unsurrounded[i] = !stars[i].closed;
          weights[i] = harmonicWeights(points, i, stars[i], negative[i]);
          if (weights[i].empty()) weights[i] = inverseDistanceWeights(points, i, usable[i]);
          break;
      }
    });
    result.negativeWeights = std::accumulate(negative.begin(), negative.end(), std::size_t{0});
    result.unsurroundedPoints = static_cast<std::size_t>(std::count(unsurrounded.begin(), unsurrounded.end(), true));
    placeOnCircle(points, boundaryLoop, uv);
    checkConnected(weights, onBoundary);
    solveConvexCombinations(weights, onBoundary, uv);
  }

  // normals oriented over the patch (Hoppe et al. 1992 MST), so that every
  // star is wound the same way round
  std::vector<Vec3> normals(n);
  for (std::size_t i = 0; i < n; ++i) normals[i] = frames[i].normal;
  const Orientation oriented = orientByMst(points, normals, neighbors);
  std::vector<bool> reversed(n, false);
  for (std::size_t i = 0; i < n; ++i) reversed[i] = frames[i].defined && oriented.normals[i].dot(frames[i].normal) < 0;
  result.triangles = starTriangles(stars, reversed);

  if (options.boundary == FloaterBoundary::free) leastSquaresConformalMap(points, result.triangles, boundaryLoop, uv);
  result.stretch = l2Stretch(points, uv, result.triangles);
  result.flippedTriangles = flippedCount(uv, result.triangles);
  result.uv = std::move(uv);
  return result;
}

std::vector<Index> orderBoundaryLoop(Positions points, std::span<const Index> boundary) {
  constexpr const char* who = "orderBoundaryLoop";
  checkFinitePoints(who, points, 3);
  checkBoundaryIndices(who, boundary, points.size());
  PlaneFit fit;
  fit.init(points[0]);
  for (const Vec3& p : points) fit.add(p, 1);
  if (fit.finalize() == FitStatus::undefined)
    throw std::invalid_argument(std::string(who) + ": the points lie on a line; a patch needs a plane");
  std::vector<Vec2> projected;
  Vec2 centroid = Vec2::Zero();
  for (Index b : boundary) {
    const Vec3 q = points[b] - fit.centroid();
    projected.emplace_back(q.dot(fit.tangent()), q.dot(fit.bitangent()));
    centroid += projected.back();
  }
  centroid /= static_cast<double>(boundary.size());
  struct Polar {
    double angle, radius;
    Index point;
  };
  std::vector<Polar> polar;
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    const Vec2 q = projected[k] - centroid;
    polar.push_back({std::atan2(q.y(), q.x()), q.norm(), boundary[k]});
  }
  std::sort(polar.begin(), polar.end(), [](const Polar& l, const Polar& r) {
    if (l.angle != r.angle) return l.angle < r.angle;
    if (l.radius != r.radius) return l.radius < r.radius;
    return l.point < r.point;
  });
  std::vector<Index> loop;
  for (const Polar& p : polar) loop.push_back(p.point);
  return loop;
}

}  // namespace pcflow
