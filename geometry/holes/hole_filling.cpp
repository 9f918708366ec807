#include "pcflow/geometry/holes/hole_filling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <cstdio>
#include <stdexcept>

#include <Eigen/Dense>

#include "pcflow/geometry/holes/hole_detection.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/linked_groups.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/smoothing/mls_projection.hpp"

namespace pcflow {
namespace {

using Vec2 = Eigen::Vector2d;

// Poisson-disk radius in spacings: Bridson's sampling with 30 attempts
// packs about 0.65 / r^2 points per unit area, so r = 0.8 s gives the
// density 1 / s^2 of a cloud of spacing s.
constexpr double kDiskRadius = 0.8;
// A new point's least distance to the ring's points, in spacings: a little
// more than to other new points, so that the voids a random sampling has
// next to the rim stay as they are rather than take a point outside the hole.
constexpr double kRingGap = 1.0;
// Cover radii of a ring point on the surface, in spacings (see holeRegion),
// and the growth from the one to the other, in grid cells (of about 0.35
// spacings where the uv map is finest).
constexpr std::array<double, 2> kEncloseSteps = {1.5, 1.1};
constexpr double kCover = 0.8;
constexpr int kGrow = 1;
constexpr std::size_t kMinRim = 6;
// A ring narrower than this many of its spacings cannot enclose a hole.
constexpr double kMinRingSpacings = 3;

std::string shortLength(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}
constexpr std::size_t kAffineNeighbors = 16;
// More flipped triangles than this share of the ring's: it is not a disc.
constexpr double kMaxFlipped = 0.02;
constexpr std::size_t kMaxCellsPerSide = 1024;

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// A square grid over the uv points' bounding box (with a margin of two
// cells), holding the points by cell.
class UvGrid {
 public:
  UvGrid(std::span<const Vec2> uv, double cell) : cell_(cell) {
    Vec2 hi = uv[0];
    low_ = uv[0];
    for (const Vec2& x : uv) {
      low_ = low_.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    low_ -= Vec2::Constant(2 * cell);
    const double extent = (hi - low_).maxCoeff() + 2 * cell;
    side_ = std::size_t(std::ceil(extent / cell)) + 1;
    buckets_.resize(side_ * side_);
  }
  UvGrid(const UvGrid& shape, std::nullptr_t) : cell_(shape.cell_), side_(shape.side_), low_(shape.low_), buckets_(side_ * side_) {}
  std::size_t side() const { return side_; }
  double cell() const { return cell_; }
  std::size_t cellOf(const Vec2& x) const { return row(x.y() - low_.y()) * side_ + row(x.x() - low_.x()); }
  bool inside(const Vec2& x) const {
    const Vec2 t = (x - low_) / cell_;
    return t.minCoeff() >= 0 && t.maxCoeff() < double(side_);
  }
  Vec2 centre(std::size_t c) const {
    return low_ + cell_ * Vec2(double(c % side_) + 0.5, double(c / side_) + 0.5);
  }
  void insert(const Vec2& x, Index point) { buckets_[cellOf(x)].push_back(point); }
  // body(point) for every point in the cells within `radius` of x
  template <class Body>
  void near(const Vec2& x, double radius, Body&& body) const {
    const long reach = long(std::ceil(radius / cell_));
    const std::size_t c0 = cellOf(x);
    const long cx = long(c0 % side_), cy = long(c0 / side_);
    for (long y = std::max(0L, cy - reach); y <= std::min(long(side_) - 1, cy + reach); ++y)
      for (long c = std::max(0L, cx - reach); c <= std::min(long(side_) - 1, cx + reach); ++c)
        for (const Index p : buckets_[std::size_t(y) * side_ + std::size_t(c)]) body(p);
  }

 private:
  std::size_t row(double t) const { return std::size_t(std::clamp(t / cell_, 0.0, double(side_ - 1))); }
  double cell_;
  std::size_t side_ = 0;
  Vec2 low_;
  std::vector<std::vector<Index>> buckets_;
};

struct AffineMap {
  Vec3 origin = Vec3::Zero();                                        // the map at x
  Eigen::Matrix<double, 3, 2> jacobian = Eigen::Matrix<double, 3, 2>::Zero();  // d(surface) / d(uv)
  bool valid = false;
  // the longest and shortest surface length of a unit uv step (singular values)
  double longest() const { return Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>>(jacobian).singularValues()(0); }
  double shortest() const { return Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>>(jacobian).singularValues()(1); }
};

// The weighted least-squares affine map uv -> surface of `nearest`
// (Gaussian weights of width the farthest one's uv distance), about x.
AffineMap affineMap(std::span<const std::pair<double, Index>> nearest, std::span<const Vec2> uv,
                           std::span<const Vec3> position, const Vec2& x) {
  AffineMap map;
  if (nearest.size() < 3) return map;
  const double h2 = std::max(nearest.back().first, 1e-300);
  Eigen::Matrix3d normalMatrix = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d right = Eigen::Matrix3d::Zero();  // rows: u, v, 1; columns: x, y, z
  for (const auto& [d2, p] : nearest) {
    const double w = std::exp(-d2 / h2);
    const Eigen::Vector3d a(uv[p].x() - x.x(), uv[p].y() - x.y(), 1);
    normalMatrix += w * a * a.transpose();
    right += w * a * position[p].transpose();
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> solve(normalMatrix);
  if (!solve.isInvertible()) return map;
  const Eigen::Matrix3d coefficients = solve.solve(right);
  map.jacobian = coefficients.topRows<2>().transpose();
  map.origin = coefficients.row(2).transpose();
  map.valid = map.origin.allFinite() && map.jacobian.allFinite();
  return map;
}

// One hole's ring, in local indices: positions, lists, uv, metric scale.
struct Ring {
  std::vector<Index> global;      // local -> global, increasing
  double spacing = 0;             // options.spacing, or the ring's own
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  NeighborLists lists;
  std::vector<Index> rim;         // local indices of the rim
};

class HoleFiller {
 public:
  HoleFiller(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors, const KdTree& tree,
             std::span<const std::uint8_t> stop, const HoleFillOptions& options)
      : points_(points), normals_(normals), neighbors_(neighbors), tree_(tree), stop_(stop), options_(options) {}

  // Fills one hole: its new points, normals, residuals in `out`; the
  // problem text in hole.problem when it cannot be filled.
  void fill(std::span<const Index> rimGlobal, std::uint64_t stream, FilledHole& hole, HoleFilling& out) const {
    hole.rimPoints = rimGlobal.size();
    hole.diameter = rimDiameter(points_, rimGlobal);
    if (rimGlobal.size() < kMinRim) {
      hole.problem = "its rim has " + count(rimGlobal.size(), "point", "points") + "; at least " +
                     std::to_string(kMinRim) + " are needed to fit the surface around it";
      return;
    }
    Ring ring;
    if (!collectRing(rimGlobal, ring, hole)) return;
    hole.ringPoints = ring.global.size();
    try {
      ring.spacing = options_.spacing > 0 ? options_.spacing : estimateSpacing(ring.positions);
    } catch (const std::invalid_argument&) {
      hole.problem = "its ring's " + std::to_string(ring.global.size()) +
                     " points have too few distinct positions to measure their spacing; try a larger ring_width";
      return;
    }
    hole.spacing = ring.spacing;
    if (options_.ringWidth < kMinRingSpacings * ring.spacing) {
      hole.problem = "its ring, " + shortLength(options_.ringWidth) + " wide, is under " +
                     std::to_string(int(kMinRingSpacings)) + " of its spacings (" + std::to_string(int(kMinRingSpacings)) +
                     " × " + shortLength(ring.spacing) + "): too thin to enclose the hole and carry the fits; use a "
                     "larger ring_width";
      return;
    }
    std::vector<Index> loop;
    if (!outerLoop(ring, loop, hole)) return;
    FloaterParameterization map;
    try {
      map = floaterParameterize(ring.positions, ring.lists, loop,
                                {.boundary = FloaterBoundary::free});
    } catch (const std::invalid_argument& e) {
      hole.problem = std::string("its ring could not be parameterized: ") + e.what();
      return;
    }
    hole.stretch = map.stretch;
    hole.flippedTriangles = map.flippedTriangles;
    if (double(map.flippedTriangles) > kMaxFlipped * double(map.triangles.size())) {
      hole.problem = "its ring folds over in the parameterization (" + std::to_string(map.flippedTriangles) + " of " +
                     std::to_string(map.triangles.size()) +
                     " triangles flipped): it is not a disc; try a smaller ring_width";
      return;
    }
    sample(ring, map.uv, stream, hole, out);
  }

 private:
  // The points within ringWidth of the rim.
  bool collectRing(std::span<const Index> rimGlobal, Ring& ring, FilledHole& hole) const {
    std::vector<Index> ball;
    for (const Index r : rimGlobal) {
      tree_.radiusUnordered(points_[r], options_.ringWidth, ball);
      ring.global.insert(ring.global.end(), ball.begin(), ball.end());
    }
    std::sort(ring.global.begin(), ring.global.end());
    ring.global.erase(std::unique(ring.global.begin(), ring.global.end()), ring.global.end());
    for (const Index j : ring.global)
      if (!stop_.empty() && stop_[j]) {
        hole.problem = "its ring reaches the outer border (point " + std::to_string(j) +
                       "): a hole that touches the border is not enclosed; try a smaller ring_width";
        return false;
      }
    const auto local = [&](Index g) {
      const auto it = std::lower_bound(ring.global.begin(), ring.global.end(), g);
      return it != ring.global.end() && *it == g ? Index(it - ring.global.begin()) : KdTree::noIndex;
    };
    ring.lists.offsets.push_back(0);
    for (const Index g : ring.global) {
      ring.positions.push_back(points_[g]);
      ring.normals.push_back(normals_[g]);
      for (const Index j : neighbors_.of(g))
        if (const Index l = local(j); l != KdTree::noIndex) ring.lists.indices.push_back(l);
      ring.lists.offsets.push_back(ring.lists.indices.size());
    }
    for (const Index r : rimGlobal) ring.rim.push_back(local(r));
    return true;
  }

  // The ring's outer edge, in order: its points with a neighbor outside it;
  // false when it is not one piece.
  bool outerLoop(const Ring& ring, std::vector<Index>& loop, FilledHole& hole) const {
    std::vector<Index> band;
    for (Index i = 0; i < ring.global.size(); ++i)
      for (const Index j : neighbors_.of(ring.global[i]))
        if (!std::binary_search(ring.global.begin(), ring.global.end(), j)) {
          band.push_back(i);
          break;
        }
    if (band.size() < 3) {
      hole.problem = "its ring has no outer edge (" + count(band.size(), "point", "points") +
                     " with a neighbor beyond ring_width): the cloud ends there";
      return false;
    }
    // the band's pieces, linked through the lists
    LinkedGroups pieces(ring.global.size());
    std::vector<char> inBand(ring.global.size(), 0);
    for (const Index i : band) inBand[i] = 1;
    for (const Index i : band)
      for (const Index j : ring.lists.of(i))  // the lists within the ring
        if (inBand[j]) pieces.link(i, j);
    std::vector<std::size_t> sizes(ring.global.size(), 0);
    for (const Index i : band) ++sizes[pieces.root(i)];
    const std::size_t largest = *std::max_element(sizes.begin(), sizes.end());
    const auto count =
        std::size_t(std::count_if(sizes.begin(), sizes.end(), [&](std::size_t n) { return n > 0 && 10 * n >= largest; }));
    if (count > 1) {
      hole.problem = "its ring is not a disc: its outer edge is in " + std::to_string(count) +
                     " pieces (a handle or tunnel, or another hole within ring_width); try a smaller ring_width";
      return false;
    }
    loop = orderBoundaryLoop(ring.positions, band);
    return true;
  }

  // Each ring point's affine map uv -> surface, fitted over its neighbors:
  // the metric pulled back from the surface about it.
  std::vector<AffineMap> ringMaps(const Ring& ring, std::span<const Vec2> uv) const {
    std::vector<AffineMap> maps(uv.size());
    std::vector<std::pair<double, Index>> around;
    for (std::size_t i = 0; i < uv.size(); ++i) {
      around.clear();
      for (const Index j : ring.lists.of(i)) around.emplace_back((uv[j] - uv[i]).squaredNorm(), j);
      std::sort(around.begin(), around.end());
      maps[i] = affineMap(around, uv, ring.positions, uv[i]);
    }
    return maps;
  }

  void sample(const Ring& ring, std::span<const Vec2> ringUv, std::uint64_t stream, FilledHole& hole,
              HoleFilling& out) const {
    const std::vector<AffineMap> maps = ringMaps(ring, ringUv);
    double finest = std::numeric_limits<double>::infinity();  // the shortest uv length of a spacing at the rim
    for (const Index r : ring.rim)
      if (maps[r].valid) finest = std::min(finest, ring.spacing / maps[r].longest());
    if (!std::isfinite(finest)) {
      hole.problem = "its rim collapsed to a point in the parameterization";
      return;
    }
    double extent = 0;
    for (const Vec2& x : ringUv) extent = std::max(extent, x.cwiseAbs().maxCoeff());
    UvGrid grid(ringUv, std::max(0.35 * finest, 2 * extent / double(kMaxCellsPerSide)));
    // the closing cover that leaves room: a small hole (a mesh's, whose rim
    // has no gaps) may have none farther than the widest from its rim. The
    // widest decides whether the ring encloses the hole: a narrower one
    // only closes fewer gaps.
    std::vector<char> region;
    std::string verdict;
    for (std::size_t step = 0; step < kEncloseSteps.size(); ++step) {
      hole.problem.clear();
      region = holeRegion(ring, ringUv, maps, grid, kEncloseSteps[step], hole);
      if (step == 0) verdict = hole.problem;
      if (!verdict.empty() || std::find(region.begin(), region.end(), 1) != region.end()) break;
    }
    hole.problem = verdict;
    if (!verdict.empty()) return;
    if (std::find(region.begin(), region.end(), 1) == region.end()) {
      hole.problem = std::string(kNothingToFill);
      return;
    }
    auto inHole = [&](const Vec2& x) { return grid.inside(x) && region[grid.cellOf(x)]; };

    // Every point the fill sees, in uv and on the surface: the ring's, then
    // the new ones (their estimates, then lifted).
    std::vector<Vec2> uv(ringUv.begin(), ringUv.end());
    std::vector<Vec3> position = ring.positions;
    for (Index i = 0; i < uv.size(); ++i) grid.insert(uv[i], i);
    const Index ringCount = Index(uv.size());

    // Poisson-disk sampling (Bridson 2007) from the rim inward, radius
    // kDiskRadius s measured on the surface: a candidate is drawn at surface
    // distance [r, 2r) from an active point through the affine map uv ->
    // surface of the active point's neighborhood, which also places it; it
    // is kept if no point lies within r of it.
    const double r = kDiskRadius * ring.spacing, ringGap = kRingGap * ring.spacing;
    Random rng(options_.seed, stream);
    std::vector<std::pair<double, Index>> nearest;
    std::vector<Index> active(ring.rim.begin(), ring.rim.end());
    std::sort(active.begin(), active.end());
    for (std::size_t next = 0; next < active.size(); ++next) {
      const Index a = active[next];
      nearestInUv(grid, uv, uv[a], kAffineNeighbors, nearest);
      const AffineMap map = affineMap(nearest, uv, position, uv[a]);
      const double shortest = map.shortest();
      if (!map.valid || !(shortest > 0)) continue;
      for (int attempt = 0; attempt < options_.attempts; ++attempt) {
        const double angle = rng.uniform(0, 2 * std::numbers::pi), distance = r * std::sqrt(rng.uniform(1, 4));
        const Vec2 direction(std::cos(angle), std::sin(angle));
        const Vec2 x = uv[a] + (distance / (map.jacobian * direction).norm()) * direction;
        if (!inHole(x)) continue;
        const Vec3 at = map.origin + map.jacobian * (x - uv[a]);
        bool free = true;
        grid.near(x, 1.5 * ringGap / shortest, [&](Index p) {
          const double gap = p < ringCount ? ringGap : r;
          free = free && (position[p] - at).squaredNorm() >= gap * gap;
        });
        if (!free) continue;
        const Index id = Index(uv.size());
        uv.push_back(x);
        position.push_back(at);
        grid.insert(x, id);
        active.push_back(id);
      }
    }
    const std::size_t sampled = uv.size() - ringCount;
    if (sampled == 0) {
      hole.problem = std::string(kNothingToFill);
      return;
    }
    // from the rim inward: by distance to the nearest rim point
    std::vector<double> depth(sampled, std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < sampled; ++k)
      for (const Index rim : ring.rim) depth[k] = std::min(depth[k], (ring.positions[rim] - position[ringCount + k]).norm());
    std::vector<Index> order(sampled);
    std::iota(order.begin(), order.end(), ringCount);
    std::stable_sort(order.begin(), order.end(),
                     [&](Index a, Index b) { return depth[a - ringCount] < depth[b - ringCount]; });

    // Lift each by the MLS fit of its nearest lifted points (the ring's and
    // the new ones lifted before it).
    UvGrid lifted(grid, nullptr);
    for (Index i = 0; i < ringCount; ++i) lifted.insert(uv[i], i);
    std::vector<Vec3> normal = ring.normals;
    normal.resize(uv.size(), Vec3::Zero());
    MlsProjectionOptions mls;
    mls.maxIterations = 0;  // t = 0 and the weighted PCA plane: the notes' hole-filling variant
    mls.extrapolate = true;
    std::vector<Vec3> neighborhood;
    std::size_t dropped = 0;
    for (const Index k : order) {
      nearestInUv(lifted, uv, uv[k], 2 * options_.mlsNeighbors, nearest);
      for (auto& [d, p] : nearest) d = (position[p] - position[k]).squaredNorm();
      std::sort(nearest.begin(), nearest.end());
      const std::size_t use = std::min(options_.mlsNeighbors, nearest.size());
      neighborhood.clear();
      Vec3 side = Vec3::Zero();
      for (std::size_t c = 0; c < use; ++c) {
        neighborhood.push_back(position[nearest[c].second]);
        side += normal[nearest[c].second];
      }
      const MlsPointProjection lift = mlsProjectPoint(neighborhood, position[k], mls);
      if (lift.status == FitStatus::undefined) {
        ++dropped;
        continue;
      }
      position[k] = lift.position;
      normal[k] = lift.normal.dot(side) < 0 ? Vec3(-lift.normal) : lift.normal;
      lifted.insert(uv[k], k);
      out.points.push_back(lift.position);
      out.normals.push_back(normal[k]);
      out.residual.push_back(lift.residual);
      hole.maxResidual = std::max(hole.maxResidual, lift.residual);
      ++hole.added;
    }
    if (hole.added == 0)
      hole.problem = "every new point's MLS fit was undefined (" + std::to_string(dropped) +
                     "): too few points around the hole; try a larger ring_width";
  }

  // The hole in uv, per grid cell. A ring point covers the cells its map
  // takes within a radius of it on the surface. With kEnclose, the ring's
  // gaps (a random sampling leaves some of 2 spacings) close, and the hole
  // is the uncovered regions next to the rim (within kEnclose + 0.5 of a
  // rim point) that the ring encloses: those that reach the grid's edge are
  // the ring's outside, and a hole joined to it is not enclosed (empty
  // result, the problem in `hole`). The cells returned: those within
  // kGrow cells of the hole, through cells uncovered with kCover, the
  // room a new point has (kCover < kEnclose).
  std::vector<char> holeRegion(const Ring& ring, std::span<const Vec2> uv, std::span<const AffineMap> maps,
                               const UvGrid& grid, double enclose, FilledHole& hole) const {
    const std::size_t side = grid.side(), cells = side * side;
    auto eachCovered = [&](std::size_t i, double reach, auto&& body) {
      if (!maps[i].valid || !(maps[i].shortest() > 0)) return;
      const long span = long(std::ceil(reach / maps[i].shortest() / grid.cell())) + 1;
      const std::size_t c0 = grid.cellOf(uv[i]);
      const long cx = long(c0 % side), cy = long(c0 / side);
      for (long y = std::max(0L, cy - span); y <= std::min(long(side) - 1, cy + span); ++y)
        for (long x = std::max(0L, cx - span); x <= std::min(long(side) - 1, cx + span); ++x) {
          const std::size_t c = std::size_t(y) * side + std::size_t(x);
          if ((maps[i].jacobian * (grid.centre(c) - uv[i])).norm() <= reach) body(c);
        }
    };
    auto neighbours = [&](std::size_t at) {
      const std::size_t x = at % side, y = at / side;
      return std::array<std::size_t, 4>{x > 0 ? at - 1 : at, x + 1 < side ? at + 1 : at, y > 0 ? at - side : at,
                                        y + 1 < side ? at + side : at};
    };
    std::vector<char> enclosed(cells, 0), room(cells, 0);  // 1: covered
    for (std::size_t i = 0; i < uv.size(); ++i) {
      eachCovered(i, enclose * ring.spacing, [&](std::size_t c) { enclosed[c] = 1; });
      eachCovered(i, kCover * ring.spacing, [&](std::size_t c) { room[c] = 1; });
    }
    // the regions next to the rim, grown through the uncovered cells
    std::vector<char> region(cells, 0);
    std::vector<std::size_t> front, next;
    for (const Index r : ring.rim)
      eachCovered(r, (enclose + 0.5) * ring.spacing, [&](std::size_t c) {
        if (!enclosed[c] && !region[c]) {
          region[c] = 1;
          front.push_back(c);
        }
      });
    for (std::size_t k = 0; k < front.size(); ++k) {
      const std::size_t at = front[k];
      const std::size_t x = at % side, y = at / side;
      if (x == 0 || y == 0 || x + 1 == side || y + 1 == side) {
        hole.problem = "it is not enclosed: its empty region joins the outside of its ring (a rim that touches "
                       "the border, or an open surface)";
        return {};
      }
      for (const std::size_t n : neighbours(at))
        if (!enclosed[n] && !region[n]) {
          region[n] = 1;
          front.push_back(n);
        }
    }
    // and the room about them a new point has
    for (int step = 0; step < kGrow; ++step) {
      next.clear();
      for (const std::size_t at : front)
        for (const std::size_t n : neighbours(at))
          if (!room[n] && !region[n]) {
            region[n] = 1;
            next.push_back(n);
          }
      front.swap(next);
    }
    return region;
  }

  // The `want` points nearest to x in uv among those in `grid`, in `found`
  // as (squared uv distance, id); searched in growing squares.
  static void nearestInUv(const UvGrid& grid, std::span<const Vec2> uv, const Vec2& x, std::size_t want,
                          std::vector<std::pair<double, Index>>& found) {
    const double reachAll = 1.5 * grid.cell() * double(grid.side());  // past it the grid holds no more
    for (double radius = 4 * grid.cell();; radius *= 1.5) {
      found.clear();
      grid.near(x, radius, [&](Index p) { found.emplace_back((uv[p] - x).squaredNorm(), p); });
      std::sort(found.begin(), found.end());
      // complete when the want-th lies within the searched radius
      if ((found.size() >= want && found[want - 1].first <= radius * radius) || radius > reachAll) break;
    }
    if (found.size() > want) found.resize(want);
  }


  Positions points_;
  std::span<const Vec3> normals_;
  const NeighborLists& neighbors_;
  const KdTree& tree_;
  std::span<const std::uint8_t> stop_;
  const HoleFillOptions& options_;
};

void checkOptions(const HoleFillOptions& options) {
  if (!(options.spacing >= 0) || !std::isfinite(options.spacing))
    throw std::invalid_argument("hole filling: the spacing must be 0 (each ring's own) or a positive length, got " +
                                std::to_string(options.spacing));
  if (!(options.ringWidth > 0) || !std::isfinite(options.ringWidth))
    throw std::invalid_argument("hole filling: the ring width must be a positive length, got " +
                                std::to_string(options.ringWidth));
  if (options.mlsNeighbors < 10)
    throw std::invalid_argument("hole filling: the MLS fit needs at least 10 neighbors, got " +
                                std::to_string(options.mlsNeighbors));
  if (options.attempts < 1) throw std::invalid_argument("hole filling: at least 1 attempt per sample");
}

}  // namespace

HoleFilling fillHoles(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                      std::span<const std::vector<Index>> rims, const HoleFillOptions& options,
                      std::span<const std::uint8_t> stop, const ProgressFn& progress) {
  checkOptions(options);
  checkFinitePoints("hole filling", points, 3);
  checkNeighborLists("hole filling", neighbors, points.size());
  if (normals.size() != points.size())
    throw std::invalid_argument("hole filling: " + std::to_string(normals.size()) + " normals for " +
                                std::to_string(points.size()) + " points");
  if (!stop.empty() && stop.size() != points.size())
    throw std::invalid_argument("hole filling: " + std::to_string(stop.size()) + " border flags for " +
                                std::to_string(points.size()) + " points");
  for (const auto& rim : rims)
    for (const Index i : rim)
      if (i >= points.size())
        throw std::invalid_argument("hole filling: rim point " + std::to_string(i) + " is not in the cloud of " +
                                    std::to_string(points.size()) + " points");
  const KdTree tree(points);
  const HoleFiller filler(points, normals, neighbors, tree, stop, options);
  std::vector<HoleFilling> each(rims.size());
  std::vector<FilledHole> holes(rims.size());
  parallelFor(rims.size(), [&](std::size_t h) { filler.fill(rims[h], h, holes[h], each[h]); }, progress, 1);
  HoleFilling all;
  for (std::size_t h = 0; h < rims.size(); ++h) {
    all.points.insert(all.points.end(), each[h].points.begin(), each[h].points.end());
    all.normals.insert(all.normals.end(), each[h].normals.begin(), each[h].normals.end());
    all.residual.insert(all.residual.end(), each[h].residual.begin(), each[h].residual.end());
    all.hole.insert(all.hole.end(), each[h].points.size(), int(h));
  }
  all.holes = std::move(holes);
  return all;
}

}  // namespace pcflow
