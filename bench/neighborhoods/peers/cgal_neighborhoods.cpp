// CGAL peer harness for the neighborhoods benchmark.
//
//   cgal_neighborhoods knn|normals|orient POINTS.bin [--threads T] [--k K]
//                      [--repeats R] [--out NORMALS.bin]
//
// Library calls timed (kernel: CGAL::Exact_predicates_inexact_constructions_kernel):
//   knn     : CGAL::Kd_tree over point indices (Search_traits_adapter on
//             Search_traits_3, points cache enabled) constructed and
//             tree.build<CGAL::Parallel_tag>(), then one
//             CGAL::Orthogonal_k_neighbor_search(tree, p, K) per point inside
//             tbb::parallel_for; indices and squared distances are stored.
//   normals : CGAL::pca_estimate_normals<CGAL::Parallel_tag>(points, K-1,
//             point_map/normal_map) (builds its own Kd_tree inside).
//   orient  : CGAL::mst_orient_normals(points, K-1, point_map/normal_map) on
//             the output of pca_estimate_normals (computed untimed).
//
// K-1: CGAL's k counts neighbors *besides* the point itself (it searches k+1
// points), while PCL's and Open3D's K counts the point too; passing K-1
// gives all three libraries the same K-point neighborhoods.
//
// Threads are limited with tbb::global_control(max_allowed_parallelism, T).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>

#include "harness_common.hpp"

#ifndef CGAL_LINKED_WITH_TBB
#error "CGAL_LINKED_WITH_TBB is required (Parallel_tag)"
#endif
#ifndef CGAL_EIGEN3_ENABLED
#error "CGAL_EIGEN3_ENABLED is required (Eigen diagonalization in PCA)"
#endif

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;

// ---------------------------------------------------------------- knn -----
// The tree stores indices into `points`; coordinates come through a
// property map, and the points cache keeps them contiguous in tree order
// (the same Kd_tree configuration Point_set_processing_3 uses internally).
using Point_map = CGAL::Pointer_property_map<Point>::const_type;
using Traits_base = CGAL::Search_traits_3<Kernel>;
using Traits = CGAL::Search_traits_adapter<std::size_t, Point_map, Traits_base>;
using Splitter = CGAL::Sliding_midpoint<Traits>;
using Tree = CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, /*EnablePointsCache=*/CGAL::Tag_true>;
using Distance = CGAL::Distance_adapter<std::size_t, Point_map, CGAL::Euclidean_distance<Traits_base>>;
using K_neighbor_search = CGAL::Orthogonal_k_neighbor_search<Traits, Distance, Splitter, Tree>;

// All neighbors of all points, K per point, nearest first.
struct Knn_result {
  std::unique_ptr<std::size_t[]> indices;
  std::unique_ptr<double[]> sq_dists;
};

// Returns the seconds from allocating the result to the last query (the
// tree's destruction is left out).
static double run_knn(const std::vector<Point>& points, int k, Knn_result& result) {
  const auto t0 = harness::Clock::now();
  const std::size_t n = points.size();
  result = Knn_result{std::unique_ptr<std::size_t[]>(new std::size_t[n * k]),
                      std::unique_ptr<double[]>(new double[n * k])};

  const Point_map point_map = CGAL::make_property_map(points);
  Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(n),
            Splitter(), Traits(point_map));
  tree.build<CGAL::Parallel_tag>();  // must be built before concurrent queries
  const Distance distance(point_map);

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      K_neighbor_search search(tree, points[i], static_cast<unsigned int>(k), 0, true, distance);
      std::size_t j = i * k;
      for (const auto& [index, sq_dist] : search) {
        result.indices[j] = index;
        result.sq_dists[j] = sq_dist;
        ++j;
      }
    }
  });
  return harness::seconds_since(t0);
}

// ---------------------------------------------------- normals / orient ----
// Each entry keeps its input index, because mst_orient_normals reorders the range.
using Entry = std::tuple<Point, Vector, std::size_t>;
using Entry_point_map = CGAL::Nth_of_tuple_property_map<0, Entry>;
using Entry_normal_map = CGAL::Nth_of_tuple_property_map<1, Entry>;

static std::vector<Entry> make_entries(const std::vector<Point>& points) {
  std::vector<Entry> entries;
  entries.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) entries.emplace_back(points[i], CGAL::NULL_VECTOR, i);
  return entries;
}

// Point_set_processing_3 takes k neighbors besides the query point itself.
static unsigned int psp_k(int k_with_self) { return static_cast<unsigned int>(k_with_self - 1); }

static void estimate_normals(std::vector<Entry>& entries, int k) {
  CGAL::pca_estimate_normals<CGAL::Parallel_tag>(
      entries, psp_k(k),
      CGAL::parameters::point_map(Entry_point_map()).normal_map(Entry_normal_map()));
}

// Normals in input order, whatever order `entries` is in now.
static std::vector<harness::Vec3> normals_in_input_order(const std::vector<Entry>& entries) {
  std::vector<harness::Vec3> out(entries.size());
  for (const auto& [p, nrm, index] : entries) out[index] = {nrm.x(), nrm.y(), nrm.z()};
  return out;
}

int main(int argc, char** argv) {
  const harness::Options opt = harness::parse_args(argc, argv);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(opt.threads));

  const std::vector<harness::Vec3> raw = harness::read_bin(opt.points);
  const std::size_t n = raw.size();
  if (static_cast<std::size_t>(opt.k) > n) harness::fail("--k is larger than the number of points");
  if (opt.op != "knn" && opt.k < 3) harness::fail("normals need --k >= 3");
  std::vector<Point> points;
  points.reserve(n);
  for (const auto& p : raw) points.emplace_back(p[0], p[1], p[2]);

  if (opt.op == "knn") {
    Knn_result knn;
    const auto seconds = harness::repeat(opt.repeats, [&] {
      knn = Knn_result{};  // free the previous repeat's result first
      return run_knn(points, opt.k, knn);
    });
    double check = 0;  // sum of distances to the farthest (K-th) neighbor
    for (std::size_t i = 0; i < n; ++i)
      check += std::sqrt(*std::max_element(&knn.sq_dists[i * opt.k], &knn.sq_dists[(i + 1) * opt.k]));
    harness::print_json("cgal", opt, n, seconds, check);
    return 0;
  }

  std::vector<Entry> result;
  std::size_t unoriented = 0;
  std::vector<double> seconds;
  if (opt.op == "normals") {
    seconds = harness::repeat(opt.repeats, [&] {
      result = make_entries(points);
      const auto t0 = harness::Clock::now();
      estimate_normals(result, opt.k);
      return harness::seconds_since(t0);
    });
  } else {  // orient
    std::vector<Entry> unoriented_normals = make_entries(points);
    estimate_normals(unoriented_normals, opt.k);  // not timed
    seconds = harness::repeat(opt.repeats, [&] {
      result = unoriented_normals;
      const auto t0 = harness::Clock::now();
      const auto first_unoriented = CGAL::mst_orient_normals(
          result, psp_k(opt.k),
          CGAL::parameters::point_map(Entry_point_map()).normal_map(Entry_normal_map()));
      const double s = harness::seconds_since(t0);
      unoriented = static_cast<std::size_t>(std::distance(first_unoriented, result.end()));
      return s;
    });
  }

  const std::vector<harness::Vec3> normals = normals_in_input_order(result);
  double check = 0;
  if (opt.op == "normals") {
    for (const auto& v : normals) check += std::abs(v[2]);
    check /= static_cast<double>(n);
  } else {
    for (const auto& v : normals) check += v[2] > 0 ? 1 : 0;
  }
  if (!opt.out.empty()) harness::write_bin(opt.out, normals);
  if (opt.op == "normals") harness::print_json("cgal", opt, n, seconds, check);
  else harness::print_json("cgal", opt, n, seconds, check, unoriented);
  return 0;
}
