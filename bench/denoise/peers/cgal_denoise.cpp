// CGAL peer harness for the denoising benchmark.
//
//   cgal_denoise jet|bilateral POINTS.bin --out OUT.bin [--normals-out NORMALS.bin]
//                [--threads T] [--k K] [--repeats R]
//                [--iterations N] [--sharpness-angle DEG] [--orient none|mst]
//
// Library calls (kernel: CGAL::Exact_predicates_inexact_constructions_kernel,
// float64), each repeat from a fresh copy of the input:
//   jet       : CGAL::jet_smooth_point_set<CGAL::Parallel_tag>(points, K-1)
//               (degree_fitting 2, degree_monge 2: CGAL's defaults) is "seconds".
//               With --normals-out, CGAL::jet_estimate_normals<CGAL::Parallel_tag>
//               (points, K-1) on the smoothed points (degree_fitting 2) is timed
//               on its own as "normals_seconds".
//   bilateral : CGAL::pca_estimate_normals<CGAL::Parallel_tag>(points, K-1),
//               with --orient mst then CGAL::mst_orient_normals(points, K-1),
//               then N times CGAL::bilateral_smooth_point_set<CGAL::Parallel_tag>
//               (points, K-1, sharpness_angle = 25 degrees); all of it is
//               "seconds" (the normal estimation alone, orientation included, is
//               also reported, as "pca_seconds"). The normals are the ones
//               bilateral_smooth_point_set leaves.
//
// Orientation: bilateral_smooth_point_set weighs a neighbor by
// exp(-(1 - n_i.n_j)^2 / (1 - cos 25deg)^2), so a neighbor whose normal has the
// other sign gets weight ~e^-1800: with PCA's unoriented normals (arbitrary
// sign per point) about half of each neighborhood is ignored. `--orient mst`
// gives it consistently oriented normals instead; the default, none, is the
// issue's protocol. mst_orient_normals leaves points of other components
// unoriented ("unoriented" in the JSON) and reorders the range, hence the
// input row carried in each entry.
//
// K-1: Point_set_processing_3's k counts neighbors *besides* the point itself
// (it searches k+1 points, see cgal_neighborhoods.cpp), while PCL's and
// pcflow's K counts the point too; passing K-1 gives the same K-point
// neighborhoods. No function here drops a point.
//
// Threads are limited with tbb::global_control(max_allowed_parallelism, T).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>

#include <tbb/global_control.h>

#include <iterator>
#include <tuple>

#include "denoise_harness.hpp"

#ifndef CGAL_LINKED_WITH_TBB
#error "CGAL_LINKED_WITH_TBB is required (Parallel_tag)"
#endif
#ifndef CGAL_EIGEN3_ENABLED
#error "CGAL_EIGEN3_ENABLED is required (Eigen SVD for jet fitting, Eigen diagonalization in PCA)"
#endif

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
// Each entry keeps its input row, because mst_orient_normals reorders the range.
using Entry = std::tuple<Point, Vector, std::size_t>;
using Point_map = CGAL::Nth_of_tuple_property_map<0, Entry>;
using Normal_map = CGAL::Nth_of_tuple_property_map<1, Entry>;

constexpr double default_sharpness_angle = 25.0;  // degrees (issue 11)

// Point_set_processing_3 takes k neighbors besides the query point itself.
static unsigned int psp_k(int k_with_self) { return static_cast<unsigned int>(k_with_self - 1); }

static auto maps() { return CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()); }

static std::vector<Entry> to_cgal(const std::vector<denoise::Vec3>& raw) {
  std::vector<Entry> entries;
  entries.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i)
    entries.emplace_back(Point(raw[i][0], raw[i][1], raw[i][2]), CGAL::NULL_VECTOR, i);
  return entries;
}

int main(int argc, char** argv) {
  const denoise::Tool_spec spec{
      "cgal_denoise",
      {"jet", "bilateral"},
      {{"--iterations", "N  bilateral: passes of bilateral_smooth_point_set (default 1)"},
       {"--sharpness-angle", "DEG  bilateral: sharpness_angle in degrees, in (0, 90) (default 25)"},
       {"--orient", "none|mst  bilateral: orient the PCA normals with mst_orient_normals first (default none)"}}};
  const denoise::Options opt = denoise::parse_args(argc, argv, spec);
  const bool bilateral = opt.method == "bilateral";
  if (!bilateral && (opt.extra.count("--iterations") || opt.extra.count("--sharpness-angle") ||
                     opt.extra.count("--orient")))
    harness::fail("--iterations, --sharpness-angle and --orient are bilateral's flags");
  const std::string orient = opt.extra.count("--orient") ? opt.extra.at("--orient") : "none";
  if (orient != "none" && orient != "mst") harness::fail("--orient expects none or mst, got '" + orient + "'");
  const int iterations = denoise::positive_integer(opt, "--iterations", 1);
  const double sharpness = denoise::positive_number(opt, "--sharpness-angle", default_sharpness_angle);
  if (sharpness >= 90) harness::fail("--sharpness-angle must be below 90 degrees");
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(opt.threads));

  const std::vector<denoise::Vec3> raw = denoise::read_input(opt);
  const std::vector<Entry> input = to_cgal(raw);
  const unsigned int k = psp_k(opt.k);

  std::vector<Entry> pwn;
  std::size_t unoriented = 0;
  std::vector<double> seconds, normals_seconds, pca_seconds;
  for (int r = 0; r < opt.repeats; ++r) {
    pwn = input;
    const auto t0 = harness::Clock::now();
    if (bilateral) {
      CGAL::pca_estimate_normals<CGAL::Parallel_tag>(pwn, k, maps());
      if (orient == "mst")
        unoriented = static_cast<std::size_t>(std::distance(CGAL::mst_orient_normals(pwn, k, maps()), pwn.end()));
      pca_seconds.push_back(harness::seconds_since(t0));
      for (int it = 0; it < iterations; ++it)
        CGAL::bilateral_smooth_point_set<CGAL::Parallel_tag>(pwn, k, maps().sharpness_angle(sharpness));
      seconds.push_back(harness::seconds_since(t0));
    } else {
      CGAL::jet_smooth_point_set<CGAL::Parallel_tag>(pwn, k, CGAL::parameters::point_map(Point_map()));
      seconds.push_back(harness::seconds_since(t0));
      if (!opt.normals_out.empty()) {
        const auto t1 = harness::Clock::now();
        CGAL::jet_estimate_normals<CGAL::Parallel_tag>(pwn, k, maps());
        normals_seconds.push_back(harness::seconds_since(t1));
      }
    }
  }

  std::vector<denoise::Vec3> positions(pwn.size()), normals(pwn.size());
  std::vector<std::size_t> source_row(pwn.size());
  for (std::size_t i = 0; i < pwn.size(); ++i) {
    const auto& [p, n, row] = pwn[i];
    positions[i] = {p.x(), p.y(), p.z()};
    normals[i] = {n.x(), n.y(), n.z()};
    source_row[i] = row;
  }
  const denoise::Rows rows = denoise::rows_in_input_order(raw, source_row, positions, normals);
  denoise::write_outputs(opt, rows);

  std::vector<denoise::Timings> more;
  if (!normals_seconds.empty()) more.push_back({"normals_seconds", normals_seconds});
  if (!pca_seconds.empty()) more.push_back({"pca_seconds", pca_seconds});
  std::vector<std::pair<std::string, double>> params{{"cgal_k", k}};
  if (bilateral) {
    params.emplace_back("iterations", iterations);
    params.emplace_back("sharpness_angle", sharpness);
    params.emplace_back("orient_mst", orient == "mst" ? 1 : 0);
    if (orient == "mst") params.emplace_back("unoriented", static_cast<double>(unoriented));
  }
  denoise::print_json("cgal", opt, raw.size(), seconds, more, rows.dropped, params);
  return 0;
}
